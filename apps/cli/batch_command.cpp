// `shadelab batch`: parses the command's own flags, opens the jobs and runs them through the
// library's BatchRunner, drawing the progress line and the summary (batch_command.h).
#include "cli/batch_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string_view>
#include <thread>

#include "shadelab/batch/batch_job.h"
#include "shadelab/batch/batch_runner.h"
#include "shadelab/batch/jsonl_jobs.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"

namespace shadelab {

namespace {

constexpr const char* kBatchHelp =
    "usage: shadelab batch JOBS -o DIR [--force] [--shard I/N] [--workers N]\n"
    "                      [--mesh-cache-mb MB] [--stats] [--quiet]\n"
    "       shadelab batch --list JOBS [--shard I/N]\n"
    "\n"
    "Renders every job of JOBS in one process: a .jsonl file (one JSON object a line, its keys\n"
    "the options of shadelab render), a .toml sweep, or - for JSON Lines on standard input.\n"
    "Paths in JOBS are relative to its folder. Each job's output is relative to DIR, which ends\n"
    "up holding the outputs and report.jsonl (one line per job). docs/batch.md has the formats.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR      the batch folder (made if missing)\n"
    "  --force               redo the jobs whose outputs exist (else they are skipped)\n"
    "  --shard I/N           only the jobs with index % N == I (0 <= I < N)\n"
    "  --workers N           jobs rendered at once (default: one per core)\n"
    "  --mesh-cache-mb MB    memory for meshes kept loaded between jobs (default 1024)\n"
    "  --stats               where each job's time went, in the report\n"
    "  --list                print the jobs as JSON Lines and render nothing\n"
    "  --quiet               no summary line\n"
    "\n"
    "exit codes: 0 every job ok or skipped, 2 bad command line, 3 a job failed or JOBS cannot\n"
    "be read, 4 DIR cannot be made or written.\n";

struct BatchArguments {
    std::string jobs, dir;
    BatchOptions options;
    bool list = false, quiet = false, help = false;
};

[[noreturn]] void usage(const std::string& message) {
    throw Error(ErrorKind::Usage, "batch: " + message);
}

long long wholeNumber(std::string_view option, const std::string& text, long long min) {
    std::optional<long long> value = parseInteger(text);
    if (!value || *value < min)
        usage(std::string(option) + ": expected a whole number of at least " + std::to_string(min) +
              ", got '" + text + "'");
    return *value;
}

BatchArguments parseBatchArguments(const std::vector<std::string>& args) {
    static constexpr std::string_view kNames[] = {
        "output", "force", "shard", "workers", "mesh-cache-mb", "stats", "list", "quiet", "help"};
    BatchArguments parsed;
    std::vector<std::string> positional;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string arg = args[i];
        if (optionsEnded || arg == "-" || arg.empty() || arg[0] != '-') {
            positional.push_back(arg);
            continue;
        }
        if (arg == "--") {
            optionsEnded = true;
            continue;
        }
        std::optional<std::string> inlineValue;
        if (std::size_t equals = arg.find('='); equals != std::string::npos && arg[1] == '-') {
            inlineValue = arg.substr(equals + 1);
            arg = arg.substr(0, equals);
        }
        auto value = [&]() -> std::string {
            if (inlineValue) return *inlineValue;
            if (i + 1 >= args.size()) usage(arg + ": missing its value");
            return args[++i];
        };
        auto noValue = [&] {
            if (inlineValue) usage(arg + ": takes no value");
        };
        if (arg == "-o" || arg == "--output") {
            parsed.dir = value();
            if (parsed.dir.empty()) usage(arg + ": expected a folder");
        } else if (arg == "--force") {
            noValue();
            parsed.options.force = true;
        } else if (arg == "--shard") {
            std::string text = value();
            std::size_t slash = text.find('/');
            std::optional<long long> index, count;
            if (slash != std::string::npos) {
                index = parseInteger(text.substr(0, slash));
                count = parseInteger(text.substr(slash + 1));
            }
            if (!index || !count || *count < 1 || *index < 0 || *index >= *count)
                usage("--shard: expected I/N with 0 <= I < N, got '" + text + "'");
            parsed.options.shardIndex = static_cast<std::size_t>(*index);
            parsed.options.shardCount = static_cast<std::size_t>(*count);
        } else if (arg == "--workers") {
            parsed.options.workers = static_cast<int>(wholeNumber(arg, value(), 1));
            if (parsed.options.workers > 1024) usage("--workers: at most 1024");
        } else if (arg == "--mesh-cache-mb") {
            std::string text = value();
            std::optional<float> mb = parseFloat(text);
            if (!mb || !std::isfinite(*mb) || *mb < 0 || *mb > 1e9f)
                usage("--mesh-cache-mb: expected a number of megabytes (0 or more), got '" + text +
                      "'");
            parsed.options.meshCacheBytes = static_cast<std::size_t>(double(*mb) * 1024.0 * 1024.0);
        } else if (arg == "--stats") {
            noValue();
            parsed.options.stats = true;
        } else if (arg == "--list") {
            noValue();
            parsed.list = true;
        } else if (arg == "--quiet" || arg == "-q") {
            noValue();
            parsed.quiet = true;
        } else if (arg == "--help" || arg == "-h") {
            parsed.help = true;
        } else {
            std::string bare = arg.substr(arg.rfind("--", 0) == 0 ? 2 : 1);
            usage("unknown option '" + arg + "'" + suggestion(bare, kNames, "--"));
        }
    }
    if (parsed.help) return parsed;
    if (positional.empty()) usage("missing JOBS (a .jsonl or .toml file, or -)");
    if (positional.size() > 1) usage("one JOBS file at a time, got '" + positional[1] + "' too");
    parsed.jobs = positional.front();
    if (!parsed.list && parsed.dir.empty()) usage("missing -o DIR, the batch folder");
    parsed.options.outputDir = parsed.dir;
    return parsed;
}

std::string clock(double seconds) {
    long long s = std::llround(std::max(0.0, seconds));
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
    return text;
}

int listJobs(const JobSource& jobs, const BatchOptions& options) {
    bool failed = false;
    for (std::size_t i = options.shardIndex; i < jobs.size(); i += options.shardCount) {
        BatchJob job = jobs.job(i);
        if (!job.error.empty()) {
            std::cerr << "shadelab: error: " << job.error << "\n";
            failed = true;
            continue;
        }
        std::cout << jobToJson(job) << "\n";
    }
    std::cout.flush();
    return failed ? 3 : 0;
}

}  // namespace

