// Coverage and depth of one triangle within one tile, four pixels at a time, for the tiled
// pipeline's visibility buffer. Bit for bit what rasterizeTriangle<false> does pixel by pixel:
// the same exact edge values, the same fill rule, the same float barycentrics and depth, the same
// depth test; only the arithmetic is laid out in vectors (GCC vector extensions, which SSE2, the
// baseline of every x86-64, runs four floats at a time).
//
// Edge values are integers. A triangle whose vertices span little (most of a dense mesh's) keeps
// every edge value of its bounding box within 32 bits, and steps them in 32-bit lanes; larger
// ones step them in doubles, which hold them exactly (they stay under 2^49 within the guard
// band). Either converts to the same float as the 64-bit integer would.
#pragma once

#include <algorithm>
#include <cstdint>

#include "shadelab/raster/rasterizer.h"

#pragma GCC diagnostic ignored "-Wpsabi"

namespace shadelab {

namespace coverage_lanes {
typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));
typedef double Double4 __attribute__((vector_size(32)));
typedef std::int64_t Int64x4 __attribute__((vector_size(32)));
}  // namespace coverage_lanes

// A tile's depth and owner buffers, row-major with the given stride, for pixels from (x0, y0).
struct TileCoverageTarget {
    float* depth;
    std::uint32_t* owner;
    int x0, y0, stride;  // stride a multiple of 4
};

// Whether every edge value t can reach within its bounding box, widened by four pixels each way
// for the lanes a group of four pixels computes beyond it, fits 32 bits: |e| <= 2 spanX spanY.
inline bool edgeValuesFit32Bits(const TriangleSetup& t) {
    std::int64_t spanX = std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]});
    std::int64_t spanY = std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]});
    constexpr std::int64_t kMargin = 8 * kSubpixelScale;
    return (spanX + kMargin) * (spanY + kMargin) < (std::int64_t{1} << 29);
}

