// `shadelab batch` through the built executable: every job's files byte for byte those of
// `shadelab render` with the same options, broken jobs reported with the CLI's messages while
// the rest render, a batch killed at several moments and run again, shards, the mesh cache's
// bound and the report.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/shell_cli_fixture.h"

extern char** environ;

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::slurp;

std::string quote(const std::string& text) { return "'" + text + "'"; }

std::string data(const std::string& name) {
    return std::string(SHADELAB_TEST_DATA_DIR) + "/" + name;
}

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

// Every file under dir by its path relative to dir, with its bytes.
std::map<std::string, std::string> filesUnder(const fs::path& dir, bool withReport = false) {
    std::map<std::string, std::string> files;
    if (!fs::exists(dir)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        std::string relative = fs::relative(entry.path(), dir).string();
        if (relative == "report.jsonl" && !withReport) continue;
        files[relative] = slurp(entry.path());
    }
    return files;
}

std::vector<nlohmann::json> reportOf(const fs::path& dir) {
    std::vector<nlohmann::json> lines;
    std::ifstream in(dir / "report.jsonl");
    std::string line;
    while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
    return lines;
}

// The message `shadelab render` prints after "shadelab: error: ".
std::string messageOf(const RunResult& result) {
    std::string err = result.err;
    const std::string prefix = "shadelab: error: ";
    EXPECT_EQ(err.rfind(prefix, 0), 0u) << err;
    err = err.substr(prefix.size());
    return err.substr(0, err.find('\n'));
}

class BatchCliTest : public testing::ShellCliTest {
protected:
    // A file under the test's folder, its folders made first.
    void put(const std::string& name, const std::string& text) {
        fs::create_directories(fs::path(path(name)).parent_path());
        write(name, text);
    }
    std::string jobs(const std::vector<std::string>& lines,
                     const std::string& name = "jobs.jsonl") {
        std::string text;
        for (const std::string& line : lines) text += line + "\n";
        write(name, text);
        return path(name);
    }
    RunResult batch(const std::string& jobsPath, const std::string& dir,
                    const std::string& extra = "") {
        return run("batch " + quote(jobsPath) + " -o " + quote(dir) + " " + extra);
    }
};

// A job both ways: as a JSON line, and as the shell arguments of `shadelab render`.
struct Pair {
    std::string json, cli;
};

