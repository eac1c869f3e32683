// The renderer: the one module that sees every layer. It transforms each object to eye space,
// lights it with the chosen shading method, clips, rasterizes and resolves the image.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/data_images.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

struct RenderStats {
    std::uint64_t trianglesIn = 0;       // triangles submitted
    std::uint64_t trianglesCulled = 0;   // removed by face culling or as degenerate on screen
    std::uint64_t trianglesClipped = 0;  // triangles that crossed a clip plane and were cut
    std::uint64_t trianglesSkipped = 0;  // with non-finite coordinates, skipped
    std::uint64_t trianglesOutside = 0;  // wholly outside the view volume
    std::uint64_t trianglesBinned = 0;   // set-up triangles (pieces of clipped ones count each)
                                         // handed to the rasterizer
    std::uint64_t binEntries = 0;        // tiled pipeline: triangle-in-tile entries of the bins
    std::uint64_t pixelsCovered = 0;     // samples that passed the depth test
    std::uint64_t pixelsShaded = 0;      // samples shaded: both pipelines shade each covered
                                         // one as it passes (so equal to pixelsCovered)
    // Wall-clock milliseconds per stage, summed over objects.
    double normalsMs = 0;  // building the shading mesh (vertex normals); 0 when reused
    double vertexMs = 0;   // vertex stage
    double setupMs = 0;    // clipping, set-up, culling and binning (the front end)
    double rasterMs = 0;   // coverage, depth and shading (the back end)
    double resolveMs = 0;  // SSAA filter and 8-bit encoding (tiled without SSAA or alpha: 0,
                           // since the back end encodes each tile as part of rasterMs)
};

// Loads the mesh of every object (a mesh named twice is read once). Throws Error(Input).
std::vector<TriangleMesh> loadSceneMeshes(const Scene& scene);

// What identifies the meshes loadSceneMeshes reads: each object's mesh and where it came from
// and, for a file, its size and modification time, so that a file changed in place gives another
// key. The Python package and the web module keep loaded meshes under it.
std::string sceneMeshKey(const Scene& scene);

// The camera actually used: the scene's, or one framed on the objects when it has none, with
// the clip planes it leaves at 0 fitted to the objects (framing.h).
Camera resolveCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes);

// The light of a scene that has none, "one white light near the camera": a point light above
// and to the right of the eye. The renderer and the pixel explanation both use it.
Light defaultLight(const Camera& camera);

// Renders scene; meshes[i] is the mesh of scene.objects[i]. Throws Error(Limit) for an image
// beyond kMaxImageSide / kMaxImageSamples and Error(Usage) for an invalid camera. With data, also
// fills the frame's data images (data_images.h); without, the frame costs nothing more.
Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes,
             RenderStats* stats = nullptr, DataImages* data = nullptr);

// A renderer that keeps its buffers and each object's shading mesh (normals) from one frame to
// the next, for rendering many frames: benchmarks, the viewer, parameter sweeps. The image is
// the same as render()'s. Meshes are recognised by address and size: after changing a mesh in
// place, call forget().
class Renderer {
public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                 RenderStats* stats = nullptr, DataImages* data = nullptr);
    // The same, into image, reusing its memory: frame after frame of the same size touch no
    // new pages (a fresh 1920x1080 image is 6 MB of page faults).
    void render(const Scene& scene, const std::vector<TriangleMesh>& meshes, Image& image,
                RenderStats* stats = nullptr, DataImages* data = nullptr);
    void forget();

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace shadelab
