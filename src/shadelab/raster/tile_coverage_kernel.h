// The body of the tile coverage (tile_coverage.h) for N = 4, 8 or 16 lanes, included by one
// source file per instruction set, each compiled with its own flags; everything it calls is
// inlined into the entry point there (flatten), so that no function built for AVX2 or AVX-512 can
// be picked by the linker for other callers (the build checks the objects' symbols,
// tests/raster/sources.cmake). The few AVX-512 intrinsics sit in branches that only N = 16
// instantiates.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_coverage_writes.h"
#include "shadelab/raster/tile_lanes.h"

namespace shadelab::detail {

// Where one triangle is drawn within one tile: its bounds within clipRect (not empty), the first
// column of its groups of N pixels (aligned to the tile's columns, so that no group leaves its
// row) and the tile's buffers (stride x stride pixels from (tileX0, tileY0)).
struct LaneSpan {
    int x0, x1, y0, y1, groupX0;
    int tileX0, tileY0, stride;
    bool fewGroups;  // see rasterizeLanes
    // The index in the tile's buffers of pixel (0, y): buffers start at the tile's corner.
    std::ptrdiff_t rowPixelOf(int y) const {
        return static_cast<std::ptrdiff_t>(y - tileY0) * stride - tileX0;
    }
};

// A triangle at most eight pixels wide, with eight or sixteen lanes: stamps four pixels wide and
// N / 4 rows tall (4x2 with eight lanes, 4x4 with sixteen), kColumns (one or two) side by side,
// since a dense mesh's triangles cover a few pixels over two to eight rows, a few lanes of each
// row's group. The stamps stay inside the tile's buffers: moved left at its right edge, and up,
// all of them, by the rows the last would reach below its bottom; the lanes outside the bounds,
// and those of a second stamp moved over the first, are masked off. Edge values in 32 bits
// (edgeSetup32): the stamps reach at most three pixels beyond the bounds, inside the margin of
// edgeValuesFit32Bits. shade and makeWrite as in rasterizeLanes.
template <int kColumns, int N, class Shade, class MakeWrite>
inline void drawStamps(const TriangleSetup& t, const LaneSpan& s, const Shade& shade,
                       const MakeWrite& makeWrite) {
    using IntN = typename simd::Lanes<N>::Int;
    using FloatN = typename simd::Lanes<N>::Float;
    constexpr int kStampRows = StampAccess<N>::kRows;
    const int x0 = s.x0, x1 = s.x1, y0 = s.y0, y1 = s.y1;
    const int stampedRows = (y1 - y0 + kStampRows - 1) / kStampRows * kStampRows;
    const int stampY = std::min(y0, s.tileY0 + s.stride - stampedRows);
    const IntN lane = simd::laneIndices<IntN>(std::make_integer_sequence<int, N>{});
    const IntN columnOfLane = lane & 3, rowOfLane = lane >> 2;
    int stampX[kColumns];
    IntN inColumns[kColumns];
    for (int c = 0; c < kColumns; ++c) {
        stampX[c] = std::min(x0 + 4 * c, s.tileX0 + s.stride - 4);
        const IntN column = IntN{} + stampX[c] + columnOfLane;
        inColumns[c] = (column > x0 + 4 * c - 1) & (column < x1);
    }
    // The edges' values spread over the first stamp's columns and rows.
    const EdgeSetup32 edges = edgeSetup32(t, stampX[0], stampY);
    IntN e[3], below[3], stampStep[3], nextColumns[3];
    forEachEdge([&](auto k) {
        constexpr int i = decltype(k)::value;
        const IntN stepX = laneOf<N, i>(edges.stepX);
        e[i] = laneOf<N, i>(edges.start) + columnOfLane * stepX +
               rowOfLane * laneOf<N, i>(edges.stepY);
        stampStep[i] = laneOf<N, i>(edges.stepY * kStampRows);
        below[i] = laneOf<N, i>(edges.below);
        if constexpr (kColumns == 2) nextColumns[i] = stepX * (stampX[1] - stampX[0]);
    });
    const StampAccess<N> stampAccess(s.stride);
    const auto write = makeWrite(std::false_type{});
    for (int y = stampY; y < y1; y += kStampRows) {
        const IntN row = IntN{} + y + rowOfLane;
        const IntN inRows = (row > y0 - 1) & (row < y1);
        for (int c = 0; c < kColumns; ++c) {
            IntN ec[3] = {e[0], e[1], e[2]};
            if (c == 1)
                for (int k = 0; k < 3; ++k) ec[k] += nextColumns[k];
            const IntN covered = (ec[0] > below[0]) & (ec[1] > below[1]) & (ec[2] > below[2]) &
                                 inColumns[c] & inRows;
            if (s.fewGroups || laneBits<N>(covered) != 0) {
                const FloatN f[3] = {__builtin_convertvector(ec[0], FloatN),
                                     __builtin_convertvector(ec[1], FloatN),
                                     __builtin_convertvector(ec[2], FloatN)};
                shade(write, stampAccess, s.rowPixelOf(y) + stampX[c], covered, f);
            }
        }
        for (int k = 0; k < 3; ++k) e[k] += stampStep[k];
    }
    write.finish();
}

// A triangle whose edge values fit 32 bits (edgeSetup32) in rows of groups of N pixels, with no
// 64-bit value kept live: the edge values at the first group, spread over its lanes.
// shadeGroup as in rasterizeLanes.
template <int N, class ShadeGroup, class Write>
inline void drawRows32(const TriangleSetup& t, const LaneSpan& s, const ShadeGroup& shadeGroup,
                       const Write& write) {
    using IntN = typename simd::Lanes<N>::Int;
    using FloatN = typename simd::Lanes<N>::Float;
    const IntN lane = simd::laneIndices<IntN>(std::make_integer_sequence<int, N>{});
    const EdgeSetup32 edges = edgeSetup32(t, s.groupX0, s.y0);
    IntN row[3], groupStep[3], below[3], rowStep[3];
    forEachEdge([&](auto k) {
        constexpr int i = decltype(k)::value;
        row[i] = laneOf<N, i>(edges.start) + lane * laneOf<N, i>(edges.stepX);
        groupStep[i] = laneOf<N, i>(edges.stepX * N);
        below[i] = laneOf<N, i>(edges.below);
        rowStep[i] = laneOf<N, i>(edges.stepY);
    });
    for (int y = s.y0; y < s.y1; ++y) {
        const std::ptrdiff_t rowPixel = s.rowPixelOf(y);
        IntN e[3] = {row[0], row[1], row[2]};
        for (int x = s.groupX0; x < s.x1; x += N) {
            IntN covered = (e[0] > below[0]) & (e[1] > below[1]) & (e[2] > below[2]);
            if (s.fewGroups || laneBits<N>(covered) != 0) {
                const FloatN f[3] = {__builtin_convertvector(e[0], FloatN),
                                     __builtin_convertvector(e[1], FloatN),
                                     __builtin_convertvector(e[2], FloatN)};
                shadeGroup(write, rowPixel, x, covered, f);
            }
            for (int k = 0; k < 3; ++k) e[k] += groupStep[k];
        }
        for (int k = 0; k < 3; ++k) row[k] += rowStep[k];
    }
    write.finish();
}

// A large triangle in rows of groups of N pixels: exact edge values in 64 bits, stepped in
// doubles. shadeGroup as in rasterizeLanes.
template <int N, class ShadeGroup, class Write>
inline void drawRowsExact(const TriangleSetup& t, const LaneSpan& s, const ShadeGroup& shadeGroup,
                          const Write& write) {
    using IntN = typename simd::Lanes<N>::Int;
    using FloatN = typename simd::Lanes<N>::Float;
    const int x0 = s.x0, x1 = s.x1, y0 = s.y0, y1 = s.y1, groupX0 = s.groupX0;
    std::int64_t rowStart[3];
    edgeValuesAt(t, groupX0, y0, rowStart);
    std::int64_t stepX[3], stepY[3], threshold[3];
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        stepX[k] = edgeStepX(t, k);
        stepY[k] = edgeStepY(t, k);
        // e + bias >= 0 with bias 0 or -1: e >= threshold.
        threshold[k] = -detail::fillRuleBias(t.x[b] - t.x[a], t.y[b] - t.y[a]);
    }
    // Skip it in one test where the pixels of this tile all lie outside one of its edges (half
    // of a big quad's tiles for each of its two triangles). An edge function is affine, so its
    // largest value over the rectangle is at a corner.
    for (int k = 0; k < 3; ++k) {
        const std::int64_t left = rowStart[k] + (x0 - groupX0) * stepX[k];
        const std::int64_t right = rowStart[k] + (x1 - 1 - groupX0) * stepX[k];
        const std::int64_t rows = (y1 - 1 - y0) * stepY[k];
        if (std::max({left, right, left + rows, right + rows}) < threshold[k]) return;
    }
    EdgeDoubles<N> row[3];
    double groupStep[3];
    FloatN limitF[3];
    for (int k = 0; k < 3; ++k) {
        row[k] =
            EdgeDoubles<N>::ramp(static_cast<double>(rowStart[k]), static_cast<double>(stepX[k]));
        groupStep[k] = static_cast<double>(N * stepX[k]);
        limitF[k] = simd::splat<FloatN>(static_cast<float>(threshold[k]));
    }
    for (int y = y0; y < y1; ++y) {
        const std::ptrdiff_t rowPixel = s.rowPixelOf(y);
        EdgeDoubles<N> e[3] = {row[0], row[1], row[2]};
        for (int x = groupX0; x < x1; x += N) {
            // Rounding to float keeps an integer's order against 0 and 1 (the thresholds), so
            // the edge test can be made on the floats the depth needs anyway.
            const FloatN f[3] = {e[0].toFloat(), e[1].toFloat(), e[2].toFloat()};
            IntN covered = (f[0] >= limitF[0]) & (f[1] >= limitF[1]) & (f[2] >= limitF[2]);
            if (laneBits<N>(covered) != 0) shadeGroup(write, rowPixel, x, covered, f);
            for (int k = 0; k < 3; ++k) e[k] += groupStep[k];
        }
        for (int k = 0; k < 3; ++k) row[k] += static_cast<double>(stepY[k]);
    }
    write.finish();
}

