// The BatchRunner's library entry points: runJobs (a Dask worker's chunk) returns the reports in
// the order given and writes no report; a job without an output hands its image to onImage;
// run appends the report and keeps its cache for the next call.
#include "shadelab/batch/batch_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "shadelab/batch/jsonl_jobs.h"
#include "shadelab/core/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class BatchRunnerTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_runner_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                std::to_string(::getpid()));
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST_F(BatchRunnerTest, RunJobsReturnsTheReportsInOrderAndWritesNoReport) {
    JsonlJobs source({R"({"mesh": "cube", "size": [16, 16], "output": "a.png"})",
                      R"({"mesh": "cube", "ks": "x", "output": "b.png"})",
                      R"({"mesh": "sphere:8:16", "size": [16, 16], "output": "c/d.ppm"})"},
                     "");
    std::vector<BatchJob> jobs;
    for (std::size_t i = source.size(); i-- > 0;) jobs.push_back(source.job(i));  // any order
    BatchOptions options;
    options.outputDir = dir_.string();
    options.workers = 2;
    BatchRunner runner(options);
    std::vector<JobReport> reports = runner.runJobs(jobs);
    ASSERT_EQ(reports.size(), 3u);
    EXPECT_EQ(reports[0].index, 2u);
    EXPECT_EQ(reports[0].output, "c/d.ppm");
    EXPECT_EQ(reports[0].status, JobStatus::Ok);
    EXPECT_EQ(reports[1].index, 1u);
    EXPECT_EQ(reports[1].status, JobStatus::Error);
    EXPECT_EQ(reports[1].error, "jobs:2: --ks: expected a number, got 'x'");
    EXPECT_EQ(reports[2].status, JobStatus::Ok);
    EXPECT_TRUE(fs::exists(dir_ / "a.png"));
    EXPECT_TRUE(fs::exists(dir_ / "c/d.ppm"));
    EXPECT_FALSE(fs::exists(dir_ / "report.jsonl"));
    // Again: the files are there, so the jobs are skipped.
    reports = runner.runJobs(jobs);
    EXPECT_EQ(reports[0].status, JobStatus::Skipped);
    EXPECT_EQ(reports[2].status, JobStatus::Skipped);
}

TEST_F(BatchRunnerTest, AJobWithoutAnOutputGivesItsImageToOnImage) {
    BatchJob panel;
    panel.index = 7;
    panel.source = "sheet: panel 7";
    panel.args = {"--size=24x16", "--", "torus"};
    std::mutex mutex;
    std::map<std::size_t, Image> images;
    BatchOptions options;
    options.outputDir = dir_.string();
    options.onImage = [&](std::size_t index, Image image) {
        std::lock_guard lock(mutex);
        images.emplace(index, std::move(image));
    };
    BatchRunner runner(options);
    std::vector<JobReport> reports = runner.runJobs({panel});
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].status, JobStatus::Ok) << reports[0].error;
    ASSERT_EQ(images.count(7), 1u);
    EXPECT_EQ(images.at(7).width, 24);
    EXPECT_EQ(images.at(7).height, 16);
    // Nothing but the folder itself.
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(BatchRunnerTest, RunAppendsAReportLinePerJobAndCountsThem) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / "jobs.jsonl") << R"({"mesh": "cube", "size": [8, 8], "output": "a.png"})"
                                       << "\n"
                                       << R"({"mesh": "nope.obj", "output": "b.png"})"
                                       << "\n";
    JsonlJobs jobs((dir_ / "jobs.jsonl").string());
    BatchOptions options;
    options.outputDir = (dir_ / "out").string();
    options.stats = true;
    std::vector<std::string> errors;
    options.onReport = [&](const JobReport& report) {
        if (report.status == JobStatus::Error) errors.push_back(report.error);
    };
    BatchRunner runner(options);
    BatchSummary summary = runner.run(jobs);
    EXPECT_EQ(summary.ok, 1u);
    EXPECT_EQ(summary.failed, 1u);
    EXPECT_EQ(summary.skipped, 0u);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], (dir_ / "jobs.jsonl").string() + ":2: " + (dir_ / "nope.obj").string() +
                             ": cannot open: No such file or directory");
    std::string report = slurp(dir_ / "out/report.jsonl");
    EXPECT_EQ(report.rfind("{\"job\": 0, \"output\": \"a.png\", \"status\": \"ok\", \"error\": "
                           "null, \"ms\": ",
                           0),
              0u)
        << report;
    EXPECT_NE(report.find("\"stats\": {\"load_ms\": "), std::string::npos);
    EXPECT_NE(report.find("\n{\"job\": 1, \"output\": \"b.png\", \"status\": \"error\", "
                          "\"error\": \""),
              std::string::npos);
    // A second run of the same runner: the first job is skipped, the report rewritten with one
    // line per job.
    summary = runner.run(jobs);
    EXPECT_EQ(summary.skipped, 1u);
    EXPECT_EQ(summary.failed, 1u);
    std::string rewritten = slurp(dir_ / "out/report.jsonl");
    EXPECT_EQ(std::count(rewritten.begin(), rewritten.end(), '\n'), 2);
    EXPECT_NE(rewritten.find("\"status\": \"skipped\""), std::string::npos);
}

TEST(BatchReport, ALineIsJsonWithTheErrorEscaped) {
    JobReport report;
    report.index = 3;
    report.output = "a/b.png";
    report.status = JobStatus::Error;
    report.error = "jobs.jsonl:4: \"x\"\tbad";
    report.ms = 2.41449;
    EXPECT_EQ(reportLine(report),
              "{\"job\": 3, \"output\": \"a/b.png\", \"status\": \"error\", \"error\": "
              "\"jobs.jsonl:4: \\\"x\\\"\\tbad\", \"ms\": 2.41}");
}

}  // namespace
}  // namespace shadelab
