// shadelab_compare: Shadelab's render() against Mesa's llvmpipe (GLSL shaders of the same
// equations, through EGL) on the scenes of issue 3 (llvmpipe_scenes.h), in the same run. For each
// scene it times W warm-up and N measured rounds, each round one frame of each renderer in turn
// (interleaved, so that the machine's drifts fall on both), compares the two images, and prints a
// Markdown table of medians, spreads, ratios against the targets and image agreement; then Shadelab
// with 2 threads against 1, and the peak memory of a process that renders the 1M-triangle sphere.
//
// What a frame is: for Shadelab one render() call (shading mesh and normals, vertex stage,
// clipping, rasterization, shading, resolve to an 8-bit image; no PNG), the time used for the
// ratio; one Renderer::render() call of a Renderer that keeps its buffers and shading meshes
// across frames is timed beside it. For llvmpipe the scene is uploaded once (vertex and index
// buffers, compiled shaders) and a frame is clear + draw + glFinish, the time used for the ratio;
// clear + draw + glReadPixels is timed separately and shown beside it.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gl_reference/gl_reference.h"
#include "llvmpipe_scenes.h"
#include "shadelab/core/parallel.h"
#include "shadelab/image/image_compare.h"
#include "shadelab/image/png_io.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/render/renderer.h"
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {
namespace {

constexpr double kPeakRssLimitMb = 400.0;
constexpr int kOffThreshold = 8;  // of 255, as the Mesa reference tests count

constexpr const char* kUsage =
    "usage: shadelab_compare [--frames N] [--warmup W] [--scenes LIST] [--size WxH]\n"
    "                        [--threads N] [--bunny PATH] [--gl-format rgba8|rgba32f]\n"
    "                        [--save-images DIR] [--no-rss]\n"
    "  --frames N        timed frames per renderer and scene (default 10)\n"
    "  --warmup W        untimed frames first (default 2)\n"
    "  --scenes LIST     comma-separated, default all: sphere-phong, sphere-gouraud,\n"
    "                    sphere-flat, quad-phong, bunny-phong, bunny-gouraud, bunny-flat,\n"
    "                    threads (Shadelab's sphere-phong, 2 threads against 1)\n"
    "  --size WxH        image size (default 1920x1080)\n"
    "  --threads N       Shadelab's threads and llvmpipe's LP_NUM_THREADS (default 2)\n"
    "  --bunny PATH      the Stanford bunny (default /usr/share/glmark2/models/bunny.obj)\n"
    "  --gl-format F     llvmpipe's colour buffer: rgba8 (default, as an application draws) or\n"
    "                    rgba32f (what the Mesa tests compare)\n"
    "  --save-images DIR write each scene's Shadelab and llvmpipe images as PNG\n"
    "  --no-rss          skip the peak-memory child process\n"
    "  --stats           print, for each scene, the --stats counters of one more frame of the\n"
    "                    kept Renderer (where Shadelab's time goes) to stderr\n"
    "  --only-shadelab-scene NAME   render NAME with Shadelab only, print nothing (the child\n"
    "                    whose peak RSS is measured)\n";

struct Options {
    int frames = 10;
    int warmup = 2;
    int width = 1920, height = 1080;
    int threads = 2;
    std::vector<std::string> scenes;
    std::string bunnyPath = kDefaultBunnyPath;
    OpenGLColourFormat glFormat = OpenGLColourFormat::Unorm8;
    std::string saveImagesDir;
    bool measureRss = true;
    bool stats = false;
    std::string onlyShadelabScene;
};

const std::vector<std::string> kAllScenes = {"sphere-phong", "sphere-gouraud", "sphere-flat",
                                             "quad-phong",   "bunny-phong",    "bunny-gouraud",
                                             "bunny-flat",   "threads"};

[[noreturn]] void usageError(const std::string& message) {
    std::fprintf(stderr, "shadelab_compare: %s\n%s", message.c_str(), kUsage);
    std::exit(2);
}

int parsePositive(const std::string& flag, const std::string& text, int minimum) {
    char* end = nullptr;
    long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || value < minimum || value > 1'000'000)
        usageError(flag + ": expected an integer >= " + std::to_string(minimum) + ", got '" + text +
                   "'");
    return static_cast<int>(value);
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');)
        if (!item.empty()) items.push_back(item);
    return items;
}

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string flag = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usageError(flag + " needs a value");
            return argv[++i];
        };
        if (flag == "--help" || flag == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (flag == "--frames") {
            o.frames = parsePositive(flag, value(), 1);
        } else if (flag == "--warmup") {
            o.warmup = parsePositive(flag, value(), 0);
        } else if (flag == "--threads") {
            o.threads = parsePositive(flag, value(), 1);
        } else if (flag == "--size") {
            std::string size = value();
            std::size_t x = size.find('x');
            if (x == std::string::npos) usageError("--size: expected WxH, got '" + size + "'");
            o.width = parsePositive(flag, size.substr(0, x), 1);
            o.height = parsePositive(flag, size.substr(x + 1), 1);
        } else if (flag == "--scenes") {
            o.scenes = splitList(value());
            for (const std::string& s : o.scenes)
                if (std::find(kAllScenes.begin(), kAllScenes.end(), s) == kAllScenes.end())
                    usageError("--scenes: unknown scene '" + s + "'");
        } else if (flag == "--bunny") {
            o.bunnyPath = value();
        } else if (flag == "--gl-format") {
            std::string format = value();
            if (format == "rgba8")
                o.glFormat = OpenGLColourFormat::Unorm8;
            else if (format == "rgba32f")
                o.glFormat = OpenGLColourFormat::Float32;
            else
                usageError("--gl-format: expected rgba8 or rgba32f, got '" + format + "'");
        } else if (flag == "--save-images") {
            o.saveImagesDir = value();
        } else if (flag == "--no-rss") {
            o.measureRss = false;
        } else if (flag == "--stats") {
            o.stats = true;
        } else if (flag == "--only-shadelab-scene") {
            o.onlyShadelabScene = value();
        } else {
            usageError("unknown option '" + flag + "'");
        }
    }
    if (o.scenes.empty()) o.scenes = kAllScenes;
    return o;
}

