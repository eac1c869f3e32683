// A sweep through the command: `shadelab batch --list` prints jobs that, run as a JSON Lines
// file, give the same files as the sweep itself, and each file is the one `shadelab render`
// writes for the job's arguments.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/shell_cli_fixture.h"
#include "shadelab/batch/sweep.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::ShellCliTest;
using testing::slurp;

class SweepCliTest : public ShellCliTest {};

std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The files under folder, relative to it.
std::set<std::string> filesUnder(const fs::path& folder) {
    std::set<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file()) files.insert(entry.path().lexically_relative(folder).string());
    return files;
}

TEST_F(SweepCliTest, ListedJobsAndTheSweepGiveTheImagesRenderGives) {
    fs::create_directories(dir_ / "meshes");
    fs::copy_file(fs::path(SHADELAB_TEST_DATA_DIR) / "good/cube_mixed_forms.obj",
                  dir_ / "meshes/mixed.obj");
    fs::copy_file(fs::path(SHADELAB_TEST_DATA_DIR) / "good/cube_ascii.stl",
                  dir_ / "meshes/ascii.stl");
    write("sweep.toml", R"(
mesh = ["meshes/*", "sphere:12:24"]
output = "{mesh}/{azimuth}_{lighting}.png"
depth = "{mesh}/{azimuth}_{lighting}_depth.npy"
[options]
size = [40, 32]
shading = "phong"
two_sided = true
[views]
azimuth = [0, 45]
elevation = [20]
[sweep]
lighting = [{ label = "red", options = { light = ["position=-3,3,3 diffuse=1,0,0"], ks = 0.5 } },
            { label = "two", options = { light = ["position=2,3,4", { position = [-2, 1, 3] }] } }]
)");
    RunResult list = run("batch --list " + quoted(path("sweep.toml")));
    ASSERT_EQ(list.exitCode, 0) << list.err;
    write("jobs.jsonl", list.out);
    RunResult fromList = run("batch " + quoted(path("jobs.jsonl")) + " -o " + quoted(path("D1")));
    ASSERT_EQ(fromList.exitCode, 0) << fromList.err;
    RunResult fromSweep = run("batch " + quoted(path("sweep.toml")) + " -o " + quoted(path("D2")));
    ASSERT_EQ(fromSweep.exitCode, 0) << fromSweep.err;

    SweepJobs jobs(loadSweep(path("sweep.toml")));
    ASSERT_EQ(jobs.size(), 12u);
    std::set<std::string> expected{"report.jsonl"};
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        BatchJob job = jobs.job(i);
        ASSERT_EQ(job.dataOutputs.size(), 2u);
        fs::create_directories(dir_ / "R" / fs::path(job.output).parent_path());
        // The outputs first: the job's arguments end with "-- MESH".
        std::string command = "render -o " + quoted(path("R/" + job.output)) + " --depth " +
                              quoted(path("R/" + job.dataOutputs[1]));
        for (const std::string& arg : job.args) command += " " + quoted(arg);
        RunResult render = run(command);
        ASSERT_EQ(render.exitCode, 0) << command << "\n" << render.err;
        for (const std::string& name : {job.output, job.dataOutputs[1]}) {
            expected.insert(name);
            std::string bytes = slurp(dir_ / "R" / name);
            ASSERT_FALSE(bytes.empty()) << name;
            EXPECT_EQ(slurp(dir_ / "D1" / name), bytes) << name;
            EXPECT_EQ(slurp(dir_ / "D2" / name), bytes) << name;
        }
    }
    EXPECT_EQ(filesUnder(dir_ / "D1"), expected);
    EXPECT_EQ(filesUnder(dir_ / "D2"), expected);
    EXPECT_TRUE(expected.count("mixed/45_two.png"));
    EXPECT_TRUE(expected.count("sphere-12-24/0_red_depth.npy"));
}

TEST_F(SweepCliTest, ABadSweepIsAnInputErrorNamingItsLine) {
    write("sweep.toml", "output = \"{index}.png\"\n[sweep]\nshininess = [4, \"x\"]\n");
    RunResult result = run("batch " + quoted(path("sweep.toml")) + " -o " + quoted(path("D")));
    EXPECT_EQ(result.exitCode, 3);
    EXPECT_NE(result.err.find(path("sweep.toml") + ":3:17: 'shininess' in [sweep]: expected "),
              std::string::npos)
        << result.err;
    RunResult list = run("batch --list " + quoted(path("sweep.toml")));
    EXPECT_EQ(list.exitCode, 3);
    EXPECT_EQ(list.out, "");
}

}  // namespace
}  // namespace shadelab
