// The benchmark's WebAssembly module (bench/web/page/): a frame rendered from `shadelab render`
// options, as RGBA in the module's memory, with plain exported functions so that the page
// needs no binding library. The page's own module is apps/web/module/; this one stays minimal
// so that the benchmark runs without it.
#include <emscripten/emscripten.h>

#include <chrono>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace {

struct Frames {
    shadelab::Renderer renderer;
    std::vector<std::string> meshNames;  // of meshes, loaded once
    std::vector<shadelab::TriangleMesh> meshes;
    shadelab::Image image;
    std::vector<std::uint8_t> rgba;
    double ms = 0;
    std::string error;
};

Frames& frames() {
    static Frames f;
    return f;
}

}  // namespace

extern "C" {

// Renders the options in argsText (one a line); returns the RGBA pixels, or null with
// sl_error() set.
EMSCRIPTEN_KEEPALIVE const std::uint8_t* sl_render(const char* argsText) {
    Frames& f = frames();
    try {
        const auto start = std::chrono::steady_clock::now();
        std::vector<std::string> args;
        std::string text = argsText;
        for (std::size_t at = 0; at <= text.size();) {
            std::size_t end = text.find('\n', at);
            if (end == std::string::npos) end = text.size();
            if (end > at) args.push_back(text.substr(at, end - at));
            at = end + 1;
        }
        const shadelab::RenderCommand command =
            shadelab::parseRenderArgs(args, shadelab::RenderCommandKind::Library);
        std::vector<std::string> names;
        for (const auto& object : command.scene.objects) names.push_back(object.mesh);
        if (names != f.meshNames) {
            f.meshes = shadelab::loadSceneMeshes(command.scene);
            f.meshNames = names;
        }
        f.renderer.render(command.scene, f.meshes, f.image);
        const std::size_t pixels = static_cast<std::size_t>(f.image.width) * f.image.height;
        f.rgba.resize(pixels * 4);
        for (std::size_t i = 0; i < pixels; ++i) {
            f.rgba[4 * i] = f.image.pixels[3 * i];
            f.rgba[4 * i + 1] = f.image.pixels[3 * i + 1];
            f.rgba[4 * i + 2] = f.image.pixels[3 * i + 2];
            f.rgba[4 * i + 3] = 255;
        }
        f.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count();
        return f.rgba.data();
    } catch (const std::exception& e) {
        f.error = e.what();
        return nullptr;
    }
}
EMSCRIPTEN_KEEPALIVE int sl_width() { return frames().image.width; }
EMSCRIPTEN_KEEPALIVE int sl_height() { return frames().image.height; }
EMSCRIPTEN_KEEPALIVE double sl_ms() { return frames().ms; }
EMSCRIPTEN_KEEPALIVE const char* sl_error() { return frames().error.c_str(); }
}
