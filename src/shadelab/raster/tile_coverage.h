// Coverage and depth of one triangle within one tile, several pixels at a time, for the tiled
// pipeline's visibility buffer. Bit for bit what rasterizeTriangle<false> does pixel by pixel:
// the same exact edge values, the same fill rule, the same float barycentrics and depth, the same
// depth test; only the arithmetic is laid out in vectors (GCC vector extensions): four lanes with
// SSE2, the baseline of every x86-64, or eight with AVX2, chosen at run time
// (tile_coverage_kernel.h, compiled once per instruction set).
//
// Edge values are integers. A triangle whose vertices span little (most of a dense mesh's) keeps
// every edge value of its bounding box within 32 bits, and steps them in 32-bit lanes; larger
// ones step them in doubles, which hold them exactly (they stay under 2^49 within the guard
// band). Either converts to the same float as the 64-bit integer would.
#pragma once

#include <algorithm>
#include <cstdint>

#include "shadelab/raster/rasterizer.h"

namespace shadelab {

// A tile's depth and owner buffers, row-major with the given stride, for pixels from (x0, y0).
struct TileCoverageTarget {
    float* depth;
    std::uint32_t* owner;
    int x0, y0, stride;  // stride a multiple of 8
};

// Whether every edge value t can reach within its bounding box, widened by eight pixels each way
// for the lanes a group of pixels computes beyond it, fits 32 bits: |e| <= 2 spanX spanY.
inline bool edgeValuesFit32Bits(const TriangleSetup& t) {
    std::int64_t spanX = std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]});
    std::int64_t spanY = std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]});
    constexpr std::int64_t kMargin = 8 * kSubpixelScale;
    return (spanX + kMargin) * (spanY + kMargin) < (std::int64_t{1} << 29);
}

// Rasterizes t within clipRect (inside the target's tile): for each covered pixel whose depth
// is less than the stored one, stores the depth and sets its owner to number. Returns how many
// pixels passed, as rasterizeTriangle<false> does.
using TileCoverageFn = std::uint64_t (*)(const TriangleSetup& t, const PixelRect& clipRect,
                                         const TileCoverageTarget& target, std::uint32_t number);

// The implementation for this CPU (AVX2 or SSE2; SHADELAB_ISA=sse2 forces the portable one).
TileCoverageFn tileCoverageForThisCpu();

inline std::uint64_t rasterizeCoverageInTile(const TriangleSetup& t, const PixelRect& clipRect,
                                             const TileCoverageTarget& target,
                                             std::uint32_t number) {
    static const TileCoverageFn chosen = tileCoverageForThisCpu();
    return chosen(t, clipRect, target, number);
}

namespace detail {
std::uint64_t rasterizeCoverageInTileSse2(const TriangleSetup&, const PixelRect&,
                                          const TileCoverageTarget&, std::uint32_t);
std::uint64_t rasterizeCoverageInTileAvx2(const TriangleSetup&, const PixelRect&,
                                          const TileCoverageTarget&, std::uint32_t);
}  // namespace detail

}  // namespace shadelab
