// Every exit code of the README's table, each caused the way a user would cause it and checked
// on the real executable (except 1, an internal error, which no input should be able to cause:
// it is checked on the function main() hands exceptions to). Also what "nothing is lost" means:
// a failed or interrupted run leaves the earlier image as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/error_exit.h"
#include "robustness/cli_process.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::CliLimits;
using testing::CliRun;
using testing::kSanitizedBuild;
using testing::lineCount;
using testing::readWholeFile;
using testing::runCli;
using testing::ScratchDir;

class ExitCodes : public ::testing::Test {
protected:
    ScratchDir scratch_{::testing::UnitTest::GetInstance()->current_test_info()->name()};

    CliRun run(std::vector<std::string> args, const CliLimits& limits = {}) {
        return runCli(args, scratch_.path(), limits);
    }
    bool noTemporaryFilesLeft() const {
        for (const auto& entry : fs::directory_iterator(scratch_.path()))
            if (entry.path().filename().string().find(".tmp") != std::string::npos) return false;
        return true;
    }
};

TEST_F(ExitCodes, Success0WritesTheImageAndSaysNothing) {
    CliRun r = run({"render", "cube", "--size", "16x16", "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(scratch_.file("a.png")));
    EXPECT_TRUE(noTemporaryFilesLeft());
}

int exitCodeOf(const std::function<void()>& thrower, std::string& message) {
    std::ostringstream err;
    int code = -1;
    try {
        thrower();
    } catch (...) {
        code = reportCurrentException(err);
    }
    message = err.str();
    return code;
}

TEST(ExitCodeTable, InternalError1IsAnythingButAShadelabErrorOrOutOfMemory) {
    std::string message;
    EXPECT_EQ(exitCodeOf([] { throw std::logic_error("a bug"); }, message), 1);
    EXPECT_EQ(message, "shadelab: internal error: a bug\n");
    EXPECT_EQ(exitCodeOf([] { throw 42; }, message), 1);
    EXPECT_EQ(message, "shadelab: internal error: an unknown exception\n");
    // The rest of the table, as main() maps it.
    EXPECT_EQ(exitCodeOf([] { throw Error(ErrorKind::Usage, "--x: bad"); }, message), 2);
    EXPECT_EQ(message, "shadelab: error: --x: bad\nRun 'shadelab render --help' for usage.\n");
    EXPECT_EQ(exitCodeOf([] { throw Error(ErrorKind::Input, "m.obj:3: bad"); }, message), 3);
    EXPECT_EQ(message, "shadelab: error: m.obj:3: bad\n");
    EXPECT_EQ(exitCodeOf([] { throw Error(ErrorKind::Output, "a.png: no"); }, message), 4);
    EXPECT_EQ(exitCodeOf([] { throw Error(ErrorKind::Limit, "too big"); }, message), 5);
    EXPECT_EQ(exitCodeOf([] { throw std::bad_alloc(); }, message), 5);
    EXPECT_EQ(message, "shadelab: error: out of memory\n");
}

TEST_F(ExitCodes, Usage2ForABadOptionWithTheNearestOneSuggested) {
    CliRun r = run({"render", "cube", "--shadng", "flat", "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err,
              "shadelab: error: unknown option '--shadng' (did you mean '--shading'?)\n"
              "Run 'shadelab render --help' for usage.\n");
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));
    EXPECT_EQ(run({}).exitCode, 2);
    EXPECT_EQ(run({"paint"}).exitCode, 2);
}

TEST_F(ExitCodes, Usage2ForAnOutputOverAnInputWhichStaysIntact) {
    const std::string scene = scratch_.write("s.toml", "[[object]]\nmesh = \"cube\"\n");
    const std::string mesh = scratch_.write("m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"render", "--scene", scene, "-o", scene},
             {"render", mesh, "-o", mesh},
             {"render", mesh, "-o", scratch_.path().string() + "/./m.off"}}) {
        CliRun r = run(args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("refusing to write the image over an input file"), std::string::npos);
    }
    EXPECT_EQ(readWholeFile(scene), "[[object]]\nmesh = \"cube\"\n");
    EXPECT_EQ(readWholeFile(mesh), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
}

// Found merging issue 20's data images: --depth, --normal and --object-id were not checked
// against the inputs, so `--depth link.png` with link.png a link to the mesh overwrote the mesh
// (the link is followed), and `--normal a.png -o a.png` left only one of the two images.
TEST_F(ExitCodes, Usage2ForADataImageOverAnInputOrAnotherOutput) {
    const std::string mesh = scratch_.write("m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    fs::create_symlink(mesh, scratch_.file("link.png"));
    CliRun r = run({"render", mesh, "--size", "8x8", "--depth", scratch_.file("link.png"), "-o",
                    scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(scratch_.file("link.png") +
                         ": refusing to write the depth image over an input file\n"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(readWholeFile(mesh), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));

    r = run({"render", "cube", "--size", "8x8", "--normal", scratch_.file("a.png"), "-o",
             scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("the normal image and the image would be the same file"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));

    // Devices hold no file's data: discarding both is fine.
    r = run({"render", "cube", "--size", "8x8", "--depth", "/dev/null", "-o", "/dev/null"});
    EXPECT_EQ(r.exitCode, 2) << "a depth image needs .npy or .png";
    r = run({"render", "cube", "--size", "8x8", "--format", "png", "-o", "/dev/null"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(ExitCodes, Input3ForABrokenMeshOrSceneInOneLineNamingTheFile) {
    const std::string mesh = scratch_.write("broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    CliRun r = run({"render", mesh, "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(r.err,
              "shadelab: error: " + mesh + ":3: vertex index 7 is out of range (the file has 2)\n");
    const std::string scene = scratch_.write("s.toml", "[render]\nshinyness = 3\n");
    r = run({"render", "--scene", scene, "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(lineCount(r.err), 1);
    EXPECT_NE(r.err.find(scene + ":2:1: unknown key 'shinyness'"), std::string::npos) << r.err;
    r = run({"render", "--scene", scratch_.file("missing.toml"), "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));
}

// Issue 20: a missing mesh in a scene file named only the mesh, not the scene line that asked
// for it, and [output] file was relative to the working directory instead of the scene file.
TEST_F(ExitCodes, Input3ForAMissingMeshNamesTheSceneFileAndLine) {
    fs::create_directories(scratch_.path() / "scenes");
    const std::string scene = scratch_.write(
        "scenes/s.toml", "[output]\nfile = \"out.png\"\n[[object]]\nmesh = \"gone.obj\"\n");
    CliRun r = run({"render", "--scene", scene});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(r.err, "shadelab: error: " + scene +
                         ":4:8: mesh: " + scratch_.file("scenes/gone.obj") +
                         ": cannot open: No such file or directory\n");
    EXPECT_FALSE(fs::exists(scratch_.file("scenes/out.png")));
}

TEST_F(ExitCodes, SceneOutputIsWrittenBesideTheSceneFile) {
    fs::create_directories(scratch_.path() / "scenes");
    const std::string scene = scratch_.write(
        "scenes/s.toml",
        "[output]\nfile = \"out.png\"\nsize = [8, 8]\n[[object]]\nmesh = \"cube\"\n");
    ASSERT_NE(fs::current_path(), scratch_.path() / "scenes");
    CliRun r = run({"render", "--scene", scene});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(scratch_.file("scenes/out.png")));
    EXPECT_FALSE(fs::exists(fs::current_path() / "out.png"));
}

TEST_F(ExitCodes, Output4WhenTheImageCannotBeWrittenLeavingNoTemporaryFile) {
    CliRun r = run({"render", "cube", "--size", "8x8", "-o", scratch_.file("no/such/a.png")});
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_EQ(lineCount(r.err), 1);
    EXPECT_NE(r.err.find(scratch_.file("no/such/a.png")), std::string::npos) << r.err;
    // The output names a folder: the image is written beside it and cannot replace it.
    fs::create_directories(scratch_.path() / "folder.png");
    r = run({"render", "cube", "--size", "8x8", "-o", scratch_.file("folder.png")});
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_TRUE(fs::is_directory(scratch_.path() / "folder.png"));
    EXPECT_TRUE(noTemporaryFilesLeft());
}

TEST_F(ExitCodes, Limit5ForAHugeImageAtOnceBeforeAnyAllocation) {
    CliRun r = run({"render", "cube", "--size", "100000x100000", "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 5);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    if (!kSanitizedBuild) {
        EXPECT_LT(r.maxRssMb, 64.0);
    }
    // Within the side limit but over the samples (16 bytes each while rendering).
    r = run(
        {"render", "cube", "--size", "16384x16384", "--ssaa", "2", "-o", scratch_.file("a.png")});
    EXPECT_EQ(r.exitCode, 5);
    EXPECT_NE(r.err.find("over the limit of 67108864"), std::string::npos) << r.err;
    if (!kSanitizedBuild) {
        EXPECT_LT(r.maxRssMb, 64.0);
    }
    // A scene file that never ends.
    r = run({"render", "--scene", "/dev/zero", "-o", scratch_.file("a.png")});
    EXPECT_FALSE(r.hung);
    EXPECT_EQ(r.exitCode, 5) << r.err;
    EXPECT_NE(r.err.find("over the limit of"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));
}

TEST_F(ExitCodes, Limit5WhenMemoryRunsOutRenderingAnAllowedImage) {
    if (kSanitizedBuild) GTEST_SKIP() << "a limit on address space cannot work under sanitizers";
    // 8192 x 8192 samples are allowed; with SSAA their colours need 768 MiB: with 512 MiB of
    // address space the render runs out of memory, and says so.
    CliLimits limits;
    limits.addressSpaceBytes = 512LL << 20;
    CliRun r =
        run({"render", "cube", "--size", "4096x4096", "--ssaa", "2", "-o", scratch_.file("a.png")},
            limits);
    EXPECT_TRUE(r.exited) << "signal " << r.signal;
    EXPECT_EQ(r.exitCode, 5) << r.err;
    EXPECT_EQ(r.err, "shadelab: error: out of memory\n");
    EXPECT_FALSE(fs::exists(scratch_.file("a.png")));
}

// Found while writing these tests: when a worker thread could not be started (no address space
// left for its stack), the exception unwound past the threads already running and aborted.
TEST_F(ExitCodes, ThreadsThatCannotStartAreDoneWithoutAndTheImageIsTheSame) {
    if (kSanitizedBuild) GTEST_SKIP() << "a limit on address space cannot work under sanitizers";
    CliRun r = run({"render", "sphere:16:32", "--size", "64x64", "--threads", "1", "-o",
                    scratch_.file("one.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    CliLimits limits;
    limits.addressSpaceBytes = 256LL << 20;  // room for some 8 MiB thread stacks, not for 200
    r = run({"render", "sphere:16:32", "--size", "64x64", "--threads", "200", "-o",
             scratch_.file("many.png")},
            limits);
    EXPECT_TRUE(r.exited) << "signal " << r.signal << ": " << r.err;
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readWholeFile(scratch_.file("many.png")), readWholeFile(scratch_.file("one.png")));
}

TEST_F(ExitCodes, AnInterruptedRunLeavesTheEarlierImageIntact) {
    const std::string image = scratch_.file("a.png");
    ASSERT_EQ(run({"render", "cube", "--size", "16x16", "-o", image}).exitCode, 0);
    const std::string before = readWholeFile(image);
    // A render of some seconds, killed a moment after it starts.
    CliLimits limits;
    limits.interruptSeconds = 0.05;
    CliRun r = run({"render", "sphere:64:128", "--size", "2048x2048", "--ssaa", "2", "--threads",
                    "1", "-o", image},
                   limits);
    if (r.exited) GTEST_SKIP() << "the render finished before it could be interrupted";
    EXPECT_EQ(r.signal, SIGKILL);
    EXPECT_EQ(readWholeFile(image), before);
}

}  // namespace
}  // namespace shadelab
