// JSON Lines jobs: each key and value becomes the render argument the CLI (and the Python
// package) would take, a bad line is a job error naming the file and line, and the file is read
// a job at a time.
#include "shadelab/batch/jsonl_jobs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shadelab/core/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using Args = std::vector<std::string>;

BatchJob parse(const std::string& line, const std::string& baseDir = "") {
    return jobFromJson(line, 4, "jobs.jsonl:5", baseDir);
}

TEST(JsonlJobs, ValuesBecomeTheCommandLinesText) {
    BatchJob job = parse(
        R"({"mesh": "cube", "size": [256, 128], "shading": "flat", "shininess": 16,)"
        R"( "ks": 0.1, "ambient": [0.5, 0.25, 1], "two_sided": true, "srgb": false,)"
        R"( "terms": ["ambient", "diffuse"], "ssaa": 2.0, "azimuth": -30, "output": "a.png"})");
    ASSERT_EQ(job.error, "");
    EXPECT_EQ(job.args,
              (Args{"--size=256x128", "--shading=flat", "--shininess=16", "--ks=0.1",
                    "--ambient=0.5,0.25,1", "--two-sided=on", "--srgb=off",
                    "--terms=ambient,diffuse", "--ssaa=2", "--azimuth=-30", "--", "cube"}));
    EXPECT_EQ(job.output, "a.png");
    EXPECT_EQ(job.index, 4u);
    EXPECT_EQ(job.source, "jobs.jsonl:5");
    EXPECT_EQ(job.groupKey, "cube");
}

TEST(JsonlJobs, NumbersAreTheShortestTextThatReadsBack) {
    BatchJob job =
        parse(R"({"ks": 0.30000000000000004, "kd": 1e-7, "ka": 1.5e300, "output": "a"})");
    ASSERT_EQ(job.error, "");
    EXPECT_EQ(job.args, (Args{"--ks=0.30000000000000004", "--kd=1e-07", "--ka=1.5e+300"}));
}

TEST(JsonlJobs, LightsAreStringsObjectsOrListsInOrder) {
    BatchJob job = parse(R"({"light": ["position=1,2,3", {"position": [0, 5, 0], "type": "spot",)"
                         R"( "diffuse": [1, 0, 0]}], "output": "a.png"})");
    ASSERT_EQ(job.error, "");
    EXPECT_EQ(job.args,
              (Args{"--light=position=1,2,3", "--light=position=0,5,0 type=spot diffuse=1,0,0"}));
    BatchJob one = parse(R"({"light": {"position": [1, 1, 1]}, "output": "a.png"})");
    EXPECT_EQ(one.args, (Args{"--light=position=1,1,1"}));
}

TEST(JsonlJobs, PathsAreRelativeToTheJobsFilesFolder) {
    BatchJob job = parse(R"({"mesh": "meshes/a.obj", "scene": "../s.toml", "output": "a.png",)"
                         R"( "depth": "d/a.npy", "object_id": "id.png"})",
                         "/data/jobs");
    ASSERT_EQ(job.error, "");
    EXPECT_EQ(job.args, (Args{"--scene=/data/s.toml", "--", "/data/jobs/meshes/a.obj"}));
    // Outputs stay relative to the batch folder.
    EXPECT_EQ(job.dataOutputs, (Args{"--depth", "d/a.npy", "--object-id", "id.png"}));
    EXPECT_EQ(job.groupKey, "/data/jobs/meshes/a.obj");
    // Absolute paths and primitives are kept as they are.
    EXPECT_EQ(parse(R"({"mesh": "/m/a.obj", "output": "a"})", "/data").args,
              (Args{"--", "/m/a.obj"}));
    EXPECT_EQ(parse(R"({"mesh": "sphere:8:16", "output": "a"})", "/data").args,
              (Args{"--", "sphere:8:16"}));
    // A scene's jobs are grouped by the scene.
    EXPECT_EQ(parse(R"({"scene": "s.toml", "output": "a"})", "/data").groupKey, "/data/s.toml");
}

TEST(JsonlJobs, AnUnknownKeyGoesToTheParserForItsMessage) {
    BatchJob job = parse(R"({"shinyness": 3, "output": "a.png"})");
    EXPECT_EQ(job.error, "");
    EXPECT_EQ(job.args, (Args{"--shinyness=3"}));
}