// The scene called name, at the command line's size, threads and bunny.
std::optional<BenchScene> makeScene(const Options& o, const std::string& name) {
    BenchSceneSettings settings;
    settings.width = o.width;
    settings.height = o.height;
    settings.threads = o.threads;
    settings.bunnyPath = o.bunnyPath;
    return makeBenchScene(settings, name);
}

// ---- Timing -------------------------------------------------------------------------------------

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Timing {
    double median = 0, min = 0, max = 0;
};

Timing summarize(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    std::size_t n = ms.size();
    Timing t;
    if (n == 0) return t;
    t.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    t.min = ms.front();
    t.max = ms.back();
    return t;
}

std::string formatTiming(const Timing& t) {
    char text[96];
    std::snprintf(text, sizeof text, "%.1f (%.1f-%.1f)", t.median, t.min, t.max);
    return text;
}

// Times several kinds of frame in rounds: W untimed rounds, then N timed, each round one frame
// of every kind in turn. Interleaved, a slow drift of the machine (other processes, the virtual
// machine's host) falls on every kind alike instead of on whichever ran during it, so the ratios
// hold better than the absolute times. A frame returns false to stop (an error).
std::vector<Timing> timeInRounds(const std::vector<std::function<bool()>>& frames,
                                 const Options& o) {
    std::vector<std::vector<double>> ms(frames.size());
    for (int round = 0; round < o.warmup + o.frames; ++round)
        for (std::size_t k = 0; k < frames.size(); ++k) {
            auto start = Clock::now();
            if (!frames[k]()) return {};
            if (round >= o.warmup) ms[k].push_back(millisecondsSince(start));
        }
    std::vector<Timing> timings;
    for (std::vector<double>& series : ms) timings.push_back(summarize(series));
    return timings;
}

struct SceneTimes {
    Timing render;    // Shadelab render(): the frame time of the ratio
    Timing renderer;  // Shadelab Renderer::render() of one Renderer kept across frames
    Timing glFinish;  // llvmpipe clear + draw + glFinish: the frame time of the ratio
    Timing glRead;    // llvmpipe clear + draw + glReadPixels
    Image renderImage, rendererImage, glImage;
    std::string glError;  // non-empty: llvmpipe could not draw the scene (then no gl* times)
};