TEST_F(BatchCliTest, EveryJobsFilesAreThoseOfShadelabRender) {
    std::vector<Pair> pairs = {
        {R"("mesh": ")" + data("good/cube_ascii.ply") +
             R"(", "size": [96, 64], "shading": "flat", "azimuth": 30, "output": "flat.png")",
         quote(data("good/cube_ascii.ply")) + " --size 96x64 --shading flat --azimuth 30"},
        {R"("mesh": ")" + data("good/tetrahedron.off") +
             R"(", "size": "80x80", "shading": "gouraud", "ks": 0.7, "shininess": 32,)"
             R"( "output": "sub/dir/gouraud.png")",
         quote(data("good/tetrahedron.off")) +
             " --size 80x80 --shading gouraud --ks 0.7 --shininess 32"},
        {R"("mesh": ")" + data("good/cube_binary.stl") +
             R"(", "size": [72, 72], "shading": "phong", "two_sided": false, "light":)"
             R"( ["position=2,3,4 diffuse=1,0.2,0.2", {"position": [-3, 1, 2], "diffuse":)"
             R"( [0.2, 0.2, 1]}], "output": "lights.png")",
         quote(data("good/cube_binary.stl")) +
             " --size 72x72 --shading phong --two-sided off --light 'position=2,3,4 "
             "diffuse=1,0.2,0.2' --light 'position=-3,1,2 diffuse=0.2,0.2,1'"},
        {R"("mesh": "sphere:16:32", "size": [64, 48], "ambient": [0.3, 0.1, 0.1], "srgb": true,)"
         R"( "ssaa": 2, "output": "sphere.jpg")",
         "sphere:16:32 --size 64x48 --ambient 0.3,0.1,0.1 --srgb on --ssaa 2"},
        {R"("mesh": "torus:1:0.3", "size": [50, 40], "quality": 60, "elevation": 45,)"
         R"( "output": "torus.jpeg")",
         "torus:1:0.3 --size 50x40 --quality 60 --elevation 45"},
        {R"("mesh": "cube", "size": [40, 30], "output": "cube.ppm", "depth": "data/cube.npy",)"
         R"( "normal": "data/cube_n.png", "object_id": "data/cube_id.npy")",
         "cube --size 40x30"},
        {R"("scene": ")" + std::string(SHADELAB_SOURCE_DIR) +
             R"(/examples/receding_floor.toml", "size": [120, 80], "output": "scene.png")",
         "--scene " + quote(std::string(SHADELAB_SOURCE_DIR) + "/examples/receding_floor.toml") +
             " --size 120x80"},
        {R"("size": [48, 48], "shading": "gouraud", "output": "demo.png")",
         "--size 48x48 --shading gouraud"},
    };
    if (fs::exists(kBunny)) {
        pairs.push_back({std::string(R"("mesh": ")") + kBunny +
                             R"(", "size": [96, 96], "azimuth": 40, "output": "bunny/a.png")",
                         quote(kBunny) + " --size 96x96 --azimuth 40"});
        pairs.push_back({std::string(R"("mesh": ")") + kBunny +
                             R"(", "size": [96, 96], "shading": "flat", "output": "bunny/b.png")",
                         quote(kBunny) + " --size 96x96 --shading flat"});
    }
    std::vector<std::string> lines;
    for (const Pair& pair : pairs) lines.push_back("{" + pair.json + "}");
    RunResult result = batch(jobs(lines), path("out"), "--workers 2");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(result.err.find('\r'), std::string::npos);  // no progress line off a terminal
    EXPECT_NE(result.err.find(std::to_string(pairs.size()) + " jobs: " +
                              std::to_string(pairs.size()) + " ok, 0 failed, 0 skipped in "),
              std::string::npos)
        << result.err;

    // The same files from `shadelab render`, one process each.
    std::map<std::string, std::string> expected;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        nlohmann::json job = nlohmann::json::parse(lines[i]);
        std::string outputs = " -o " + quote(path("ref/" + job["output"].get<std::string>()));
        expected[job["output"]] = "";
        for (const char* key : {"depth", "normal", "object_id"}) {
            if (!job.contains(key)) continue;
            std::string flag = std::string(key) == "object_id" ? "object-id" : key;
            outputs += " --" + flag + " " + quote(path("ref/" + job[key].get<std::string>()));
            expected[job[key]] = "";
        }
        fs::create_directories(
            fs::path(path("ref/" + job["output"].get<std::string>())).parent_path());
        for (const char* key : {"depth", "normal", "object_id"})
            if (job.contains(key))
                fs::create_directories(
                    fs::path(path("ref/" + job[key].get<std::string>())).parent_path());
        RunResult render = run("render " + pairs[i].cli + outputs);
        ASSERT_EQ(render.exitCode, 0) << pairs[i].cli << "\n" << render.err;
    }
    std::map<std::string, std::string> got = filesUnder(path("out"));
    std::map<std::string, std::string> want = filesUnder(path("ref"));
    ASSERT_EQ(want.size(), expected.size());
    ASSERT_EQ(got.size(), want.size());
    for (const auto& [name, bytes] : want) {
        ASSERT_TRUE(got.count(name)) << name;
        EXPECT_TRUE(got[name] == bytes) << name << " differs from shadelab render's";
    }
    // DIR holds the outputs and the report, nothing else.
    EXPECT_EQ(filesUnder(path("out"), true).size(), want.size() + 1);

    std::vector<nlohmann::json> report = reportOf(path("out"));
    ASSERT_EQ(report.size(), pairs.size());
    for (std::size_t i = 0; i < report.size(); ++i) {
        EXPECT_EQ(report[i]["job"], i);
        EXPECT_EQ(report[i]["status"], "ok");
        EXPECT_TRUE(report[i]["error"].is_null());
        EXPECT_TRUE(report[i]["ms"].is_number());
        EXPECT_FALSE(report[i].contains("stats"));
    }
}

