// `shadelab view` end to end under a virtual X server (xvfb-run), driven by a script: a click on a
// pixel shows explainPixel's explanation of the viewer's scene and camera and draws its arrows in
// the window.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "robustness/cli_process.h"
#include "shadelab/explain/pixel_explain.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/image/png_io.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/viewer/overlay_drawing.h"

namespace shadelab {
namespace {

using testing::CliRun;
using testing::ScratchDir;

// Runs `shadelab view ARGS --script SCRIPT` on an Xvfb screen of 1280x800; fails the test unless it
// exits with 0.
void runViewer(const ScratchDir& dir, std::vector<std::string> args, const std::string& script) {
    const std::string xvfbRun = SHADELAB_XVFB_RUN;
    ASSERT_FALSE(xvfbRun.empty()) << "xvfb-run was not found when CMake ran: install Debian's "
                                     "xvfb and xauth (scripts/setup.sh does) and configure again";
    // Leak checking of sanitizer builds would report X11's and SDL's allocations kept to exit.
    std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
    std::string withoutLeaks = asan + (asan.empty() ? "" : ":") + "detect_leaks=0";
    std::vector<std::string> argv = {
        "/usr/bin/env", "ASAN_OPTIONS=" + withoutLeaks, xvfbRun,           "-a",
        "-s",           "-screen 0 1280x800x24",        SHADELAB_CLI_PATH, "view"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--script", script});
    testing::CliLimits limits;
    limits.hangSeconds = 90;
    CliRun run = testing::runProgram(argv, dir.path(), limits);
    ASSERT_TRUE(run.exited) << "signal " << run.signal << (run.hung ? " (hung)" : "") << "\n"
                            << run.err;
    ASSERT_EQ(run.exitCode, 0) << run.err;
}

bool sameColour(const Image& image, int x, int y, Vec3 colour) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return false;
    const std::uint8_t* p = image.at(x, y);
    return p[0] == std::lround(colour.x * 255) && p[1] == std::lround(colour.y * 255) &&
           p[2] == std::lround(colour.z * 255);
}

// How many of the points along the outer half of arrow (the inner half is shared with the other
// arrows at the point) have the arrow's colour there or next to it (the shaft is two pixels wide).
int arrowPixelsShown(const Image& window, const ExplainArrow& arrow, Vec3 colour) {
    int shown = 0;
    for (int i = 10; i <= 20; ++i) {
        float t = static_cast<float>(i) / 20.0f;
        int x = static_cast<int>(std::floor(arrow.from.x + (arrow.to.x - arrow.from.x) * t));
        int y = static_cast<int>(std::floor(arrow.from.y + (arrow.to.y - arrow.from.y) * t));
        bool found = false;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                found = found || sameColour(window, x + dx, y + dy, colour);
        shown += found;
    }
    return shown;
}

constexpr int kWidth = 480, kHeight = 360;

TEST(ViewerWindowExplain, AClickShowsExplainPixelsNumbersAndDrawsTheArrows) {
    ScratchDir dir("viewer_explain_e2e");
    auto f = [&](const char* name) { return dir.file(name); };
    // The pixel is in the upper half: the explanation's window opens over the lower half.
    const int px = 250, py = 120;
    std::string at = std::to_string(px) + " " + std::to_string(py);
    std::string script = dir.write(
        "explain.txt",
        "toggle light-markers\nset material ks 0.8\nset shading gouraud\n"
        "explain " +
            at + "\nsave explanation " + f("e.txt") + "\nsave explanation " + f("e.json") +
            "\nsave scene " + f("s.toml") + "\nscreenshot window " + f("shown.png") +
            "\nset material kd 0.3\nsave explanation " + f("kd.json") + "\nsave scene " +
            f("kd.toml") + "\nexplain 2 2\nscreenshot window " + f("closed.png") + "\nquit\n");
    runViewer(dir,
              {"sphere:24:48", "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight)},
              script);

    // What the window showed is explainPixel's explanation of the saved scene (the viewer's scene
    // and camera, byte for byte as `shadelab render` takes them).
    Scene scene = loadSceneFile(f("s.toml"));
    PixelExplanation expected = explainPixel(scene, loadSceneMeshes(scene), px, py);
    ASSERT_TRUE(expected.hit);
    EXPECT_EQ(testing::readWholeFile(f("e.txt")), explanationText(expected));
    EXPECT_EQ(testing::readWholeFile(f("e.json")), explanationJson(expected) + "\n");
    // After the slider moved: the new state's numbers.
    Scene kd = loadSceneFile(f("kd.toml"));
    EXPECT_EQ(testing::readWholeFile(f("kd.json")),
              explanationJson(explainPixel(kd, loadSceneMeshes(kd), px, py)) + "\n");
    EXPECT_NE(testing::readWholeFile(f("kd.json")), testing::readWholeFile(f("e.json")));

    // The arrows, drawn over the image in the window, where the explanation puts them.
    Image shown = readPng(f("shown.png"));
    Image closed = readPng(f("closed.png"));
    ASSERT_GE(expected.arrows.size(), 4u);
    OverlayColours colours;
    for (const ExplainArrow& arrow : expected.arrows) {
        Vec3 colour = arrowColour(colours, arrow.name);
        if (std::hypot(arrow.to.x - arrow.from.x, arrow.to.y - arrow.from.y) < 4) {
            // V, along the pixel's ray: a ring around the point.
            auto around = [&](const Image& image) {
                int n = 0;
                for (int dy = -6; dy <= 6; ++dy)
                    for (int dx = -6; dx <= 6; ++dx)
                        n += sameColour(image, px + dx, py + dy, colour);
                return n;
            };
            EXPECT_GE(around(shown), 12) << arrow.name;
            EXPECT_EQ(around(closed), 0) << arrow.name;
            continue;
        }
        EXPECT_GE(arrowPixelsShown(shown, arrow, colour), 8) << arrow.name;
        EXPECT_LE(arrowPixelsShown(closed, arrow, colour), 1) << arrow.name;
    }
    // Gouraud: the triangle's vertices are marked (white) where the model was evaluated.
    int white = 0, whiteClosed = 0;
    for (int y = 0; y < py + 40; ++y)
        for (int x = 0; x < kWidth; ++x) {
            white += sameColour(shown, x, y, colours.evaluatedPoint);
            whiteClosed += sameColour(closed, x, y, colours.evaluatedPoint);
        }
    EXPECT_GT(white, whiteClosed + 20);
    // The explanation's window (text, near white) over the image's lower half, gone once the
    // background was clicked.
    auto text = [&](const Image& image) {
        int n = 0;
        for (int y = kHeight / 2 + 20; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const std::uint8_t* p = image.at(x, y);
                n += p[0] > 200 && p[1] > 200 && p[2] > 200;
            }
        return n;
    };
    EXPECT_GT(text(shown), text(closed) + 300) << text(shown) << " " << text(closed);
}

}  // namespace
}  // namespace shadelab
