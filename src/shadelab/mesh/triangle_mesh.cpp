// Bounds of a TriangleMesh.
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

Bounds computeBounds(const TriangleMesh& mesh) {
    Bounds bounds;
    const std::size_t positionCount = mesh.positions.size();
    for (const Triangle& triangle : mesh.triangles) {
        for (std::uint32_t index : triangle) {
            // Unreferenced vertices (a file's spare points) and non-finite ones (which the
            // renderer skips) must not move the camera framing.
            if (index >= positionCount) continue;
            Vec3 p = mesh.positions[index];
            if (!isFinite(p)) continue;
            if (bounds.empty) {
                bounds.min = bounds.max = p;
                bounds.empty = false;
            } else {
                bounds.min = minComponents(bounds.min, p);
                bounds.max = maxComponents(bounds.max, p);
            }
        }
    }
    return bounds;
}

}  // namespace shadelab
