// The web module's session: what the page's worker asks of the renderer, as plain C++ so that it
// is compiled and tested natively as well as with Emscripten (bindings.cpp gives it to
// JavaScript as the class "Session"). Every request takes the arguments of `shadelab render`
// without -o (parseRenderArgs with RenderCommandKind::Library), so the page's state, its URL and
// the native command line are one thing.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {

// One rendered frame: width * height RGBA8 pixels, row 0 at the top.
struct WebFrame {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    double ms = 0;  // wall time of the whole request: parse, load (if any), render, RGBA
};

class WebSession {
public:
    WebSession();
    ~WebSession();
    WebSession(const WebSession&) = delete;
    WebSession& operator=(const WebSession&) = delete;

    // Renders args. The pixels are exactly those `shadelab render args -o OUT.png` writes, with
    // alpha 255 where the image has no alpha channel (an opaque background). The frame is the
    // session's own and is overwritten by the next render, so that a frame of the same size
    // reuses its memory. Throws Error as the CLI does (its message is the CLI's); the options
    // that write files (-o, the data images --depth, --normal, --object-id) are refused.
    const WebFrame& render(const std::vector<std::string>& args);

    // The explanation of pixel (x, y) of the image render(args) makes (explain/pixel_explain.h)
    // as the JSON of `shadelab explain args --pixel X,Y --json`.
    std::string explainJson(const std::vector<std::string>& args, int x, int y);

    // The scene file (scene_file.h) that `shadelab render --scene` reads back to the scene of
    // args. Paths are written as given (relative to the working directory, the module's /files).
    std::string sceneText(const std::vector<std::string>& args);

    // The camera of args (the scene's, or the automatic one framed on the objects) moved as the
    // viewer's orbit camera moves it: op "orbit" (dx, dy pixels), "pan" (dx, dy pixels, with
    // imageHeight pixels spanning the view) or "zoom" (dy steps, positive closer). Returns a
    // JSON object of render options (flag names without "--", values as the command line writes
    // them) to set in the state: eye, target, up, fov, and ortho-height, near, far when the
    // camera has them; an option the moved camera refuses (the automatic camera's azimuth,
    // elevation, distance, zoom, up-axis) is given as null, to be removed from the state.
    std::string moveCamera(const std::vector<std::string>& args, const std::string& op, float dx,
                           float dy, int imageHeight);

    // The parameter table (parameter_table.h) as a JSON array, one object per row, for the page
    // to build its panel from.
    static std::string parameterTableJson();

    // Meshes read from files so far (a mesh kept between requests is not read again).
    std::size_t meshLoads() const { return meshLoads_; }

private:
    using MeshList = std::shared_ptr<const std::vector<TriangleMesh>>;
    RenderCommand parse(const std::vector<std::string>& args) const;
    MeshList meshesOf(const Scene& scene);

    Renderer renderer_;
    Image image_;
    WebFrame frame_;
    // The meshes of a few scenes, keyed by each object's mesh and, for a file, its size and
    // modification time, so that a file written again (a dropped file of the same name) is read
    // again.
    std::map<std::string, MeshList> cache_;
    // The meshes of the last frame, kept while the renderer may recognise them by address.
    MeshList lastMeshes_;
    std::size_t meshLoads_ = 0;
};

}  // namespace shadelab