TEST_F(BatchCliTest, BrokenJobsAreReportedWithTheCliMessageAndTheRestRender) {
    put("bad/outside.png", "");
    fs::create_directories(path("out"));
    fs::create_directory_symlink(path("bad"), path("out/link"));
    const std::string missing = path("missing.obj");
    const std::string broken = data("bad/garbage_coordinate.obj");
    std::vector<std::string> lines = {
        R"({"mesh": "cube", "size": [16, 16], "output": "ok1.png"})",
        R"({"mesh": ")" + missing + R"(", "output": "missing.png"})",
        R"({"mesh": ")" + broken + R"(", "output": "broken.png"})",
        R"({"mesh": "cube", "shading": "glossy", "output": "badvalue.png"})",
        R"({"mesh": "cube", "shinyness": 3, "output": "unknown.png"})",
        R"({"mesh": "cube", "output": )",
        R"({"mesh": "cube", "output": "../escape.png"})",
        R"({"mesh": "cube", "output": "/tmp/absolute.png"})",
        R"({"mesh": "cube", "output": "link/through.png"})",
        R"({"mesh": "cube", "size": [16, 16], "output": "./ok1.png"})",
        R"({"mesh": "sphere", "size": [16, 16], "output": "ok2.png"})",
    };
    std::string jobsPath = jobs(lines);
    RunResult result = batch(jobsPath, path("out"));
    EXPECT_EQ(result.exitCode, 3) << result.err;

    // The CLI's own messages, after the jobs file and line.
    auto cli = [&](const std::string& args) {
        RunResult r = run("render " + args + " -o " + quote(path("cli.png")));
        EXPECT_NE(r.exitCode, 0);
        return messageOf(r);
    };
    std::map<int, std::string> errors = {
        {1, cli(quote(missing))},
        {2, cli(quote(broken))},
        {3, cli("cube --shading glossy")},
        {4, cli("cube --shinyness 3")},
        {6, "output '../escape.png' leaves the batch folder " + path("out")},
        {7, "output '/tmp/absolute.png' leaves the batch folder " + path("out")},
        {8, "output 'link/through.png' leaves the batch folder " + path("out")},
        {9, "output 'ok1.png' is also the output of " + jobsPath + ":1 (job 0)"},
    };
    EXPECT_NE(errors[4].find("did you mean '--shininess'"), std::string::npos) << errors[4];
    std::vector<nlohmann::json> report = reportOf(path("out"));
    ASSERT_EQ(report.size(), lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        SCOPED_TRACE(lines[i]);
        const nlohmann::json& line = report[i];
        EXPECT_EQ(line["job"], i);
        std::string source = jobsPath + ":" + std::to_string(i + 1) + ": ";
        if (i == 5) {
            EXPECT_EQ(line["status"], "error");
            EXPECT_EQ(line["error"].get<std::string>().rfind(source + "malformed JSON: ", 0), 0u);
        } else if (errors.count(static_cast<int>(i))) {
            EXPECT_EQ(line["status"], "error");
            EXPECT_EQ(line["error"], source + errors[static_cast<int>(i)]);
            EXPECT_NE(
                result.err.find("shadelab: error: " + source + errors[static_cast<int>(i)] + "\n"),
                std::string::npos);
        } else {
            EXPECT_EQ(line["status"], "ok");
        }
    }
    EXPECT_NE(result.err.find("11 jobs: 2 ok, 9 failed, 0 skipped in "), std::string::npos)
        << result.err;
    EXPECT_EQ(filesUnder(path("out")),
              (std::map<std::string, std::string>{{"ok1.png", slurp(path("out/ok1.png"))},
                                                  {"ok2.png", slurp(path("out/ok2.png"))}}));
    EXPECT_EQ(slurp(path("bad/outside.png")), "");
    EXPECT_FALSE(fs::exists(path("escape.png")));
}

// --- kill -9 and restart ------------------------------------------------------------------

pid_t spawn(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(error, 0);
    return pid;
}

std::size_t lineCount(const fs::path& file) {
    std::ifstream in(file);
    std::size_t lines = 0;
    std::string line;
    while (std::getline(in, line)) ++lines;
    return lines;
}