// Rasterizes t within clipRect (inside the target's tile): for each covered pixel whose depth
// is less than the stored one, stores the depth and sets its owner to number. Returns how many
// pixels passed, as rasterizeTriangle<false> does.
inline std::uint64_t rasterizeCoverageInTile(const TriangleSetup& t, const PixelRect& clipRect,
                                             const TileCoverageTarget& target,
                                             std::uint32_t number) {
    using namespace coverage_lanes;
    const int x0 = std::max(t.bounds.x0, clipRect.x0), x1 = std::min(t.bounds.x1, clipRect.x1);
    const int y0 = std::max(t.bounds.y0, clipRect.y0), y1 = std::min(t.bounds.y1, clipRect.y1);
    if (x0 >= x1 || y0 >= y1) return 0;

    // Groups of four pixels aligned to the tile's columns, so that no group leaves its row.
    const int groupX0 = target.x0 + ((x0 - target.x0) & ~3);
    std::int64_t rowStart[3];
    edgeValuesAt(t, groupX0, y0, rowStart);
    std::int64_t stepX[3], stepY[3], threshold[3];
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const std::int64_t dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
        stepX[k] = -dy * kSubpixelScale;
        stepY[k] = dx * kSubpixelScale;
        // e + bias >= 0 with bias 0 or -1: e >= threshold.
        threshold[k] = -detail::fillRuleBias(dx, dy);
    }
    const Float4 invArea = Float4{} + t.invDoubleArea;
    const Float4 z0 = Float4{} + t.z[0], z1 = Float4{} + t.z[1], z2 = Float4{} + t.z[2];
    const Int4 lane{0, 1, 2, 3};
    const Int4 ownerNumber = Int4{} + static_cast<std::int32_t>(number);
    std::uint64_t passed = 0;

    // The depth test of one group of four pixels at x, given which are inside the edges and
    // their edge values as floats.
    auto shadeGroup = [&](float* depthRow, std::uint32_t* ownerRow, int x, Int4 covered,
                          const Float4 f[3]) {
        const Int4 column = Int4{} + x + lane;
        covered &= (column >= x0) & (column < x1);
        Float4 b0 = f[0] * invArea, b1 = f[1] * invArea, b2 = f[2] * invArea;
        Float4 z = b0 * z0 + b1 * z1 + b2 * z2;
        Float4 stored;
        __builtin_memcpy(&stored, depthRow, sizeof stored);
        Int4 pass = covered & (z < stored);
        if (!(pass[0] | pass[1] | pass[2] | pass[3])) return;
        Float4 newDepth = pass ? z : stored;
        __builtin_memcpy(depthRow, &newDepth, sizeof newDepth);
        Int4 owners;
        __builtin_memcpy(&owners, ownerRow, sizeof owners);
        owners = pass ? ownerNumber : owners;
        __builtin_memcpy(ownerRow, &owners, sizeof owners);
        passed += static_cast<std::uint64_t>(-(pass[0] + pass[1] + pass[2] + pass[3]));
    };

    if (edgeValuesFit32Bits(t)) {
        Int4 row[3], groupStep[3], limit[3];
        for (int k = 0; k < 3; ++k) {
            row[k] = (Int4{} + static_cast<std::int32_t>(rowStart[k])) +
                     lane * static_cast<std::int32_t>(stepX[k]);
            groupStep[k] = Int4{} + static_cast<std::int32_t>(4 * stepX[k]);
            limit[k] = Int4{} + static_cast<std::int32_t>(threshold[k]);
        }
        for (int y = y0; y < y1; ++y) {
            float* depthRow = target.depth + (y - target.y0) * target.stride - target.x0;
            std::uint32_t* ownerRow = target.owner + (y - target.y0) * target.stride - target.x0;
            Int4 e[3] = {row[0], row[1], row[2]};
            for (int x = groupX0; x < x1; x += 4) {
                Int4 covered = (e[0] >= limit[0]) & (e[1] >= limit[1]) & (e[2] >= limit[2]);
                if (covered[0] | covered[1] | covered[2] | covered[3]) {
                    const Float4 f[3] = {__builtin_convertvector(e[0], Float4),
                                         __builtin_convertvector(e[1], Float4),
                                         __builtin_convertvector(e[2], Float4)};
                    shadeGroup(depthRow + x, ownerRow + x, x, covered, f);
                }
                for (int k = 0; k < 3; ++k) e[k] += groupStep[k];
            }
            for (int k = 0; k < 3; ++k) row[k] += static_cast<std::int32_t>(stepY[k]);
        }
        return passed;
    }

    const Double4 laneD{0, 1, 2, 3};
    Double4 row[3], groupStep[3], limit[3];
    for (int k = 0; k < 3; ++k) {
        row[k] =
            (Double4{} + static_cast<double>(rowStart[k])) + laneD * static_cast<double>(stepX[k]);
        groupStep[k] = Double4{} + static_cast<double>(4 * stepX[k]);
        limit[k] = Double4{} + static_cast<double>(threshold[k]);
    }
    for (int y = y0; y < y1; ++y) {
        float* depthRow = target.depth + (y - target.y0) * target.stride - target.x0;
        std::uint32_t* ownerRow = target.owner + (y - target.y0) * target.stride - target.x0;
        Double4 e[3] = {row[0], row[1], row[2]};
        for (int x = groupX0; x < x1; x += 4) {
            Int64x4 inside = (e[0] >= limit[0]) & (e[1] >= limit[1]) & (e[2] >= limit[2]);
            Int4 covered = __builtin_convertvector(inside, Int4);
            if (covered[0] | covered[1] | covered[2] | covered[3]) {
                const Float4 f[3] = {__builtin_convertvector(e[0], Float4),
                                     __builtin_convertvector(e[1], Float4),
                                     __builtin_convertvector(e[2], Float4)};
                shadeGroup(depthRow + x, ownerRow + x, x, covered, f);
            }
            for (int k = 0; k < 3; ++k) e[k] += groupStep[k];
        }
        for (int k = 0; k < 3; ++k) row[k] += static_cast<double>(stepY[k]);
    }
    return passed;
}

}  // namespace shadelab
