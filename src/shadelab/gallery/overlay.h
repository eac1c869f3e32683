// Drawing mesh features over a rendered image: T-junction markers (`render --show-tjunctions`)
// and wireframes (figure 11). Both project with the camera the render used and ignore depth,
// so hidden features are drawn too.
#pragma once

#include <cstddef>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// Marks every T-junction vertex of every object (meshes[i] is scene.objects[i]'s mesh) with a
// ring and cross; image is the render of scene seen by camera. Returns the markers drawn.
std::size_t drawTJunctionMarkers(Image& image, const Scene& scene,
                                 const std::vector<TriangleMesh>& meshes, const Camera& camera,
                                 Vec3 colour = {1, 0.1f, 0.8f});

// Draws the edges of mesh, placed by worldFromObject, one pixel wide.
void drawWireframe(Image& image, const TriangleMesh& mesh, const Mat4& worldFromObject,
                   const Camera& camera, Vec3 colour);

}  // namespace shadelab