TEST_F(BatchCliTest, AKilledBatchRunAgainGivesTheCompleteIdenticalSet) {
    // Four windows of one worker's 16 jobs, the last one short: each kill below comes while
    // jobs are still running, unless the batch is faster than the polling.
    constexpr int kJobs = 56;
    std::vector<std::string> lines;
    for (int i = 0; i < kJobs; ++i) {
        std::string line =
            R"({"mesh": "sphere:48:96", "size": [128, 128], "ssaa": 2, "azimuth": )" +
            std::to_string(i * 6) + R"(, "output": "frames/)" + std::to_string(i) + ".png\"";
        if (i % 3 == 0) line += R"(, "depth": "depth/)" + std::to_string(i) + R"(.npy")";
        lines.push_back(line + "}");
    }
    std::string jobsPath = jobs(lines);
    ASSERT_EQ(batch(jobsPath, path("ref"), "--workers 2").exitCode, 0);
    const std::map<std::string, std::string> reference = filesUnder(path("ref"));
    ASSERT_EQ(reference.size(), kJobs + (kJobs + 2) / 3u);

    // Killed before anything, and after the first, second and third window's report lines.
    for (std::size_t after : {0u, 1u, 17u, 33u}) {
        SCOPED_TRACE("killed after " + std::to_string(after) + " report lines");
        fs::path dir = path("run" + std::to_string(after));
        pid_t pid = spawn({SHADELAB_CLI_PATH, "batch", jobsPath, "-o", dir.string(), "--workers",
                           "1", "--quiet"});
        int status = 0;
        bool exited = false;
        while (after > 0 && lineCount(dir / "report.jsonl") < after) {
            if (::waitpid(pid, &status, WNOHANG) == pid) {
                exited = true;
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));  // polling the report
        }
        if (!exited) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
        }
        // Only whole outputs, each the reference's bytes, and the report: no partial or
        // temporary file.
        std::map<std::string, std::string> left = filesUnder(dir);
        for (const auto& [name, bytes] : left) {
            ASSERT_TRUE(reference.count(name)) << "unexpected file " << name;
            EXPECT_TRUE(bytes == reference.at(name)) << name << " is partial";
        }
        for (const nlohmann::json& line : reportOf(dir)) EXPECT_TRUE(line.contains("status"));
        std::size_t completeJobs = 0;
        for (int i = 0; i < kJobs; ++i) {
            bool image = left.count("frames/" + std::to_string(i) + ".png") > 0;
            bool depth = i % 3 != 0 || left.count("depth/" + std::to_string(i) + ".npy") > 0;
            completeJobs += image && depth;
        }

        RunResult rerun = batch(jobsPath, dir.string(), "--workers 2");
        ASSERT_EQ(rerun.exitCode, 0) << rerun.err;
        EXPECT_EQ(filesUnder(dir), reference);
        EXPECT_EQ(filesUnder(dir, true).size(), reference.size() + 1);
        std::vector<nlohmann::json> report = reportOf(dir);
        ASSERT_EQ(report.size(), std::size_t(kJobs));  // one line per job, in job order
        std::size_t skipped = 0;
        for (std::size_t i = 0; i < report.size(); ++i) {
            EXPECT_EQ(report[i]["job"], i);
            EXPECT_NE(report[i]["status"], "error");
            skipped += report[i]["status"] == "skipped";
        }
        EXPECT_EQ(skipped, completeJobs);
        EXPECT_NE(rerun.err.find(std::to_string(kJobs) +
                                 " jobs: " + std::to_string(kJobs - completeJobs) +
                                 " ok, 0 failed, " + std::to_string(completeJobs) + " skipped"),
                  std::string::npos)
            << rerun.err;
    }
    // --force redoes every job, to the same bytes.
    RunResult again = batch(jobsPath, path("run33"), "--force");
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.err.find("56 jobs: 56 ok, 0 failed, 0 skipped"), std::string::npos);
    EXPECT_EQ(filesUnder(path("run33")), reference);
    for (const nlohmann::json& line : reportOf(path("run33"))) EXPECT_EQ(line["status"], "ok");
}