TEST(JsonlJobs, BadLinesAreJobErrorsNamingTheSource) {
    auto errorOf = [](const std::string& line) { return parse(line).error; };
    EXPECT_EQ(errorOf(R"({"mesh": "cube"})"),
              "jobs.jsonl:5: missing \"output\": the image's name under the batch folder");
    EXPECT_EQ(errorOf(R"([1, 2])"), "jobs.jsonl:5: expected a JSON object, got [1,2]");
    EXPECT_EQ(errorOf(R"({"ks": null, "output": "a"})"),
              "jobs.jsonl:5: ks: expected a string, a number, a boolean or an array, got null");
    EXPECT_EQ(errorOf(R"({"eye": [[1, 2], 3], "output": "a"})"),
              "jobs.jsonl:5: eye: expected an array of numbers, got [[1,2],3]");
    EXPECT_EQ(errorOf(R"({"size": [1, 2, 3], "output": "a"})"),
              "jobs.jsonl:5: size: expected [width, height] or \"WxH\", got [1,2,3]");
    EXPECT_EQ(errorOf(R"({"mesh": 3, "output": "a"})"),
              "jobs.jsonl:5: mesh: expected a file name, got 3");
    EXPECT_EQ(errorOf(R"({"stats": true, "output": "a"})"),
              "jobs.jsonl:5: 'stats' is not an option of a batch job: give shadelab batch "
              "--stats for every job's counters");
    for (const char* key : {"frames", "script", "help", "o"})
        EXPECT_NE(errorOf(std::string(R"({")") + key + R"(": 1, "output": "a"})")
                      .find("is not an option of a batch job"),
                  std::string::npos)
            << key;
    std::string malformed = errorOf(R"({"mesh": "cube",)");
    EXPECT_EQ(malformed.rfind("jobs.jsonl:5: malformed JSON: ", 0), 0u) << malformed;
    // A job that cannot be read has nothing to run.
    BatchJob job = parse(R"({"mesh": "cube", "ks": null, "output": "a"})");
    EXPECT_TRUE(job.args.empty());
}

TEST(JsonlJobs, ToJsonReadsBackAsTheSameJob) {
    BatchJob job =
        parse(R"({"mesh": "sphere:8:16", "size": [64, 32], "two-sided": true, "light":)"
              R"( ["position=1,2,3", "position=0,1,0"], "output": "x/a.png", "depth": "x/a.npy"})");
    ASSERT_EQ(job.error, "");
    std::string line = jobToJson(job);
    BatchJob again = jobFromJson(line, 4, "jobs.jsonl:5", "/elsewhere");
    EXPECT_EQ(again.error, "");
    EXPECT_EQ(again.args, job.args);
    EXPECT_EQ(again.output, job.output);
    EXPECT_EQ(again.dataOutputs, job.dataOutputs);
    // A file's path is printed absolute, so that the line reads the same file from anywhere.
    BatchJob file = parse(R"({"mesh": "a.obj", "output": "a.png"})", "rel");
    BatchJob moved = jobFromJson(jobToJson(file), 0, "x", "/elsewhere");
    EXPECT_EQ(moved.args.back(), (fs::absolute("rel") / "a.obj").lexically_normal().string());
}

class JsonlFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_jsonl_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(JsonlFileTest, BlankLinesAreSkippedAndLinesKeepTheirNumbers) {
    std::string path = (dir_ / "jobs.jsonl").string();
    std::ofstream(path) << "{\"mesh\": \"cube\", \"output\": \"a.png\"}\n\n   \n"
                           "{\"mesh\": \"m.obj\", \"output\": \"b.png\"}\r\n"
                           "{oops\n";
    JsonlJobs jobs(path);
    ASSERT_EQ(jobs.size(), 3u);
    EXPECT_EQ(jobs.job(0).source, path + ":1");
    BatchJob second = jobs.job(1);
    EXPECT_EQ(second.source, path + ":4");
    EXPECT_EQ(second.index, 1u);
    EXPECT_EQ(second.args.back(), (dir_ / "m.obj").string());
    EXPECT_EQ(jobs.job(2).error.rfind(path + ":5: malformed JSON", 0), 0u);
    // Read on demand: the same job again, in any order.
    EXPECT_EQ(jobs.job(0).output, "a.png");
}

TEST_F(JsonlFileTest, AMissingFileIsAnInputErrorNamingIt) {
    std::string path = (dir_ / "missing.jsonl").string();
    try {
        JsonlJobs jobs(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()), path + ": cannot open: No such file or directory");
    }
}

TEST(JsonlJobs, JobsInMemoryAreNumberedFromOne) {
    JsonlJobs jobs({R"({"mesh": "cube", "output": "a.png"})", R"({"output": 3})"}, "/base");
    ASSERT_EQ(jobs.size(), 2u);
    EXPECT_EQ(jobs.job(0).args, (Args{"--", "cube"}));
    EXPECT_EQ(jobs.job(1).error, "jobs:2: output: expected a file name, got 3");
}

TEST(JsonlJobs, OpenJobsTellsTheFormatByTheExtension) {
    try {
        openJobs("jobs.csv");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Usage);
        EXPECT_NE(std::string(e.what()).find("expected a .jsonl"), std::string::npos);
    }
}

}  // namespace
}  // namespace shadelab
