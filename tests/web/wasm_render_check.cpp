// Renders jobs given as `shadelab render` options (no -o) with the library and prints, for each,
// its size, the FNV-1a hash of its RGB bytes and, with --frames N, the median time of N frames
// after a warm-up one: built with Emscripten, run in node (bench/web/run.sh, docs/web/port.md),
// it shows whether the WebAssembly build renders the native bytes, and how fast.
//
//   wasm_render_check [--frames N] [--ppm PREFIX] -- OPTIONS... [-- OPTIONS...]
//
// --ppm PREFIX also writes job i's image as PREFIXi.ppm (binary PPM, as `shadelab render`).
// One line of JSON per job: {"job":i,"width":W,"height":H,"fnv1a":"...","median_ms":T,
// "stages_ms":[vertex, set-up, raster, resolve]} (the medians of the renderer's stage times). The
// file builds natively too (docs/web/port.md), to compare them stage by stage.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::uint64_t fnv1a(const std::uint8_t* bytes, std::size_t count) {
    std::uint64_t hash = 14695981039346656037ull;
    for (std::size_t i = 0; i < count; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

void writePpm(const std::string& path, const shadelab::Image& image) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) throw std::runtime_error(path + ": cannot write");
    std::fprintf(file, "P6\n%d %d\n255\n", image.width, image.height);
    std::fwrite(image.pixels.data(), 1, image.pixels.size(), file);
    std::fclose(file);
}

}  // namespace

int main(int argc, char** argv) {
    using Clock = std::chrono::steady_clock;
    int frames = 0;
    std::string ppmPrefix;
    std::vector<std::vector<std::string>> jobs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (jobs.empty() && arg == "--frames" && i + 1 < argc) {
            frames = std::stoi(argv[++i]);
        } else if (jobs.empty() && arg == "--ppm" && i + 1 < argc) {
            ppmPrefix = argv[++i];
        } else if (arg == "--") {
            jobs.emplace_back();
        } else if (!jobs.empty()) {
            jobs.back().push_back(arg);
        } else {
            std::fprintf(stderr,
                         "usage: wasm_render_check [--frames N] [--ppm PREFIX] -- OPTIONS... "
                         "[-- OPTIONS...]\n");
            return 2;
        }
    }
    try {
        shadelab::Renderer renderer;
        for (std::size_t j = 0; j < jobs.size(); ++j) {
            const shadelab::RenderCommand command =
                shadelab::parseRenderArgs(jobs[j], shadelab::RenderCommandKind::Library);
            const std::vector<shadelab::TriangleMesh> meshes =
                shadelab::loadSceneMeshes(command.scene);
            shadelab::Image image;
            renderer.render(command.scene, meshes, image);
            std::vector<double> ms, stage[4];
            for (int f = 0; f < frames; ++f) {
                shadelab::RenderStats stats;
                const auto start = Clock::now();
                renderer.render(command.scene, meshes, image, &stats);
                ms.push_back(
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count());
                const double stages[4] = {stats.vertexMs, stats.setupMs, stats.rasterMs,
                                          stats.resolveMs};
                for (int k = 0; k < 4; ++k) stage[k].push_back(stages[k]);
            }
            if (!ppmPrefix.empty()) writePpm(ppmPrefix + std::to_string(j) + ".ppm", image);
            std::printf(
                "{\"job\":%zu,\"width\":%d,\"height\":%d,\"fnv1a\":\"%016llx\","
                "\"median_ms\":%.3f,\"stages_ms\":[%.3f,%.3f,%.3f,%.3f]}\n",
                j, image.width, image.height,
                static_cast<unsigned long long>(fnv1a(image.pixels.data(), image.pixels.size())),
                median(ms), median(stage[0]), median(stage[1]), median(stage[2]), median(stage[3]));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