int runBatchCommand(const std::vector<std::string>& args) {
    BatchArguments parsed = parseBatchArguments(args);
    if (parsed.help) {
        std::cout << kBatchHelp;
        return 0;
    }
    std::unique_ptr<JobSource> jobs = openJobs(parsed.jobs);
    if (parsed.list) return listJobs(*jobs, parsed.options);

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const bool terminal = ::isatty(STDERR_FILENO) && !parsed.quiet;
    bool progressShown = false;
    auto lastDraw = Clock::time_point{};
    auto clearProgress = [&] {
        if (progressShown) std::fputs("\r\033[K", stderr);
        progressShown = false;
    };
    BatchOptions& options = parsed.options;
    if (terminal) {
        options.progress = [&](std::size_t done, std::size_t total) {
            auto now = Clock::now();
            // At most ten lines a second, and always the last.
            if (done < total && now - lastDraw < std::chrono::milliseconds(100)) return;
            lastDraw = now;
            double seconds = std::chrono::duration<double>(now - start).count();
            double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
            double left = rate > 0 ? static_cast<double>(total - done) / rate : 0;
            std::fprintf(stderr, "\r\033[K  %zu/%zu jobs  %.1f jobs/s  %s left", done, total, rate,
                         clock(left).c_str());
            std::fflush(stderr);
            progressShown = true;
        };
    }
    options.onReport = [&](const JobReport& report) {
        if (report.status != JobStatus::Error) return;
        clearProgress();
        std::fprintf(stderr, "shadelab: error: %s\n", report.error.c_str());
    };
    BatchRunner runner(options);
    BatchSummary summary = runner.run(*jobs);
    clearProgress();
    if (!parsed.quiet) {
        double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        std::fprintf(stderr, "%zu jobs: %zu ok, %zu failed, %zu skipped in %.1f s\n",
                     summary.ok + summary.failed + summary.skipped, summary.ok, summary.failed,
                     summary.skipped, seconds);
    }
    return summary.failed > 0 ? 3 : 0;
}

}  // namespace shadelab