TEST_F(BatchCliTest, ARerunRemovesTheTemporaryFilesOfItsOwnJobs) {
    std::string jobsPath = jobs({R"({"mesh": "cube", "size": [16, 16], "output": "a/x.png"})"});
    put("out/a/x.png.tmp.Ab12Cd", "partial");
    put("out/a/y.png.tmp.Ab12Cd", "not ours");
    put("out/report.jsonl.tmp.Zz99Yy", "{\"job\": 7}\n");
    ASSERT_EQ(batch(jobsPath, path("out")).exitCode, 0);
    EXPECT_FALSE(fs::exists(path("out/a/x.png.tmp.Ab12Cd")));
    EXPECT_FALSE(fs::exists(path("out/report.jsonl.tmp.Zz99Yy")));
    EXPECT_TRUE(fs::exists(path("out/a/y.png.tmp.Ab12Cd")));
    EXPECT_TRUE(fs::exists(path("out/a/x.png")));
}

// --- shards -------------------------------------------------------------------------------

TEST_F(BatchCliTest, ShardsAreDisjointAndTogetherTheWholeBatch) {
    std::vector<std::string> lines;
    for (int i = 0; i < 20; ++i)
        lines.push_back(R"({"mesh": ")" + std::string(i % 2 ? "cube" : "torus") +
                        R"(", "size": [32, 24], "azimuth": )" + std::to_string(i * 17) +
                        R"(, "output": "s/)" + std::to_string(i) + ".ppm\"}");
    std::string jobsPath = jobs(lines);
    ASSERT_EQ(batch(jobsPath, path("whole")).exitCode, 0);
    const std::map<std::string, std::string> whole = filesUnder(path("whole"));
    ASSERT_EQ(whole.size(), 20u);

    std::map<std::string, std::string> merged;
    for (int shard = 0; shard < 3; ++shard) {
        std::string dir = path("shard" + std::to_string(shard));
        RunResult result = batch(jobsPath, dir, "--shard " + std::to_string(shard) + "/3");
        ASSERT_EQ(result.exitCode, 0) << result.err;
        for (const auto& [name, bytes] : filesUnder(dir)) {
            EXPECT_TRUE(merged.emplace(name, bytes).second) << name << " in two shards";
            int index = std::stoi(name.substr(2));
            EXPECT_EQ(index % 3, shard) << name;
        }
        for (const nlohmann::json& line : reportOf(dir))
            EXPECT_EQ(line["job"].get<int>() % 3, shard);
    }
    EXPECT_EQ(merged, whole);

    // Shards share one folder (each takes a shared lock); the report then holds every job.
    for (int shard = 0; shard < 3; ++shard)
        ASSERT_EQ(
            batch(jobsPath, path("shared"), "--shard " + std::to_string(shard) + "/3").exitCode, 0);
    EXPECT_EQ(filesUnder(path("shared")), whole);
    std::set<int> jobsReported;
    for (const nlohmann::json& line : reportOf(path("shared")))
        jobsReported.insert(line["job"].get<int>());
    EXPECT_EQ(jobsReported.size(), 20u);
}

TEST_F(BatchCliTest, AShardOutOfRangeIsAUsageError) {
    std::string jobsPath = jobs({R"({"mesh": "cube", "output": "a.png"})"});
    for (const char* shard : {"3/3", "-1/3", "0/0", "1", "a/b"}) {
        RunResult result = batch(jobsPath, path("out"), std::string("--shard ") + shard);
        EXPECT_EQ(result.exitCode, 2) << shard;
        EXPECT_NE(result.err.find("batch: --shard: expected I/N with 0 <= I < N, got '" +
                                  std::string(shard) + "'"),
                  std::string::npos)
            << result.err;
    }
    EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(BatchCliTest, AnUnshardedRunRefusesAFolderInUse) {
    std::string jobsPath = jobs({R"({"mesh": "cube", "size": [8, 8], "output": "a.png"})"});
    fs::create_directories(path("out"));
    int fd = ::open(path("out").c_str(), O_RDONLY | O_DIRECTORY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_SH), 0);  // as a sharded run holds it
    RunResult result = batch(jobsPath, path("out"));
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find("another shadelab batch is running in this folder"),
              std::string::npos)
        << result.err;
    // A shard may share it.
    EXPECT_EQ(batch(jobsPath, path("out"), "--shard 0/2").exitCode, 0);
    ::close(fd);
    EXPECT_EQ(batch(jobsPath, path("out")).exitCode, 0);
}

