// The `shadelab` command: argument dispatch, timing and error reporting only; all the work is
// in the library. Exit codes: 0 success, 1 internal error, 2 usage error, 3 unreadable or
// invalid input, 4 output could not be written, 5 a request over a stated limit, 7 (view) no
// window could be opened.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/batch_command.h"
#include "cli/error_exit.h"
#include "cli/explain_command.h"
#include "cli/gallery_command.h"
#include "cli/mesh_command.h"
#include "cli/render_options.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/gallery/overlay.h"
#include "shadelab/image/image_file.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/data_outputs.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {
namespace {

constexpr const char* kUsage =
    "usage: shadelab render [MESH] [--scene FILE.toml] [options] -o OUT.png\n"
    "       shadelab bench  [MESH] [--scene FILE.toml] [options] [--frames N]\n"
    "       shadelab view   [MESH] [--scene FILE.toml] [options] [--script FILE]\n"
    "       shadelab gallery -o DIR [--only NAME]\n"
    "       shadelab batch JOBS -o DIR [--force] [--shard I/N] [--workers N] [--stats]\n"
    "       shadelab mesh check MESH | mesh repair MESH -o OUT.obj\n"
    "       shadelab explain [MESH] [--scene FILE.toml] [options] --pixel X,Y [--json]\n"
    "       shadelab --help | --version\n"
    "Run 'shadelab render --help' for every option.\n";

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void printStats(const RenderStats& s, double loadMs, double renderMs, double writeMs) {
    std::fprintf(stderr,
                 "triangles: %llu in, %llu culled, %llu clipped, %llu outside, %llu skipped "
                 "(non-finite), %llu binned (%llu tile entries)\n"
                 "pixels: %llu covered, %llu shaded\n"
                 "render stages: normals %.1f ms, vertex %.1f ms, set-up and binning %.1f ms, "
                 "raster and shading %.1f ms, resolve %.1f ms\n"
                 "time: load %.1f ms, render %.1f ms, encode+write %.1f ms\n",
                 static_cast<unsigned long long>(s.trianglesIn),
                 static_cast<unsigned long long>(s.trianglesCulled),
                 static_cast<unsigned long long>(s.trianglesClipped),
                 static_cast<unsigned long long>(s.trianglesOutside),
                 static_cast<unsigned long long>(s.trianglesSkipped),
                 static_cast<unsigned long long>(s.trianglesBinned),
                 static_cast<unsigned long long>(s.binEntries),
                 static_cast<unsigned long long>(s.pixelsCovered),
                 static_cast<unsigned long long>(s.pixelsShaded), s.normalsMs, s.vertexMs,
                 s.setupMs, s.rasterMs, s.resolveMs, loadMs, renderMs, writeMs);
}

int runRender(const std::vector<std::string>& args) {
    RenderCommand command = parseRenderArgs(args, false);
    if (command.help) {
        std::cout << renderHelpText();
        return 0;
    }
    const RenderOutputs outputs = checkRenderOutputs(command);
    const DataOutputs& dataOutputs = outputs.data;
    auto start = Clock::now();
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    for (const std::string& warning : meshWarnings(meshes))
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    double loadMs = millisecondsSince(start);
    start = Clock::now();
    RenderStats stats;
    DataImages data;
    Image image = render(command.scene, meshes, &stats, dataOutputs.any() ? &data : nullptr);
    double renderMs = millisecondsSince(start);
    if (command.showTJunctions) {
        std::size_t marked = drawTJunctionMarkers(image, command.scene, meshes,
                                                  resolveCamera(command.scene, meshes));
        std::fprintf(stderr, "T-junctions marked: %zu\n", marked);
    }
    start = Clock::now();
    writeImage(image, command.outputPath, outputs.format, command.scene.options.jpegQuality);
    writeDataOutputs(dataOutputs, data);
    double writeMs = millisecondsSince(start);
    if (command.stats) printStats(stats, loadMs, renderMs, writeMs);
    return 0;
}

// Renders the scene N times after one warm-up frame and prints one JSON line.
int runBench(const std::vector<std::string>& args) {
    RenderCommand command = parseRenderArgs(args, true);
    if (command.help) {
        std::cout << renderHelpText();
        return 0;
    }
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    for (const std::string& warning : meshWarnings(meshes))
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    // One renderer for all frames, as an interactive or batch user would keep: the warm-up
    // frame builds the normals and buffers that the timed frames reuse.
    Renderer renderer;
    RenderStats stats;
    Image image;  // reused, as the renderer's buffers are
    renderer.render(command.scene, meshes, image, &stats);
    std::vector<double> frameMs;
    for (int i = 0; i < command.benchFrames; ++i) {
        auto start = Clock::now();
        renderer.render(command.scene, meshes, image, &stats);
        frameMs.push_back(millisecondsSince(start));
    }
    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    std::size_t n = sorted.size();
    double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    std::printf(
        "{\"frames\": %zu, \"median_ms\": %.3f, \"min_ms\": %.3f, \"max_ms\": %.3f, "
        "\"triangles\": %llu, \"width\": %d, \"height\": %d, \"shading\": \"%s\"}\n",
        n, median, sorted.front(), sorted.back(),
        static_cast<unsigned long long>(stats.trianglesIn), command.scene.options.width,
        command.scene.options.height,
        std::string(nameOf(kShadingNames, command.scene.options.shading)).c_str());
    if (command.stats) printStats(stats, 0, median, 0);
    return 0;
}

// `shadelab view` is the program shadelab-view beside this one: the window's libraries (SDL2 and
// its chain of X11, Wayland and D-Bus libraries) would add their loading time to the start of
// every `shadelab render`, so only the viewer links them.
int execViewer(const char* argv0, const std::vector<std::string>& args) {
    // A usage error (exit 2), in one line: the usual hint to read `render --help` would not help.
    if (!SHADELAB_HAS_VIEWER) {
        std::cerr << "shadelab: error: view: this build of shadelab has no viewer (it was "
                     "configured with -DSHADELAB_VIEWER=OFF)\n";
        return 2;
    }
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) self = argv0;
    const std::string viewer = (self.parent_path() / "shadelab-view").string();
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(viewer.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::fflush(stdout);
    ::execv(viewer.c_str(), argv.data());
    // Not an Error: an installation without the viewer is an internal error (exit 1).
    throw std::runtime_error("view: cannot start " + viewer + ": " + std::strerror(errno) +
                             " (the viewer is built as shadelab-view beside shadelab)");
}

int run(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kUsage;
        return 2;
    }
    std::string sub = args.front();
    args.erase(args.begin());
    // Hidden: docs/cli.md is this output, and a test checks that the committed file matches.
    if (sub == "help" && args.size() == 1 && args[0] == "--markdown") {
        std::cout << cliMarkdown();
        return 0;
    }
    if (sub == "--help" || sub == "-h" || sub == "help") {
        std::cout << kUsage;
        return 0;
    }
    if (sub == "--version") {
        std::cout << "shadelab " << SHADELAB_VERSION << "\n";
        return 0;
    }
    if (sub == "render") return runRender(args);
    if (sub == "bench") return runBench(args);
    if (sub == "view") return execViewer(argv[0], args);
    if (sub == "gallery") return runGalleryCommand(args);
    if (sub == "mesh") return runMeshCommand(args);
    if (sub == "batch") return runBatchCommand(args);      // issue 22: cli/batch_command.cpp
    if (sub == "explain") return runExplainCommand(args);  // issue 23: cli/explain_command.cpp
    throw Error(ErrorKind::Usage,
                "unknown command '" + sub +
                    "' (expected render, bench, view, gallery, mesh, batch or explain)");
}

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
    try {
        return shadelab::run(argc, argv);
    } catch (...) {
        return shadelab::reportCurrentException(std::cerr);
    }
}