// Rasterizes t within clipRect (inside the target's tile): for each covered pixel whose depth
// is less than the stored one, stores the depth and has a write store what else the pixel gets.
// makeWrite(std::bool_constant<kCopied>) makes that write (kCopied: see VertexValues), called as
// write(access, pixel, pass, passBits, b0, b1, b2) with where the group's lanes lie, the index of
// its first pixel in the tile's buffers, which lanes passed as a mask and as bits, and their
// screen barycentrics, then write.finish(). Returns how many pixels passed, as
// rasterizeTriangle does. The depth test of a group is shade, here; the way the edge values are
// stepped is drawStamps, drawRows32 or drawRowsExact.
template <int N, class Target, class MakeWrite>
inline std::uint64_t rasterizeLanes(const TriangleSetup& t, const PixelRect& clipRect,
                                    const Target& target, const MakeWrite& makeWrite) {
    using FloatN = typename simd::Lanes<N>::Float;
    using IntN = typename simd::Lanes<N>::Int;
    const int x0 = std::max(t.bounds.x0, clipRect.x0), x1 = std::min(t.bounds.x1, clipRect.x1);
    const int y0 = std::max(t.bounds.y0, clipRect.y0), y1 = std::min(t.bounds.y1, clipRect.y1);
    if (x0 >= x1 || y0 >= y1) return 0;

    const int groupX0 = target.x0 + ((x0 - target.x0) & ~(N - 1));
    const bool fits32Bits = edgeValuesFit32Bits(t);
    // The target in locals, as the writes keep theirs (see VertexValues).
    float* const depth = target.depth;
    const FloatN invArea = simd::splat<FloatN>(t.invDoubleArea);
    const FloatN z0 = simd::splat<FloatN>(t.z[0]), z1 = simd::splat<FloatN>(t.z[1]),
                 z2 = simd::splat<FloatN>(t.z[2]);
    const IntN lane = simd::laneIndices<IntN>(std::make_integer_sequence<int, N>{});
    std::uint64_t passed = 0;

    // A triangle of a few groups of pixels (a dense mesh's) writes each of them without testing
    // whether any of its pixels passed: those tests are hard to predict. Counted in the groups
    // it is drawn in: stamps for one at most eight pixels wide (N / 4 rows a group), else rows;
    // counted in rows for stamps as well, a triangle five to eight rows tall would take the
    // tests, and mispredict them.
    const bool stamped = N >= 8 && fits32Bits && y1 - y0 >= 2 && x1 - x0 <= 8;
    const int groupRows = stamped ? (y1 - y0 + N / 4 - 1) / (N / 4) : y1 - y0;
    const int groupColumns = stamped ? (x1 - x0 <= 4 ? 1 : 2) : (x1 - groupX0 + N - 1) / N;
    const bool fewGroups = groupRows * groupColumns <= 4;
    const LaneSpan span{x0, x1, y0, y1, groupX0, target.x0, target.y0, target.stride, fewGroups};
    // The depth test of one group of N pixels from pixel (the group's first), given which are
    // covered (inside the edges and the clipped bounds) and their edge values as floats.
    auto shade = [&](const auto& write, const auto& access, std::ptrdiff_t pixel, IntN covered,
                     const FloatN f[3]) {
        FloatN b0 = f[0] * invArea, b1 = f[1] * invArea, b2 = f[2] * invArea;
        FloatN z = b0 * z0 + b1 * z1 + b2 * z2;
        const FloatN stored = access.load(depth + pixel);
        IntN pass = covered & (z < stored);
        const int passBits = laneBits<N>(pass);
        if (passBits == 0 && !fewGroups) return;
        // (Blended and stored whole, not a masked store: the next triangle's load of the same
        // pixels is then forwarded from the store.)
        access.store(depth + pixel, pass ? z : stored);
        write(access, pixel, pass, passBits, b0, b1, b2);
        passed += static_cast<std::uint64_t>(__builtin_popcount(passBits));
    };
    // shade for the group of a row from column x, its lanes outside the bounds masked off.
    const RowAccess<N> rowAccess;
    auto shadeGroup = [&](const auto& write, std::ptrdiff_t rowPixel, int x, IntN covered,
                          const FloatN f[3]) {
        const IntN column = IntN{} + x + lane;
        covered &= (column > x0 - 1) & (column < x1);
        shade(write, rowAccess, rowPixel + x, covered, f);
    };

    if constexpr (N >= 8)
        if (stamped) {
            if (x1 - x0 <= 4)
                drawStamps<1, N>(t, span, shade, makeWrite);
            else
                drawStamps<2, N>(t, span, shade, makeWrite);
            return passed;
        }
    const auto write = makeWrite(std::true_type{});
    if (fits32Bits)
        drawRows32<N>(t, span, shadeGroup, write);
    else
        drawRowsExact<N>(t, span, shadeGroup, write);
    return passed;
}

template <int N>
inline std::uint64_t rasterizeColourLanes(const TriangleSetup& t, const PixelRect& clipRect,
                                          const TileColourTarget& target,
                                          const TriangleColours& colours) {
    return rasterizeLanes<N>(t, clipRect, target, [&](auto copied) {
        return ColourWrite<N, decltype(copied)::value>(t, target, colours);
    });
}

template <int N, int K, int kNegatedFrom>
inline std::uint64_t rasterizeVaryingsLanes(const TriangleSetup& t, const PixelRect& clipRect,
                                            const TileStreamTarget<K>& target,
                                            const TriangleVaryings& varyings) {
    return rasterizeLanes<N>(t, clipRect, target, [&](auto copied) {
        return VaryingsWrite<N, K, kNegatedFrom, decltype(copied)::value>(t, target, varyings);
    });
}

}  // namespace shadelab::detail
