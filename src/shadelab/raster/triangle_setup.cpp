// Fixed-point snapping, orientation and bounds (see triangle_setup.h).
#include "shadelab/raster/triangle_setup.h"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

// Floor division for a positive divisor, correct for negative numerators too.
std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

}  // namespace

bool setupTriangle(const RasterVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    FixedVertex fixed[3] = {snapVertex(in[0]), snapVertex(in[1]), snapVertex(in[2])};
    return setupTriangle(fixed, viewport, out);
}

bool setupTriangle(const FixedVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    std::int64_t x[3] = {in[0].x, in[1].x, in[2].x}, y[3] = {in[0].y, in[1].y, in[2].y};
    // Doubled signed area (B-A) x (C-A) in y-down pixel coordinates: negative when the vertices
    // run counter-clockwise as the viewer sees them (y up), that is for a front face.
    std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area == 0) return false;
    out.frontFacing = area < 0;
    // The edge functions want a positive area: swap vertices 1 and 2 of a front face,
    // remembering where each setup vertex came from.
    int order[3] = {0, 1, 2};
    if (area < 0) {
        order[1] = 2;
        order[2] = 1;
        area = -area;
    }
    for (int i = 0; i < 3; ++i) {
        int s = order[i];
        out.x[i] = static_cast<std::int32_t>(x[s]);
        out.y[i] = static_cast<std::int32_t>(y[s]);
        out.z[i] = in[s].z;
        out.invW[i] = in[s].invW;
        out.source[i] = static_cast<std::uint8_t>(s);
    }
    out.doubleArea = area;
    out.invDoubleArea = 1.0f / static_cast<float>(area);

    // Pixel (px, py) has its centre at ((px + 0.5), (py + 0.5)) pixels; it can be covered only
    // if that centre lies within the fixed-point bounding box.
    std::int64_t minX = std::min({x[0], x[1], x[2]});
    std::int64_t maxX = std::max({x[0], x[1], x[2]});
    std::int64_t minY = std::min({y[0], y[1], y[2]});
    std::int64_t maxY = std::max({y[0], y[1], y[2]});
    const std::int64_t half = kSubpixelScale / 2;
    std::int64_t px0 = floorDiv(minX - half + kSubpixelScale - 1, kSubpixelScale);
    std::int64_t px1 = floorDiv(maxX - half, kSubpixelScale) + 1;
    std::int64_t py0 = floorDiv(minY - half + kSubpixelScale - 1, kSubpixelScale);
    std::int64_t py1 = floorDiv(maxY - half, kSubpixelScale) + 1;
    out.bounds.x0 = static_cast<int>(std::max<std::int64_t>(px0, viewport.x0));
    out.bounds.x1 = static_cast<int>(std::min<std::int64_t>(px1, viewport.x1));
    out.bounds.y0 = static_cast<int>(std::max<std::int64_t>(py0, viewport.y0));
    out.bounds.y1 = static_cast<int>(std::min<std::int64_t>(py1, viewport.y1));
    return out.bounds.x0 < out.bounds.x1 && out.bounds.y0 < out.bounds.y1;
}

}  // namespace shadelab
