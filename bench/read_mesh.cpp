// shadelab_read_bench: a mesh reader's time alone. Loads one mesh (any format loadMesh reads, or
// a primitive spec) W times untimed, so the file is in the page cache, then K times timed, and
// prints one JSON line with the median, minimum and maximum milliseconds per load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/mesh/mesh_loader.h"

namespace {

constexpr const char* kUsage =
    "usage: shadelab_read_bench MESH [--repeat K] [--warmup W]\n"
    "  loads MESH W times (default 1), then K times timed (default 10), and prints\n"
    "  {\"file\", \"bytes\", \"vertices\", \"triangles\", \"reads\", \"median_ms\", \"min_ms\","
    " \"max_ms\"}\n";

int parseCount(const char* text, int minimum) {
    char* end = nullptr;
    long value = std::strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0' || value < minimum || value > 100000) {
        std::fprintf(stderr, "shadelab_read_bench: bad count '%s'\n%s", text, kUsage);
        std::exit(2);
    }
    return static_cast<int>(value);
}

// JSON string body: the path with quotes and backslashes escaped.
std::string jsonEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    using Clock = std::chrono::steady_clock;
    std::string path;
    int repeat = 10, warmup = 1;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if ((arg == "--repeat" || arg == "--warmup") && i + 1 < argc) {
            (arg == "--repeat" ? repeat : warmup) =
                parseCount(argv[++i], arg == "--repeat" ? 1 : 0);
        } else if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (path.empty() && arg.rfind("--", 0) != 0) {
            path = arg;
        } else {
            std::fprintf(stderr, "shadelab_read_bench: unexpected '%s'\n%s", arg.c_str(), kUsage);
            return 2;
        }
    }
    if (path.empty()) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    try {
        shadelab::TriangleMesh mesh;
        for (int i = 0; i < warmup; ++i) mesh = shadelab::loadMesh(path);
        std::vector<double> ms;
        for (int i = 0; i < repeat; ++i) {
            auto start = Clock::now();
            mesh = shadelab::loadMesh(path);
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        }
        std::sort(ms.begin(), ms.end());
        std::size_t n = ms.size();
        double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
        std::error_code ec;
        auto bytes = shadelab::isPrimitiveSpec(path) ? 0 : std::filesystem::file_size(path, ec);
        std::printf(
            "{\"file\": \"%s\", \"bytes\": %llu, \"vertices\": %zu, \"triangles\": %zu, "
            "\"reads\": %zu, \"median_ms\": %.3f, \"min_ms\": %.3f, \"max_ms\": %.3f}\n",
            jsonEscaped(path).c_str(), static_cast<unsigned long long>(ec ? 0 : bytes),
            mesh.positions.size(), mesh.triangles.size(), n, median, ms.front(), ms.back());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_read_bench: %s\n", e.what());
        return 3;
    }
}
