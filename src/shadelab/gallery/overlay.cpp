// Markers and wireframes of overlay.h.
#include "shadelab/gallery/overlay.h"

#include <cmath>

#include "shadelab/gallery/canvas.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/mesh/mesh_check.h"

namespace shadelab {

std::size_t drawTJunctionMarkers(Image& image, const Scene& scene,
                                 const std::vector<TriangleMesh>& meshes, const Camera& camera,
                                 Vec3 colour) {
    std::size_t drawn = 0;
    int radius = std::max(4, std::min(image.width, image.height) / 60);
    for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i) {
        const TriangleMesh& mesh = meshes[i];
        for (const TJunction& t : findTJunctions(mesh, meshTolerance(mesh, {}))) {
            Vec3 world = transformPoint(scene.objects[i].worldFromObject, mesh.positions[t.vertex]);
            PixelPoint p = projectToPixel(camera, image.width, image.height, world);
            if (!p.visible) continue;
            drawMarker(image, static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)),
                       radius, colour);
            ++drawn;
        }
    }
    return drawn;
}

void drawWireframe(Image& image, const TriangleMesh& mesh, const Mat4& worldFromObject,
                   const Camera& camera, Vec3 colour) {
    std::vector<PixelPoint> projected;
    projected.reserve(mesh.positions.size());
    for (Vec3 p : mesh.positions)
        projected.push_back(
            projectToPixel(camera, image.width, image.height, transformPoint(worldFromObject, p)));
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const PixelPoint& a = projected[t[k]];
            const PixelPoint& b = projected[t[(k + 1) % 3]];
            if (!(a.depth > 0 && b.depth > 0 && a.depth < 1 && b.depth < 1)) continue;
            drawLine(image, static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y)),
                     static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y)), colour);
        }
}

}  // namespace shadelab
