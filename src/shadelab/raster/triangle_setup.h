// Triangle setup for the reference rasterizer: snapping to fixed point, orientation (which gives
// facing), and the pixel bounding box.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "shadelab/core/simd.h"

namespace shadelab {

// Sub-pixel precision of vertex positions: 1/256 of a pixel.
constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixelScale = 1 << kSubpixelBits;

// A projected vertex: x, y in pixels with y pointing down (row 0 at the top), depth z in
// [0, 1], and 1/w of the clip-space position (for perspective-correct interpolation).
struct RasterVertex {
    float x = 0, y = 0, z = 0, invW = 1;
};

// Half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Fixed-point coordinates fit 32 bits: within the guard band (clipper.h) they stay below
// (16384 + 2 * 8192) * 256 in magnitude. Edge functions multiply them in 64 bits. The record is
// kept small because the tiled pipeline stores one per triangle and reads it back per tile.
struct TriangleSetup {
    // Fixed-point vertices, reordered so that the doubled signed area is positive.
    std::int32_t x[3], y[3];
    std::int64_t doubleArea;
    float invDoubleArea;  // 1 / float(doubleArea), once per triangle
    float z[3], invW[3];
    std::uint8_t source[3];  // input vertex index of each setup vertex: {0, 1, 2} or {0, 2, 1}
    bool frontFacing;        // the input vertices run counter-clockwise as the viewer sees them
    PixelRect bounds;        // pixels whose centres may be covered, clipped to the viewport
};

// A projected vertex snapped to the fixed-point grid.
struct FixedVertex {
    std::int32_t x = 0, y = 0;
    float z = 0, invW = 1;
};

// Rounds to the nearest 1/256 pixel, halves away from zero (as llround, without the call): x
// times 256 is exact in double, and so is adding one half to it within the guard band's range.
inline std::int64_t snapToSubpixels(float pixels) {
    double scaled = static_cast<double>(pixels) * kSubpixelScale;
    return static_cast<std::int64_t>(scaled + (scaled < 0 ? -0.5 : 0.5));
}

inline FixedVertex snapVertex(const RasterVertex& v) {
    return {static_cast<std::int32_t>(snapToSubpixels(v.x)),
            static_cast<std::int32_t>(snapToSubpixels(v.y)), v.z, v.invW};
}

// The doubled signed area (B - A) x (C - A) in y-down pixel coordinates: negative when the
// vertices run counter-clockwise as the viewer sees them (y up), that is for a front face.
inline std::int64_t doubledSignedArea(const FixedVertex& a, const FixedVertex& b,
                                      const FixedVertex& c) {
    return std::int64_t{b.x - a.x} * (c.y - a.y) - std::int64_t{b.y - a.y} * (c.x - a.x);
}

// The pixels whose centres a triangle of vertices a, b, c may cover, clipped to the viewport
// (empty where it covers none).
__attribute__((always_inline)) inline PixelRect triangleBounds(const FixedVertex& a,
                                                               const FixedVertex& b,
                                                               const FixedVertex& c,
                                                               const PixelRect& viewport) {
    // Pixel (px, py) has its centre at ((px + 0.5), (py + 0.5)) pixels; it can be covered only
    // if that centre lies within the fixed-point bounding box. In 32 bits: the coordinates stay
    // below 2^23 in magnitude (TriangleSetup). Floor division by the sub-pixel scale is an
    // arithmetic shift, which C++20 defines for negative numbers too. In vector lanes (x, y, and
    // two unused), with no branch: GCC compiles the scalar minima and maxima, pairwise or
    // three-way, to branches on the vertices' order, which a mesh's triangles mispredict.
    static_assert(kSubpixelScale == 1 << kSubpixelBits);
    static_assert(sizeof(FixedVertex) == 16 && offsetof(FixedVertex, y) == 4);
    constexpr std::int32_t kScale = kSubpixelScale, kHalf = kScale / 2;
    auto load = [](const FixedVertex& v) {
        simd::Int4 lanes;
        __builtin_memcpy(&lanes, &v, sizeof lanes);
        return lanes;
    };
    auto minOf = [](simd::Int4 p, simd::Int4 q) { return p < q ? p : q; };
    auto maxOf = [](simd::Int4 p, simd::Int4 q) { return p > q ? p : q; };
    const simd::Int4 va = load(a), vb = load(b), vc = load(c);
    // min x, min y, max x, max y: rounded up to the first pixel centre inside, and down to the
    // last, plus one.
    simd::Int4 rect =
        __builtin_shufflevector(minOf(minOf(va, vb), vc), maxOf(maxOf(va, vb), vc), 0, 1, 4, 5);
    rect = ((rect + simd::Int4{kScale - 1 - kHalf, kScale - 1 - kHalf, -kHalf, -kHalf}) >>
            kSubpixelBits) +
           simd::Int4{0, 0, 1, 1};
    const simd::Int4 view = {viewport.x0, viewport.y0, viewport.x1, viewport.y1};
    const simd::Int4 isLow = {-1, -1, 0, 0};
    rect = isLow ? maxOf(rect, view) : minOf(rect, view);
    return {rect[0], rect[1], rect[2], rect[3]};
}

inline bool isEmpty(const PixelRect& r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }

// setupTriangle of (a, b, c) given their doubledSignedArea: inline, for the tiled set-up loop,
// which has the area from its facing test.
inline bool setupTriangleWithArea(const FixedVertex& a, const FixedVertex& b, const FixedVertex& c,
                                  std::int64_t area, const PixelRect& viewport,
                                  TriangleSetup& out) {
    if (area == 0) return false;
    // The edge functions want a positive area: swap vertices 1 and 2 of a front face,
    // remembering where each setup vertex came from.
    const bool front = area < 0;
    const FixedVertex& second = front ? c : b;
    const FixedVertex& third = front ? b : c;
    out.frontFacing = front;
    out.x[0] = a.x, out.x[1] = second.x, out.x[2] = third.x;
    out.y[0] = a.y, out.y[1] = second.y, out.y[2] = third.y;
    out.z[0] = a.z, out.z[1] = second.z, out.z[2] = third.z;
    out.invW[0] = a.invW, out.invW[1] = second.invW, out.invW[2] = third.invW;
    out.source[0] = 0;
    out.source[1] = front ? 2 : 1;
    out.source[2] = front ? 1 : 2;
    out.doubleArea = front ? -area : area;
    out.invDoubleArea = 1.0f / static_cast<float>(out.doubleArea);
    out.bounds = triangleBounds(a, b, c, viewport);
    return !isEmpty(out.bounds);
}

// Returns false (nothing to draw) for a triangle with zero area after snapping or one whose
// bounding box misses the viewport.
bool setupTriangle(const FixedVertex in[3], const PixelRect& viewport, TriangleSetup& out);
bool setupTriangle(const RasterVertex in[3], const PixelRect& viewport, TriangleSetup& out);

}  // namespace shadelab
