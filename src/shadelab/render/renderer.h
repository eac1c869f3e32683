// The renderer: the one module that sees every layer. It transforms each object to eye space,
// lights it with the chosen shading method, clips, rasterizes and resolves the image.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

struct RenderStats {
    std::uint64_t trianglesIn = 0;       // triangles submitted
    std::uint64_t trianglesCulled = 0;   // removed by face culling or as degenerate on screen
    std::uint64_t trianglesClipped = 0;  // triangles that crossed a clip plane and were cut
    std::uint64_t trianglesSkipped = 0;  // with non-finite coordinates, skipped
    std::uint64_t trianglesOutside = 0;  // wholly outside the view volume
    std::uint64_t pixelsCovered = 0;     // samples that passed the depth test
    std::uint64_t pixelsShaded = 0;      // samples shaded (the tiled pipeline shades each
                                         // visible sample once; the reference each covered one)
};

// Loads the mesh of every object (a mesh named twice is read once). Throws Error(Input).
std::vector<TriangleMesh> loadSceneMeshes(const Scene& scene);

// The camera actually used: the scene's, or one framed on the objects when it has none.
Camera resolveCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes);

// Renders scene; meshes[i] is the mesh of scene.objects[i]. Throws Error(Limit) for an image
// beyond kMaxImageSide / kMaxImageSamples and Error(Usage) for an invalid camera.
Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes,
             RenderStats* stats = nullptr);

}  // namespace shadelab