// --- the mesh cache -----------------------------------------------------------------------

// An OBJ height field of n x n vertices, z = amplitude * sin(frequency * x) * cos(y): every
// such file has the same counts, so its arrays are the same sizes as every other's.
std::string heightField(int n, float frequency, float amplitude) {
    std::ostringstream obj;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            float x = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n - 1);
            float y = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(n - 1);
            obj << "v " << x << " " << y << " "
                << amplitude * std::sin(frequency * x) * std::cos(2.0f * y) << "\n";
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            int a = j * n + i + 1, b = a + 1, c = a + n, d = c + 1;
            obj << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
        }
    return obj.str();
}

// A Renderer keeps each object's normals by the mesh's address and size: many different meshes
// of one size through a cache that keeps none would reuse one address, and a stale cache would
// draw the last mesh's shape. Each image must be the one `shadelab render` makes.
TEST_F(BatchCliTest, MeshesOfOneSizeThroughATinyCacheGiveTheirOwnImages) {
    std::vector<std::string> lines;
    const int kMeshes = 8;
    for (int m = 0; m < kMeshes; ++m)
        put("meshes/m" + std::to_string(m) + ".obj",
            heightField(24, 1.0f + static_cast<float>(m), 0.2f + 0.1f * static_cast<float>(m)));
    for (int round = 0; round < 3; ++round)
        for (int m = 0; m < kMeshes; ++m)
            lines.push_back(R"({"mesh": "meshes/m)" + std::to_string(m) +
                            R"(.obj", "size": [48, 48], "elevation": 50, "output": "r)" +
                            std::to_string(round) + "_m" + std::to_string(m) + ".png\"}");
    std::string jobsPath = jobs(lines);
    RunResult result = batch(jobsPath, path("out"), "--workers 1 --mesh-cache-mb 0");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::set<std::string> distinct;
    for (int m = 0; m < kMeshes; ++m) {
        std::string ref = path("ref" + std::to_string(m) + ".png");
        ASSERT_EQ(run("render " + quote(path("meshes/m" + std::to_string(m) + ".obj")) +
                      " --size 48x48 --elevation 50 -o " + quote(ref))
                      .exitCode,
                  0);
        distinct.insert(slurp(ref));
        for (int round = 0; round < 3; ++round) {
            std::string name = "r" + std::to_string(round) + "_m" + std::to_string(m) + ".png";
            EXPECT_TRUE(slurp(path("out/" + name)) == slurp(ref)) << name;
        }
    }
    EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kMeshes));
}

// A bound below one mesh: each is loaded, used and dropped; two meshes alternating evict each
// other. The images do not change.
TEST_F(BatchCliTest, AMeshCacheSmallerThanAMeshStillRendersEveryJob) {
    std::string mesh = fs::exists(kBunny) ? std::string(kBunny) : data("good/cube_mixed_forms.obj");
    std::vector<std::string> lines;
    for (int i = 0; i < 6; ++i)
        lines.push_back(R"({"mesh": ")" + (i % 2 ? std::string("sphere:64:128") : mesh) +
                        R"(", "size": [40, 40], "azimuth": )" + std::to_string(i * 30) +
                        R"(, "output": ")" + std::to_string(i) + ".png\"}");
    std::string jobsPath = jobs(lines);
    ASSERT_EQ(batch(jobsPath, path("big")).exitCode, 0);
    RunResult small = batch(jobsPath, path("small"), "--mesh-cache-mb 0.01 --workers 2 --stats");
    ASSERT_EQ(small.exitCode, 0) << small.err;
    EXPECT_EQ(filesUnder(path("small")), filesUnder(path("big")));
    for (const nlohmann::json& line : reportOf(path("small"))) {
        ASSERT_TRUE(line.contains("stats"));
        for (const char* key :
             {"load_ms", "render_ms", "write_ms", "overhead_ms", "triangles", "pixels_shaded"})
            EXPECT_TRUE(line["stats"].contains(key)) << key;
        EXPECT_GT(line["stats"]["triangles"].get<long long>(), 0);
    }
}

