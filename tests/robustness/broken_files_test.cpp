// Every broken file we know of, given to the real `shadelab render` in a child process: our
// corpus (tests/data/bad, meshes and scene files) and the broken files of Debian's
// assimp-testmodels and openscad-testing-data. Each must be refused with a non-zero exit, one
// line on standard error naming the file, no signal, no hang, and within the stated memory
// limit: under 256 MB, with the address space capped at 1 GiB (so that an allocation sized by a
// lying header fails instead of succeeding lazily). How fast a file is refused is not asserted:
// speed belongs to bench/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "robustness/cli_process.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::CliLimits;
using testing::CliRun;
using testing::kSanitizedBuild;
using testing::lineCount;
using testing::runCli;
using testing::ScratchDir;

constexpr double kMaxRssMb = 256.0;
constexpr long long kAddressSpaceBytes = 1LL << 30;

const fs::path kAssimpModels = "/usr/share/assimp/models";
const fs::path kOpenscadStl = "/usr/share/openscad/testdata/stl";

std::vector<std::string> filesIn(const fs::path& folder) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file()) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

bool isSceneFile(const std::string& path) { return fs::path(path).extension() == ".toml"; }

// Refuses path the way the issue asks; returns the exit code for the caller's own checks.
int expectRefusedCleanly(const std::string& path, const ScratchDir& scratch) {
    const std::string output = scratch.file("out.png");
    std::vector<std::string> args = {"render"};
    if (isSceneFile(path)) args.push_back("--scene");
    args.insert(args.end(), {path, "-o", output});
    CliLimits limits;
    if (!kSanitizedBuild) limits.addressSpaceBytes = kAddressSpaceBytes;
    CliRun run = runCli(args, scratch.path(), limits);

    EXPECT_FALSE(run.hung) << path << ": still running after " << limits.hangSeconds << " s";
    EXPECT_TRUE(run.exited) << path << ": ended by signal " << run.signal;
    EXPECT_NE(run.exitCode, 0) << path << " was accepted";
    EXPECT_EQ(lineCount(run.err), 1) << path << ": " << run.err;
    EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
    EXPECT_EQ(run.err.rfind("shadelab: error: ", 0), 0u) << run.err;
    // Sanitizers keep shadow memory and quarantines of their own; the bound is for the program.
    if (!kSanitizedBuild) {
        EXPECT_LT(run.maxRssMb, kMaxRssMb) << path;
    }
    EXPECT_FALSE(fs::exists(output)) << path << ": an image was written";
    for (const auto& entry : fs::directory_iterator(scratch.path()))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    return run.exitCode;
}

TEST(BrokenFiles, OurCorpusIsRefusedCleanlyByTheCommand) {
    ScratchDir scratch("broken_ours");
    std::vector<std::string> files = filesIn(std::string(SHADELAB_TEST_DATA_DIR) + "/bad");
    int meshes = 0, scenes = 0;
    for (const std::string& path : files) {
        if (fs::path(path).extension() == ".py") continue;
        (isSceneFile(path) ? scenes : meshes) += 1;
        int code = expectRefusedCleanly(path, scratch);
        // Broken input is exit 3, an image over the sample limit exit 5 (the README's table).
        EXPECT_TRUE(code == 3 || code == 5) << path << ": exit " << code;
    }
    EXPECT_GE(meshes, 80);
    EXPECT_GE(scenes, 12);
}

TEST(BrokenFiles, AssimpInvalidModelsAreRefusedCleanlyByTheCommand) {
    if (!fs::exists(kAssimpModels / "invalid")) GTEST_SKIP() << "assimp-testmodels not installed";
    ScratchDir scratch("broken_assimp");
    // Every file in invalid/ (empty files of many formats, malformed OBJ, an OFF declaring
    // 353535235358 vertices) and OFF/invalid.off (a face of zero vertices).
    std::vector<std::string> files = filesIn(kAssimpModels / "invalid");
    files.push_back((kAssimpModels / "OFF/invalid.off").string());
    EXPECT_GE(files.size(), 10u);
    for (const std::string& path : files) EXPECT_EQ(expectRefusedCleanly(path, scratch), 3) << path;
}

TEST(BrokenFiles, OpenscadBrokenStlFilesAreRefusedCleanlyByTheCommand) {
    if (!fs::exists(kOpenscadStl)) GTEST_SKIP() << "openscad-testing-data not installed";
    ScratchDir scratch("broken_openscad");
    // OpenSCAD's own tests expect these to be rejected: an empty file, a solid without facets,
    // a coordinate "blah", a facet loop of 4 vertices, and a control byte inside a number.
    for (const char* name :
         {"empty.stl", "empty2.stl", "invalidvertex.stl", "toomanyvertices.stl", "unparseable.stl"})
        EXPECT_EQ(expectRefusedCleanly((kOpenscadStl / name).string(), scratch), 3) << name;
}

}  // namespace
}  // namespace shadelab
