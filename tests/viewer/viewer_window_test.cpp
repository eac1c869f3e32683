// `shadelab view` end to end: the real window under a virtual X server (xvfb-run) driven by a
// script, its screenshots checked; and the clear message without a display.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "robustness/cli_process.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/image/png_io.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab {
namespace {

using testing::CliRun;
using testing::ScratchDir;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";
constexpr int kImageWidth = 560, kImageHeight = 420;

// Sets (or, with nullopt, removes) an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value->c_str(), 1);
        else
            ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_, old_->c_str(), 1);
        else
            ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

// The brightness-weighted mean x of an image: moves towards the side a light moved to.
double brightnessCentroidX(const Image& image) {
    double sum = 0, weighted = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            double g = static_cast<double>(pixelGrey(image, x, y));
            sum += g;
            weighted += g * (x + 0.5);
        }
    return sum > 0 ? weighted / sum : 0;
}

int differingPixels(const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (std::abs(pixelGrey(a, x, y) - pixelGrey(b, x, y)) > 2) ++n;
    return n;
}

template <class Predicate>
int countPixels(const Image& image, int x0, int x1, Predicate&& predicate) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (predicate(int(p[0]), int(p[1]), int(p[2]))) ++n;
        }
    return n;
}

TEST(ViewerWindow, ScriptedSessionUnderXvfbChangesTheImageAsEachStepSays) {
    const std::string xvfbRun = SHADELAB_XVFB_RUN;
    ASSERT_FALSE(xvfbRun.empty())
        << "xvfb-run was not found when CMake ran: install Debian's xvfb and xauth "
           "(scripts/setup.sh does) and configure again";
    if (!std::filesystem::exists(kBunny)) GTEST_SKIP() << kBunny << " not installed (glmark2-data)";
    ScratchDir dir("viewer_e2e");
    auto f = [&](const char* name) { return dir.file(name); };
    std::string script = dir.write("session.txt",
                                   "# light in front, above right of the bunny\n"
                                   "set light 0 position 0.8 0.9 3\n"
                                   "set material ks 0.8\n"
                                   "set shading phong\n"
                                   "screenshot image " +
                                       f("phong.png") +
                                       "\n"
                                       "set shading gouraud\n"
                                       "screenshot image " +
                                       f("gouraud.png") +
                                       "\n"
                                       "set shading phong\n"
                                       "drag light 0 by 120,0\n"
                                       "screenshot image " +
                                       f("dragged.png") +
                                       "\n"
                                       "toggle wireframe\n"
                                       "wait frames 2\n"
                                       "screenshot window " +
                                       f("window.png") +
                                       "\n"
                                       "toggle wireframe\n"
                                       "orbit by 30,0\n"
                                       "save scene " +
                                       f("saved.toml") +
                                       "\n"
                                       "screenshot image " +
                                       f("final.png") +
                                       "\n"
                                       "zoom by 3\n"
                                       "key 1\n"
                                       "screenshot image " +
                                       f("zoomed.png") +
                                       "\n"
                                       "save scene " +
                                       f("zoomed.toml") +
                                       "\n"
                                       "open " +
                                       f("missing.obj") +
                                       "\n"
                                       "screenshot window " +
                                       f("after_error.png") +
                                       "\n"
                                       "quit\n");
    // Leak checking of sanitizer builds would report X11's and SDL's allocations kept to exit.
    std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
    ScopedEnv asanOptions("ASAN_OPTIONS", asan + (asan.empty() ? "" : ":") + "detect_leaks=0");
    testing::CliLimits limits;
    limits.hangSeconds = 90;
    CliRun run = testing::runProgram(
        {xvfbRun, "-a", "-s", "-screen 0 1600x900x24", SHADELAB_CLI_PATH, "view", kBunny, "--size",
         std::to_string(kImageWidth) + "x" + std::to_string(kImageHeight), "--script", script},
        dir.path(), limits);
    ASSERT_TRUE(run.exited) << "signal " << run.signal << (run.hung ? " (hung)" : "") << "\n"
                            << run.err;
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // The failed open was reported (with the script's line) and the window stayed open.
    EXPECT_NE(run.err.find("session.txt:22:"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("missing.obj"), std::string::npos) << run.err;

    Image phong = readPng(f("phong.png"));
    Image gouraud = readPng(f("gouraud.png"));
    Image dragged = readPng(f("dragged.png"));
    ASSERT_EQ(phong.width, kImageWidth);
    ASSERT_EQ(phong.height, kImageHeight);

    // Gouraud and Phong shading differ, most of all around the highlight.
    EXPECT_GT(differingPixels(phong, gouraud), 1000);
    // The light was dragged 120 pixels to the right: the lit side moved right.
    EXPECT_GT(brightnessCentroidX(dragged), brightnessCentroidX(phong) + 3.0)
        << brightnessCentroidX(phong) << " -> " << brightnessCentroidX(dragged);

    // The drag grabbed the light by its marker (it did not orbit): the light moved right.
    Scene saved = loadSceneFile(f("saved.toml"));
    ASSERT_EQ(saved.lights.size(), 1u);
    EXPECT_GT(saved.lights[0].position.x, 0.9f);

    // The drags, the wheel and the key went through the window's SDL event handling: the
    // orbit turned the view, the wheel zoomed in (the bunny covers more pixels), the key
    // picked flat shading.
    Image final = readPng(f("final.png"));
    Image zoomed = readPng(f("zoomed.png"));
    EXPECT_GT(differingPixels(dragged, final), 1000);
    auto covered = [](const Image& image) {
        return countPixels(image, 0, image.width,
                           [](int r, int g, int b) { return r + g + b > 30; });
    };
    EXPECT_GT(covered(zoomed), covered(final) * 5 / 4)
        << covered(final) << " -> " << covered(zoomed);
    EXPECT_NE(testing::readWholeFile(f("zoomed.toml")).find("shading = \"flat\""),
              std::string::npos);

    // The window: the image (with the wireframe overlay, green) beside the panel, whose
    // ImGui frames are blue and whose text is near white.
    Image window = readPng(f("window.png"));
    ASSERT_GT(window.width, kImageWidth + 200);
    EXPECT_GE(window.height, kImageHeight);
    int wireframe = countPixels(window, 0, kImageWidth,
                                [](int r, int g, int b) { return g > r + 100 && g > b + 100; });
    EXPECT_GT(wireframe, 2000);
    int panelBlue = countPixels(window, kImageWidth, window.width,
                                [](int r, int, int b) { return b > r + 40 && b > 80; });
    int panelText = countPixels(window, kImageWidth, window.width,
                                [](int r, int g, int b) { return r > 200 && g > 200 && b > 200; });
    EXPECT_GT(panelBlue, 2000);
    EXPECT_GT(panelText, 300);
    // The image area of the window shows the render (the bunny, not the panel's colours).
    EXPECT_EQ(countPixels(window, 0, kImageWidth,
                          [](int r, int g, int b) { return b > r + 40 && b > 80 && g < 150; }),
              0);

    // The failed open is shown in the panel in red, and the bunny is still there.
    Image afterError = readPng(f("after_error.png"));
    int red = countPixels(afterError, kImageWidth, afterError.width,
                          [](int r, int g, int b) { return r > 200 && g < 130 && b < 130; });
    EXPECT_GT(red, 50);
    EXPECT_GT(countPixels(afterError, 0, kImageWidth,
                          [](int r, int g, int b) { return r + g + b > 150; }),
              5000);

    // The saved scene renders, through `shadelab render`, the viewer's image byte for byte.
    CliRun rendered = testing::runCli(
        {"render", "--scene", f("saved.toml"), "-o", f("rerender.png")}, dir.path());
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    EXPECT_EQ(testing::readWholeFile(f("rerender.png")), testing::readWholeFile(f("final.png")));
}

TEST(ViewerWindow, ASizeLargerThanTheScreenGivesAWindowThatFitsIt) {
    const std::string xvfbRun = SHADELAB_XVFB_RUN;
    ASSERT_FALSE(xvfbRun.empty()) << "xvfb-run was not found when CMake ran";
    ScratchDir dir("viewer_fit_screen");
    std::string script =
        dir.write("fit.txt", "screenshot window " + dir.file("window.png") + "\nscreenshot image " +
                                 dir.file("image.png") + "\nquit\n");
    std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
    ScopedEnv asanOptions("ASAN_OPTIONS", asan + (asan.empty() ? "" : ":") + "detect_leaks=0");
    testing::CliLimits limits;
    limits.hangSeconds = 90;
    CliRun run =
        testing::runProgram({xvfbRun, "-a", "-s", "-screen 0 1024x768x24", SHADELAB_CLI_PATH,
                             "view", "cube", "--size", "1920x1080", "--script", script},
                            dir.path(), limits);
    ASSERT_TRUE(run.exited) << run.err;
    ASSERT_EQ(run.exitCode, 0) << run.err;
    Image window = readPng(dir.file("window.png"));
    EXPECT_LE(window.width, 1024);
    EXPECT_LE(window.height, 768);
    // The image fills the area beside the panel, rendered at the size shown, 16:9 as asked.
    Image image = readPng(dir.file("image.png"));
    EXPECT_EQ(image.height, window.height);
    EXPECT_LT(image.width, window.width);
    EXPECT_NEAR(static_cast<double>(image.width) / image.height, 1920.0 / 1080.0, 0.01);
}

TEST(ViewerWindow, WithoutADisplayPrintsOneClearLineAndExitsWith7) {
    ScratchDir dir("viewer_headless");
    ScopedEnv display("DISPLAY", std::nullopt);
    ScopedEnv wayland("WAYLAND_DISPLAY", std::nullopt);
    ScopedEnv driver("SDL_VIDEODRIVER", std::nullopt);
    CliRun run = testing::runCli({"view", "cube"}, dir.path());
    ASSERT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 7);
    EXPECT_EQ(testing::lineCount(run.err), 1) << run.err;
    EXPECT_EQ(run.err.rfind("shadelab view: cannot open a window: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find("shadelab render"), std::string::npos);
}

TEST(ViewerWindow, MissingMeshExitsWith3BeforeAnyWindowWithRendersMessage) {
    ScratchDir dir("viewer_missing_mesh");
    // Without a display, reaching the window would exit with 7.
    ScopedEnv display("DISPLAY", std::nullopt);
    ScopedEnv wayland("WAYLAND_DISPLAY", std::nullopt);
    ScopedEnv driver("SDL_VIDEODRIVER", std::nullopt);
    std::string missing = dir.file("missing.obj");
    CliRun view = testing::runCli({"view", missing}, dir.path());
    ASSERT_TRUE(view.exited);
    EXPECT_EQ(view.exitCode, 3) << view.err;
    CliRun render = testing::runCli({"render", missing, "-o", dir.file("a.png")}, dir.path());
    EXPECT_EQ(render.exitCode, 3);
    EXPECT_EQ(view.err, render.err);
    EXPECT_NE(view.err.find(missing), std::string::npos) << view.err;
}

TEST(ViewerWindow, BadScriptLineStopsBeforeTheWindowWithFileAndLine) {
    ScratchDir dir("viewer_bad_script");
    std::string script = dir.write("bad.txt", "set shading phong\nset shadnig flat\n");
    CliRun run = testing::runCli({"view", "cube", "--script", script}, dir.path());
    ASSERT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 3);
    EXPECT_NE(run.err.find("bad.txt:2:"), std::string::npos) << run.err;
}

TEST(ViewerWindow, ViewRefusesOutputOptionsAndRenderRefusesScript) {
    ScratchDir dir("viewer_options");
    CliRun view = testing::runCli({"view", "cube", "-o", "x.png"}, dir.path());
    EXPECT_EQ(view.exitCode, 2);
    EXPECT_NE(view.err.find("not for 'shadelab view'"), std::string::npos) << view.err;
    CliRun render =
        testing::runCli({"render", "cube", "--script", "s.txt", "-o", "x.png"}, dir.path());
    EXPECT_EQ(render.exitCode, 2);
    EXPECT_NE(render.err.find("only for 'shadelab view'"), std::string::npos) << render.err;
    CliRun help = testing::runCli({"view", "--help"}, dir.path());
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--script FILE"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