// --- the command ----------------------------------------------------------------------------

TEST_F(BatchCliTest, ListPrintsJobsThatReadBackAsTheSameBatch) {
    put("m/cube.obj", slurp(data("good/cube_mixed_forms.obj")));
    std::string jobsPath = jobs({R"({"mesh": "m/cube.obj", "size": [20, 20], "output": "a.png"})",
                                 R"({"mesh": "cube", "two-sided": false, "size": "20x16",)"
                                 R"( "light": "position=1,2,3", "output": "b.png"})"});
    RunResult list = run("batch --list " + quote(jobsPath));
    ASSERT_EQ(list.exitCode, 0) << list.err;
    EXPECT_EQ(list.out, "{\"mesh\":\"" + path("m/cube.obj") +
                            "\",\"size\":\"20x20\",\"output\":\"a.png\"}\n"
                            "{\"mesh\":\"cube\",\"two-sided\":\"off\",\"size\":\"20x16\","
                            "\"light\":[\"position=1,2,3\"],\"output\":\"b.png\"}\n");
    fs::create_directories(path("elsewhere"));
    put("elsewhere/listed.jsonl", list.out);
    ASSERT_EQ(batch(path("elsewhere/listed.jsonl"), path("b")).exitCode, 0);
    ASSERT_EQ(batch(jobsPath, path("a")).exitCode, 0);
    EXPECT_EQ(filesUnder(path("a")), filesUnder(path("b")));
    EXPECT_EQ(filesUnder(path("a")).size(), 2u);
}

// On a terminal (script(1) gives the command one), a progress line ends with every job done,
// then the summary.
TEST_F(BatchCliTest, ATerminalShowsTheProgressLine) {
    std::string jobsPath = jobs({R"({"mesh": "cube", "size": [8, 8], "output": "a.png"})",
                                 R"({"mesh": "cube", "size": [8, 8], "output": "b.png"})"});
    std::string command =
        std::string(SHADELAB_CLI_PATH) + " batch " + jobsPath + " -o " + path("out") + " 2>&1";
    RunResult result = run("--version >/dev/null; script -qec " + quote(command) + " /dev/null");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("\r\033[K  2/2 jobs  "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\r\033[K2 jobs: 2 ok, 0 failed, 0 skipped in "), std::string::npos)
        << result.out;
}

TEST_F(BatchCliTest, JobsComeFromStandardInput) {
    write("in.jsonl", R"({"mesh": "cube", "size": [12, 12], "output": "a.png"})"
                      "\n");
    RunResult result = run("batch - -o " + quote(path("out")) + " < " + quote(path("in.jsonl")));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(fs::exists(path("out/a.png")));
}

TEST_F(BatchCliTest, CommandErrorsHaveTheirExitCodes) {
    std::string jobsPath = jobs({R"({"mesh": "cube", "size": [8, 8], "output": "a.png"})"});
    RunResult help = run("batch --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_EQ(help.out.rfind("usage: shadelab batch JOBS -o DIR", 0), 0u) << help.out;
    RunResult noDir = run("batch " + quote(jobsPath));
    EXPECT_EQ(noDir.exitCode, 2);
    EXPECT_NE(noDir.err.find("missing -o DIR"), std::string::npos);
    RunResult typo = run("batch " + quote(jobsPath) + " -o x --forse");
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("unknown option '--forse' (did you mean '--force'?)"),
              std::string::npos)
        << typo.err;
    RunResult missing = batch(path("none.jsonl"), path("out"));
    EXPECT_EQ(missing.exitCode, 3);
    EXPECT_NE(missing.err.find(path("none.jsonl") + ": cannot open"), std::string::npos);
    write("file", "");
    RunResult unwritable = batch(jobsPath, path("file/out"));
    EXPECT_EQ(unwritable.exitCode, 4) << unwritable.err;
    EXPECT_NE(unwritable.err.find("cannot make the batch folder"), std::string::npos);
    RunResult quiet = batch(jobsPath, path("q"), "--quiet");
    EXPECT_EQ(quiet.exitCode, 0);
    EXPECT_EQ(quiet.err, "");
}

}  // namespace
}  // namespace shadelab
