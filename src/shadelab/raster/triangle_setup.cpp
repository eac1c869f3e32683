// Fixed-point snapping, orientation and bounds (see triangle_setup.h).
#include "shadelab/raster/triangle_setup.h"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

// Floor division by the sub-pixel scale, a power of two: an arithmetic shift, which C++20
// defines for negative numbers too (floor, not truncation).
std::int64_t floorDivSubpixels(std::int64_t a) {
    static_assert(kSubpixelScale == 1 << kSubpixelBits);
    return a >> kSubpixelBits;
}

}  // namespace

bool setupTriangle(const RasterVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    FixedVertex fixed[3] = {snapVertex(in[0]), snapVertex(in[1]), snapVertex(in[2])};
    return setupTriangle(fixed, viewport, out);
}

bool setupTriangle(const FixedVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    const std::int64_t x0 = in[0].x, y0 = in[0].y;
    // Doubled signed area (B-A) x (C-A) in y-down pixel coordinates: negative when the vertices
    // run counter-clockwise as the viewer sees them (y up), that is for a front face.
    std::int64_t area = (in[1].x - x0) * (in[2].y - y0) - (in[1].y - y0) * (in[2].x - x0);
    if (area == 0) return false;
    out.frontFacing = area < 0;
    // The edge functions want a positive area: swap vertices 1 and 2 of a front face,
    // remembering where each setup vertex came from.
    const int second = area < 0 ? 2 : 1, third = 3 - second;
    area = area < 0 ? -area : area;
    const FixedVertex* ordered[3] = {&in[0], &in[second], &in[third]};
    for (int i = 0; i < 3; ++i) {
        out.x[i] = ordered[i]->x;
        out.y[i] = ordered[i]->y;
        out.z[i] = ordered[i]->z;
        out.invW[i] = ordered[i]->invW;
    }
    out.source[0] = 0;
    out.source[1] = static_cast<std::uint8_t>(second);
    out.source[2] = static_cast<std::uint8_t>(third);
    out.doubleArea = area;
    out.invDoubleArea = 1.0f / static_cast<float>(area);

    // Pixel (px, py) has its centre at ((px + 0.5), (py + 0.5)) pixels; it can be covered only
    // if that centre lies within the fixed-point bounding box. (Pairwise min and max: the
    // three-way forms compiled to branches, which random vertex orders mispredict.)
    const std::int32_t minX = std::min(std::min(in[0].x, in[1].x), in[2].x);
    const std::int32_t maxX = std::max(std::max(in[0].x, in[1].x), in[2].x);
    const std::int32_t minY = std::min(std::min(in[0].y, in[1].y), in[2].y);
    const std::int32_t maxY = std::max(std::max(in[0].y, in[1].y), in[2].y);
    const std::int64_t half = kSubpixelScale / 2;
    std::int64_t px0 = floorDivSubpixels(minX - half + kSubpixelScale - 1);
    std::int64_t px1 = floorDivSubpixels(maxX - half) + 1;
    std::int64_t py0 = floorDivSubpixels(minY - half + kSubpixelScale - 1);
    std::int64_t py1 = floorDivSubpixels(maxY - half) + 1;
    out.bounds.x0 = static_cast<int>(std::max<std::int64_t>(px0, viewport.x0));
    out.bounds.x1 = static_cast<int>(std::min<std::int64_t>(px1, viewport.x1));
    out.bounds.y0 = static_cast<int>(std::max<std::int64_t>(py0, viewport.y0));
    out.bounds.y1 = static_cast<int>(std::min<std::int64_t>(py1, viewport.y1));
    return out.bounds.x0 < out.bounds.x1 && out.bounds.y0 < out.bounds.y1;
}

}  // namespace shadelab