SceneTimes timeScene(const BenchScene& b, const Options& o, bool withOpenGL) {
    SceneTimes t;
    Renderer renderer;
    std::unique_ptr<OpenGLScene> gl;
    if (withOpenGL) {
        gl = OpenGLScene::upload(b.scene, b.meshes, o.glFormat, &t.glError);
        if (gl) {
            // The first draw also compiles llvmpipe's shader variants.
            gl->draw();
            gl->finish();
        }
    }
    std::vector<std::function<bool()>> frames = {[&] {
                                                     t.renderImage = render(b.scene, b.meshes);
                                                     return true;
                                                 },
                                                 [&] {
                                                     renderer.render(b.scene, b.meshes,
                                                                     t.rendererImage);
                                                     return true;
                                                 }};
    if (gl) {
        frames.push_back([&] {
            gl->draw();
            gl->finish();
            return true;
        });
        frames.push_back([&] {
            gl->draw();
            return gl->readPixels(&t.glError);
        });
    }
    std::vector<Timing> timings = timeInRounds(frames, o);
    if (timings.empty()) return t;  // a readback failed: glError says why
    if (o.stats) {
        RenderStats s;
        renderer.render(b.scene, b.meshes, &s);
        std::fprintf(stderr,
                     "%s: Renderer frame: %llu triangles in, %llu culled, %llu binned, %llu tile "
                     "entries, %llu pixels shaded; ms: normals %.2f, vertex %.2f, set-up %.2f, "
                     "raster+shade %.2f, resolve %.2f\n",
                     b.name.c_str(), static_cast<unsigned long long>(s.trianglesIn),
                     static_cast<unsigned long long>(s.trianglesCulled),
                     static_cast<unsigned long long>(s.trianglesBinned),
                     static_cast<unsigned long long>(s.binEntries),
                     static_cast<unsigned long long>(s.pixelsShaded), s.normalsMs, s.vertexMs,
                     s.setupMs, s.rasterMs, s.resolveMs);
    }
    t.render = timings[0];
    t.renderer = timings[1];
    if (gl) {
        t.glFinish = timings[2];
        t.glRead = timings[3];
        t.glImage = gl->image();
    }
    return t;
}

// Fraction of pixels that differ from the (black) background: the scene's screen coverage.
double coverage(const Image& image) {
    std::size_t covered = 0, count = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* p = &image.pixels[i * 3];
        if (p[0] != 0 || p[1] != 0 || p[2] != 0) ++covered;
    }
    return count == 0 ? 0.0 : static_cast<double>(covered) / static_cast<double>(count);
}

std::string formatAgreement(const Image& a, const Image& b) {
    ImageDifference d = compareImages(a, b, kOffThreshold);
    if (!d.sameSize) return "size differs | -";
    char text[96];
    if (std::isinf(d.psnrDb))
        std::snprintf(text, sizeof text, "identical | %.3f%%", 100.0 * d.fractionOverThreshold);
    else
        std::snprintf(text, sizeof text, "%.1f | %.3f%%", d.psnrDb,
                      100.0 * d.fractionOverThreshold);
    return text;
}

void saveImage(const Options& o, const Image& image, const std::string& name) {
    if (o.saveImagesDir.empty()) return;
    std::error_code ignored;
    std::filesystem::create_directories(o.saveImagesDir, ignored);
    std::string path = (std::filesystem::path(o.saveImagesDir) / (name + ".png")).string();
    try {
        writePng(image, path);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_compare: %s not written: %s\n", path.c_str(), e.what());
    }
}

// ---- Peak memory --------------------------------------------------------------------------------

// The child: renders the scene once with Shadelab and exits, so that its peak RSS is Shadelab's
// (mesh, shading mesh, buffers, image) and not llvmpipe's.
int runOnlyShadelab(const Options& o) {
    std::optional<BenchScene> b = makeScene(o, o.onlyShadelabScene);
    if (!b) {
        std::fprintf(stderr, "shadelab_compare: cannot build scene '%s'\n",
                     o.onlyShadelabScene.c_str());
        return 3;
    }
    Image image = render(b->scene, b->meshes);
    return image.pixels.empty() ? 1 : 0;
}

// Re-executes this program with --only-shadelab-scene sphere-phong and returns the child's peak
// resident set in bytes (wait4's ru_maxrss), or nullopt. Called before OpenGL starts, while this
// process is small: a forked child starts with the parent's resident pages counted.
std::optional<double> peakRssOfShadelabChild(const Options& o, std::string& note) {
    std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
    std::string threads = std::to_string(o.threads);
    std::vector<std::string> args = {"shadelab_compare",
                                     "--only-shadelab-scene",
                                     "sphere-phong",
                                     "--size",
                                     size,
                                     "--threads",
                                     threads};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
        note = std::string("fork failed: ") + std::strerror(errno);
        return std::nullopt;
    }
    if (pid == 0) {
        execv("/proc/self/exe", argv.data());
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) {
        note = std::string("wait4 failed: ") + std::strerror(errno);
        return std::nullopt;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        note = "the child failed (status " + std::to_string(status) + ")";
        return std::nullopt;
    }
    return static_cast<double>(usage.ru_maxrss) * 1024.0;  // ru_maxrss is in KiB on Linux
}

