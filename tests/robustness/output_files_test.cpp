// What `-o` does with the paths a shell user gives it (issue 20): a symbolic link is followed and
// its target written, a FIFO or a device is written to and never replaced, an existing file
// keeps its mode, and "-" is standard output. Checked on the real executable, and on the scene
// writer, which writes through the same helper (core/output_file.h).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "robustness/cli_process.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::readWholeFile;
using testing::runCli;
using testing::ScratchDir;

const std::vector<std::string> kRenderCube = {"render", "cube", "--size", "24x16"};

class OutputFiles : public ::testing::Test {
protected:
    ScratchDir scratch_{::testing::UnitTest::GetInstance()->current_test_info()->name()};

    CliRun renderTo(const std::string& path) {
        std::vector<std::string> args = kRenderCube;
        args.insert(args.end(), {"-o", path});
        return runCli(args, scratch_.path());
    }
    // The bytes `render cube` writes to a new regular file.
    std::string referencePng() {
        const std::string path = scratch_.file("reference.png");
        CliRun r = renderTo(path);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::string bytes = readWholeFile(path);
        fs::remove(path);
        return bytes;
    }
    bool noTemporaryFilesUnder(const fs::path& dir) const {
        for (const auto& entry : fs::recursive_directory_iterator(dir))
            if (entry.path().filename().string().find(".tmp") != std::string::npos) return false;
        return true;
    }
};

