// Runs the real `shadelab` executable (SHADELAB_CLI_PATH) in a child process, with an optional
// limit on its address space, and reports how it ended: exit code or signal, what it printed,
// its wall and CPU time, and its peak memory (wait4's rusage).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/sanitized_build.h"

namespace shadelab::testing {

struct CliRun {
    bool exited = false;  // ended by exit(); otherwise by a signal, or killed for hanging
    int exitCode = -1;
    int signal = 0;
    bool hung = false;  // still running after the hang timeout, and killed
    std::string out, err;
    double wallSeconds = 0, cpuSeconds = 0;
    double maxRssMb = 0;
};

struct CliLimits {
    long long addressSpaceBytes = 0;  // RLIMIT_AS for the child; 0 = none
    double hangSeconds = 20;          // killed after this long
    double interruptSeconds = 0;      // > 0: sent SIGKILL after this long, as a user might
};

inline std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs the program command[0] (a path) with arguments command[1...]; its output goes to files
// in scratch (which must exist).
inline CliRun runProgram(std::vector<std::string> argv0, const std::filesystem::path& scratch,
                         const CliLimits& limits = {}) {
    const std::string outPath = (scratch / "child.stdout").string();
    const std::string errPath = (scratch / "child.stderr").string();
    std::vector<char*> argv;
    for (std::string& a : argv0) argv.push_back(a.data());
    argv.push_back(nullptr);

    auto start = std::chrono::steady_clock::now();
    pid_t pid = ::fork();
    if (pid == 0) {
        // Only async-signal-safe calls from here to exec.
        if (limits.addressSpaceBytes > 0) {
            rlimit limit{static_cast<rlim_t>(limits.addressSpaceBytes),
                         static_cast<rlim_t>(limits.addressSpaceBytes)};
            ::setrlimit(RLIMIT_AS, &limit);
        }
        int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int in = ::open("/dev/null", O_RDONLY);
        if (out >= 0 && err >= 0 && in >= 0 && ::dup2(in, 0) >= 0 && ::dup2(out, 1) >= 0 &&
            ::dup2(err, 2) >= 0)
            ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    CliRun run;
    if (pid < 0) return run;
    int status = 0;
    rusage usage{};
    for (;;) {
        pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
        if (done == pid) break;
        double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (limits.interruptSeconds > 0 && elapsed > limits.interruptSeconds) {
            ::kill(pid, SIGKILL);
            ::wait4(pid, &status, 0, &usage);
            break;
        }
        if (elapsed > limits.hangSeconds) {
            ::kill(pid, SIGKILL);
            ::wait4(pid, &status, 0, &usage);
            run.hung = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    run.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    run.maxRssMb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
    run.exited = !run.hung && WIFEXITED(status);
    if (run.exited) run.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
    run.out = readWholeFile(outPath);
    run.err = readWholeFile(errPath);
    return run;
}

// Runs SHADELAB_CLI_PATH with args; its output goes to files in scratch (which must exist).
inline CliRun runCli(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                     const CliLimits& limits = {}) {
    std::vector<std::string> argv0 = {SHADELAB_CLI_PATH};
    argv0.insert(argv0.end(), args.begin(), args.end());
    return runProgram(std::move(argv0), scratch, limits);
}

inline int lineCount(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

// A fresh folder under the test temp dir, named after the running test, removed on scope exit.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("shadelab_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path_ / name, std::ios::binary) << bytes;
        return file(name);
    }

private:
    std::filesystem::path path_;
};

}  // namespace shadelab::testing
