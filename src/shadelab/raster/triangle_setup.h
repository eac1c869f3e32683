// Triangle setup for the reference rasterizer: snapping to fixed point, orientation (which gives
// facing), and the pixel bounding box.
#pragma once

#include <cstdint>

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

// Returns false (nothing to draw) for a triangle with zero area after snapping or one whose
// bounding box misses the viewport.
bool setupTriangle(const FixedVertex in[3], const PixelRect& viewport, TriangleSetup& out);
bool setupTriangle(const RasterVertex in[3], const PixelRect& viewport, TriangleSetup& out);

}  // namespace shadelab
