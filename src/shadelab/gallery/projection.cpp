// projectToPixel: clip = clipFromView * viewFromWorld * p, divide, viewport.
#include "shadelab/gallery/projection.h"

#include <cmath>

namespace shadelab {

PixelPoint projectToPixel(const Camera& camera, int width, int height, Vec3 pointWorld) {
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    Mat4 clipFromWorld = camera.clipFromView(aspect) * camera.viewFromWorld();
    Vec4 clip = clipFromWorld * Vec4(pointWorld, 1.0f);
    PixelPoint p;
    if (!(clip.w > 0.0f)) return p;
    Vec3 ndc = clip.xyz() / clip.w;
    p.x = (ndc.x + 1.0f) * 0.5f * static_cast<float>(width);
    p.y = (1.0f - ndc.y) * 0.5f * static_cast<float>(height);
    p.depth = (ndc.z + 1.0f) * 0.5f;
    p.visible = std::fabs(ndc.x) <= 1.0f && std::fabs(ndc.y) <= 1.0f && std::fabs(ndc.z) <= 1.0f;
    return p;
}

}  // namespace shadelab