bool isPng(const std::string& bytes) { return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

TEST_F(OutputFiles, ASymbolicLinkIsFollowedAndItsTargetReplaced) {
    fs::create_directories(scratch_.path() / "real");
    scratch_.write("real/image.png", "earlier contents");
    fs::create_symlink("real/image.png", scratch_.path() / "link.png");
    CliRun r = renderTo(scratch_.file("link.png"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::is_symlink(fs::symlink_status(scratch_.path() / "link.png")));
    EXPECT_EQ(fs::read_symlink(scratch_.path() / "link.png"), "real/image.png");
    EXPECT_EQ(readWholeFile(scratch_.path() / "real/image.png"), referencePng());
    EXPECT_TRUE(noTemporaryFilesUnder(scratch_.path()));
}

TEST_F(OutputFiles, ADanglingLinkGetsItsTargetCreated) {
    fs::create_directories(scratch_.path() / "real");
    fs::create_symlink(scratch_.path() / "real/new.png", scratch_.path() / "link.png");
    CliRun r = renderTo(scratch_.file("link.png"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(scratch_.path() / "link.png")));
    EXPECT_TRUE(isPng(readWholeFile(scratch_.path() / "real/new.png")));
}

TEST_F(OutputFiles, AnExistingFileKeepsItsMode) {
    const std::string path = scratch_.write("kept.png", "earlier contents");
    fs::permissions(path, fs::perms(0640));
    CliRun r = renderTo(path);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(fs::status(path).permissions(), fs::perms(0640));
    EXPECT_TRUE(isPng(readWholeFile(path)));
}

// The image goes into the FIFO, which is still a FIFO afterwards. The test holds the FIFO open
// for writing too, so that reading never blocks or sees an end while the child runs.
TEST_F(OutputFiles, AFifoIsWrittenToAndNotReplaced) {
    const std::string path = scratch_.file("pipe");
    ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << std::strerror(errno);
    int reader = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    int keepOpen = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(keepOpen, 0);
    std::atomic<bool> done{false};
    CliRun r;
    std::thread child([&] {
        r = renderTo(path);
        done = true;
    });
    std::string received;
    char buffer[65536];
    for (;;) {
        const bool finished = done;
        ssize_t n = ::read(reader, buffer, sizeof buffer);
        if (n > 0) {
            received.append(buffer, static_cast<std::size_t>(n));
        } else if (finished) {
            break;  // the child has exited and the FIFO is drained
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    child.join();
    ::close(keepOpen);
    ::close(reader);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(path)));
    EXPECT_EQ(received, referencePng());
    EXPECT_TRUE(noTemporaryFilesUnder(scratch_.path()));
}

// As root, a rename over /dev/null would replace the system's device, so the device written is
// a copy of it (the same major and minor numbers) in the scratch folder; without the right to
// make one, rename over /dev/null is refused anyway and /dev/null itself is safe to use.
TEST_F(OutputFiles, ACharacterDeviceIsWrittenToAndStaysADevice) {
    struct stat null {};
    ASSERT_EQ(::stat("/dev/null", &null), 0);
    std::string path = scratch_.file("null");
    if (::mknod(path.c_str(), S_IFCHR | 0666, null.st_rdev) != 0) path = "/dev/null";
    CliRun r = renderTo(path);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    struct stat after {};
    ASSERT_EQ(::lstat(path.c_str(), &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_rdev, null.st_rdev);
    EXPECT_TRUE(noTemporaryFilesUnder(scratch_.path()));
}

// The child runs in the test's working directory, where a file named "-" would appear.
TEST_F(OutputFiles, DashWritesTheImageToStandardOutput) {
    const bool dashFileBefore = fs::exists("-");
    CliRun r = renderTo("-");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, referencePng());
    EXPECT_EQ(fs::exists("-"), dashFileBefore);
}

// /dev/stdout is a link to /proc/self/fd/1, whose own link text ("pipe:[1234]", or the file the
// shell opened) is no path to write a temporary file beside. The tests name /proc/self/fd/1
// itself: no regression can rename over that, as one could over the system's /dev/stdout.
TEST_F(OutputFiles, TheStandardOutputDescriptorAsAFileNameIsWrittenInPlace) {
    // The child's standard output is a regular file here (runCli's capture).
    CliRun toFile = renderTo("/proc/self/fd/1");
    EXPECT_EQ(toFile.exitCode, 0) << toFile.err;
    EXPECT_EQ(toFile.out, referencePng());
    EXPECT_TRUE(noTemporaryFilesUnder(scratch_.path()));
    // And a pipe, as in `shadelab render ... -o /dev/stdout | display`.
    const std::string command =
        std::string(SHADELAB_CLI_PATH) + " render cube --size 24x16 -o /proc/self/fd/1 2>/dev/null";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string received;
    char buffer[65536];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        received.append(buffer, n);
    EXPECT_EQ(::pclose(pipe), 0);
    EXPECT_EQ(received, referencePng());
}

TEST_F(OutputFiles, MeshRepairFollowsLinksAndWritesDashToStandardOutput) {
    fs::create_symlink("target.obj", scratch_.path() / "link.obj");
    CliRun toLink =
        runCli({"mesh", "repair", "cube", "-o", scratch_.file("link.obj")}, scratch_.path());
    EXPECT_EQ(toLink.exitCode, 0) << toLink.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(scratch_.path() / "link.obj")));
    const std::string mesh = readWholeFile(scratch_.path() / "target.obj");
    EXPECT_NE(mesh.find("\nf "), std::string::npos);
    // "-o -.obj" would be a file; "-" alone is standard output, in the format of OBJ.
    CliRun toDash = runCli({"mesh", "repair", "cube", "-o", "-"}, scratch_.path());
    EXPECT_EQ(toDash.exitCode, 0) << toDash.err;
    EXPECT_EQ(toDash.out, mesh);
    EXPECT_NE(toDash.err.find("after repair:"), std::string::npos) << toDash.err;
}

TEST_F(OutputFiles, TheSceneWriterFollowsLinksAndKeepsTheMode) {
    const std::string target = scratch_.write("scene.toml", "");
    fs::permissions(target, fs::perms(0600));
    fs::create_symlink("scene.toml", scratch_.path() / "link.toml");
    saveSceneFile(demoScene(), scratch_.file("link.toml"));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(scratch_.path() / "link.toml")));
    EXPECT_EQ(fs::status(target).permissions(), fs::perms(0600));
    EXPECT_NE(readWholeFile(target).find("[render]"), std::string::npos);
}

TEST_F(OutputFiles, AFolderIsAnOutputErrorNamingIt) {
    const std::string path = scratch_.path().string();
    try {
        writeOutputFile(path, "x", 1);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Output);
        EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write: ", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace shadelab