// ---- The report ---------------------------------------------------------------------------------

std::string loadAverage() {
    std::ifstream file("/proc/loadavg");
    std::string one, five, fifteen;
    file >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

// Threads of this process that llvmpipe named as its rasterizer threads ("llvmpipe-N"): what
// LP_NUM_THREADS actually gave.
int llvmpipeThreadCount() {
    int count = 0;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream comm(task.path() / "comm");
        std::string name;
        std::getline(comm, name);
        if (name.rfind("llvmpipe-", 0) == 0) ++count;
    }
    return count;
}

std::string nowText() {
    std::time_t now = std::time(nullptr);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
    return text;
}

int runComparison(const Options& o) {
    std::optional<double> peakRss;
    std::string rssNote;
    bool wantsSphere =
        std::find(o.scenes.begin(), o.scenes.end(), "sphere-phong") != o.scenes.end() ||
        std::find(o.scenes.begin(), o.scenes.end(), "threads") != o.scenes.end();
    if (o.measureRss && wantsSphere) {
        std::fprintf(stderr, "peak RSS: rendering sphere-phong in a child process...\n");
        peakRss = peakRssOfShadelabChild(o, rssNote);
    }

    OpenGLStartOptions start;
    start.llvmpipeThreads = o.threads;
    std::string glError;
    bool glStarted = startOpenGL(start, &glError);
    const char* lpThreads = std::getenv("LP_NUM_THREADS");

    std::printf("## Shadelab against llvmpipe\n\n");
    std::printf("- started: %s; load average at start: %s\n", nowText().c_str(),
                loadAverage().c_str());
    std::printf(
        "- image %dx%d, back-face culling; %d warm-up + %d timed rounds per scene, each round "
        "one frame of every column in turn\n",
        o.width, o.height, o.warmup, o.frames);
    std::printf(
        "- Shadelab: %d thread(s) (hardware threads: %d); illumination kernel %s, tile coverage "
        "kernels %s\n",
        o.threads, hardwareThreads(), illuminationBatchIsa(), tileCoverageIsa());
    std::printf(
        "- llvmpipe: %s, LP_NUM_THREADS=%s (%d rasterizer threads running), %s colour buffer + "
        "DEPTH32F\n",
        glStarted ? openGLDescription().c_str() : ("unavailable: " + glError).c_str(),
        lpThreads != nullptr ? lpThreads : "(unset)", llvmpipeThreadCount(),
        o.glFormat == OpenGLColourFormat::Unorm8 ? "RGBA8" : "RGBA32F");
    std::printf(
        "- frame: Shadelab = one Renderer::render() call of a Renderer kept across frames "
        "(buffers and normals reused, as llvmpipe reuses its uploaded buffers; ratio and met use "
        "it), and one render() call (which also builds the normals and buffers) beside it; "
        "llvmpipe = clear + draw + glFinish of the scene uploaded once, and clear + draw + "
        "glReadPixels beside it\n");
    std::printf(
        "- ms are median (min-max); ratio = llvmpipe / Shadelab; agreement: PSNR of "
        "Shadelab's render() image against llvmpipe's, and pixels off by more than %d/255\n\n",
        kOffThreshold);
    std::printf(
        "| scene | coverage | Shadelab Renderer ms | Shadelab render() ms | llvmpipe ms | "
        "llvmpipe + readback ms | ratio | ratio, render() | target | met | PSNR dB | "
        "off > %d/255 |\n",
        kOffThreshold);
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);

    std::vector<std::string> descriptions;
    for (const std::string& name : o.scenes) {
        if (name == "threads") continue;
        std::fprintf(stderr, "%s: building the scene...\n", name.c_str());
        std::optional<BenchScene> b = makeScene(o, name);
        if (!b) {
            std::printf("| %s | skipped: %s not found | | | | | | | | | | |\n", name.c_str(),
                        o.bunnyPath.c_str());
            continue;
        }
        descriptions.push_back(b->name + ": " + b->description);
        std::fprintf(stderr, "%s: timing Shadelab and llvmpipe in rounds...\n", name.c_str());
        SceneTimes t = timeScene(*b, o, glStarted);
        if (!glStarted) t.glError = glError;
        if (t.rendererImage.pixels != t.renderImage.pixels)
            std::fprintf(stderr, "%s: warning: Renderer's image differs from render()'s\n",
                         name.c_str());
        saveImage(o, t.renderImage, name + "-shadelab");
        char coverageText[32];
        std::snprintf(coverageText, sizeof coverageText, "%.1f%%", 100.0 * coverage(t.renderImage));
        if (!t.glError.empty()) {
            std::printf("| %s | %s | %s | %s | unavailable: %s | | | | %.0fx | | | |\n",
                        name.c_str(), coverageText, formatTiming(t.renderer).c_str(),
                        formatTiming(t.render).c_str(), t.glError.c_str(), b->targetRatio);
        } else {
            saveImage(o, t.glImage, name + "-llvmpipe");
            double ratio = t.glFinish.median / t.renderer.median;
            double oneCallRatio = t.glFinish.median / t.render.median;
            std::printf("| %s | %s | %s | %s | %s | %s | %.2f | %.2f | %.0fx | %s | %s |\n",
                        name.c_str(), coverageText, formatTiming(t.renderer).c_str(),
                        formatTiming(t.render).c_str(), formatTiming(t.glFinish).c_str(),
                        formatTiming(t.glRead).c_str(), ratio, oneCallRatio, b->targetRatio,
                        ratio >= b->targetRatio ? "yes" : "no",
                        formatAgreement(t.renderImage, t.glImage).c_str());
        }
        std::fflush(stdout);
    }

    if (std::find(o.scenes.begin(), o.scenes.end(), "threads") != o.scenes.end()) {
        std::fprintf(stderr, "threads: Shadelab sphere-phong, %d threads against 1...\n",
                     o.threads);
        std::optional<BenchScene> b = makeScene(o, "sphere-phong");
        Scene one = b->scene;
        one.options.threads = 1;
        Renderer manyRenderer, oneRenderer;
        Image images[4];
        std::vector<Timing> timings =
            timeInRounds({[&] {
                              images[0] = render(b->scene, b->meshes);
                              return true;
                          },
                          [&] {
                              images[1] = render(one, b->meshes);
                              return true;
                          },
                          [&] {
                              images[2] = manyRenderer.render(b->scene, b->meshes);
                              return true;
                          },
                          [&] {
                              images[3] = oneRenderer.render(one, b->meshes);
                              return true;
                          }},
                         o);
        std::printf(
            "\n| threads | Shadelab %d threads ms | Shadelab 1 thread ms | speed-up | target | "
            "met | PSNR dB | off > %d/255 |\n",
            o.threads, kOffThreshold);
        std::printf("|---|---|---|---|---|---|---|---|\n");
        for (int k = 0; k < 2; ++k) {
            const Timing& many = timings[2 * k];
            const Timing& single = timings[2 * k + 1];
            double ratio = single.median / many.median;
            std::printf("| sphere-phong, %s, %d against 1 | %s | %s | %.2f | 1.8x | %s | %s |\n",
                        k == 0 ? "render()" : "Renderer", o.threads, formatTiming(many).c_str(),
                        formatTiming(single).c_str(), ratio, ratio >= 1.8 ? "yes" : "no",
                        formatAgreement(images[2 * k], images[2 * k + 1]).c_str());
        }
    }

    std::printf("\nScenes:\n\n");
    for (const std::string& d : descriptions) std::printf("- %s\n", d.c_str());
    if (peakRss) {
        double mb = *peakRss / 1e6;
        std::printf(
            "\nPeak RSS of a process that builds sphere-phong and renders it once with "
            "Shadelab (%d threads, no OpenGL): %.0f MB (limit %.0f MB: %s)\n",
            o.threads, mb, kPeakRssLimitMb, mb < kPeakRssLimitMb ? "met" : "not met");
    } else if (o.measureRss && wantsSphere) {
        std::printf("\nPeak RSS: not measured (%s)\n", rssNote.c_str());
    }
    std::printf("\nLoad average at the end: %s\n", loadAverage().c_str());
    return 0;
}

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
    using namespace shadelab;
    try {
        Options options = parseOptions(argc, argv);
        if (!options.onlyShadelabScene.empty()) return runOnlyShadelab(options);
        return runComparison(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_compare: %s\n", e.what());
        return 1;
    }
}
