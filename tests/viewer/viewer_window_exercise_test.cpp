// `shadelab view --exercise` end to end under a virtual X server (xvfb-run), driven by a script:
// the window shows the target and the difference the library computes, and the score becomes
// exact once the hidden value is set.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "robustness/cli_process.h"
#include "shadelab/image/image_score.h"
#include "shadelab/image/png_io.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/exercise_file.h"

namespace shadelab {
namespace {

using testing::CliRun;
using testing::ScratchDir;

// Runs `shadelab view ARGS --script SCRIPT` on an Xvfb screen of 1280x800; fails the test
// unless it exits with 0.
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

Image crop(const Image& image, int width, int height) {
    Image out(width, height);
    for (int y = 0; y < height; ++y) std::copy_n(image.at(0, y), width * 3, out.at(0, y));
    return out;
}

constexpr int kWidth = 480, kHeight = 360;

TEST(ViewerWindowExercise, AnExerciseShowsTheTargetTheDifferenceAndTheScore) {
    ScratchDir dir("viewer_exercise_e2e");
    auto f = [&](const char* name) { return dir.file(name); };
    std::string exercise =
        dir.write("01_shininess.exercise.toml",
                  "title = \"The size of a highlight\"\ntask = \"Match the target's highlight.\"\n"
                  "start = \"mesh=sphere:24:48&shading=phong&ks=0.7&shininess=10\"\n"
                  "target = \"mesh=sphere:24:48&shading=phong&ks=0.7&shininess=60\"\n"
                  "vary = [\"shininess\"]\nreveal = \"n = 60: a smaller, sharper highlight.\"\n");
    std::string script =
        dir.write("exercise.txt",
                  "save score " + f("before.json") + "\nkey t\nscreenshot window " +
                      f("target.png") + "\nexercise show difference\nscreenshot window " +
                      f("difference.png") + "\nexercise show mine\nscreenshot image " +
                      f("mine.png") + "\nset material shininess 60\nsave score " + f("after.json") +
                      "\nexercise reveal\nsave score " + f("revealed.json") + "\nquit\n");
    std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
    runViewer(dir, {"--exercise", exercise, "--size", size}, script);

    // The target in the image area is `shadelab render` of the exercise's target.
    Exercise loaded = loadExerciseFile(exercise);
    std::vector<std::string> render = {"render"};
    for (const std::string& arg : targetArgs(loaded)) render.push_back(arg);
    render.insert(render.end(), {"--size", size, "-o", f("expected_target.png")});
    CliRun rendered = testing::runCli(render, dir.path());
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    Image target = readPng(f("expected_target.png"));
    EXPECT_EQ(crop(readPng(f("target.png")), kWidth, kHeight).pixels, target.pixels);
    // The difference is scoreImages' of the target and the student's start.
    Image mine = readPng(f("mine.png"));
    ImageScore score = scoreImages(target, mine);
    ASSERT_TRUE(score.sameSize);
    EXPECT_FALSE(score.exact);
    Image difference = crop(readPng(f("difference.png")), kWidth, kHeight);
    int mismatched = 0;
    for (std::size_t i = 0; i < difference.pixels.size(); ++i)
        mismatched += difference.pixels[i] != score.difference[i / 3 * 4 + i % 3];
    EXPECT_EQ(mismatched, 0);
    // The score: not exact at the start, exact with the hidden value; revealed on request.
    std::string before = testing::readWholeFile(f("before.json"));
    std::string after = testing::readWholeFile(f("after.json"));
    std::string revealed = testing::readWholeFile(f("revealed.json"));
    EXPECT_NE(before.find(imageScoreJson(score).substr(0, imageScoreJson(score).size() - 1)),
              std::string::npos)
        << before << "\n"
        << imageScoreJson(score);
    EXPECT_NE(after.find("\"exact\":true"), std::string::npos) << after;
    EXPECT_EQ(after.find("hidden"), std::string::npos) << after;
    EXPECT_NE(revealed.find("\"hidden\":\"shininess=60\""), std::string::npos) << revealed;
}

TEST(ViewerWindowExercise, ABadExerciseOrMeshWithItStopsBeforeAnyWindow) {
    ScratchDir dir("viewer_exercise_errors");
    std::string bad = dir.write("bad.exercise.toml", "title = \"x\"\ntask = \"y\"\n");
    // Without a display: reaching the window would exit with 7 instead.
    CliRun missingKeys =
        testing::runProgram({"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", "-u",
                             "SDL_VIDEODRIVER", SHADELAB_CLI_PATH, "view", "--exercise", bad},
                            dir.path());
    EXPECT_EQ(missingKeys.exitCode, 3) << missingKeys.err;
    EXPECT_NE(missingKeys.err.find("bad.exercise.toml"), std::string::npos) << missingKeys.err;
    CliRun withMesh = testing::runCli({"view", "cube", "--exercise", bad}, dir.path());
    EXPECT_EQ(withMesh.exitCode, 2) << withMesh.err;
    EXPECT_NE(withMesh.err.find("--exercise"), std::string::npos) << withMesh.err;
    CliRun noFile = testing::runCli({"view", "--exercise"}, dir.path());
    EXPECT_EQ(noFile.exitCode, 2) << noFile.err;
}

}  // namespace
}  // namespace shadelab
