// Coverage and depth of one triangle within one tile, several pixels at a time, for the tiled
// pipeline, which shades each pixel as it passes the depth test, as the reference rasterizer
// does: a pixel whose colour is known then (flat, Gouraud) gets it in the tile's colour planes,
// any other (Phong) is appended with its interpolated varyings to a stream that is lit in
// batches. Bit for bit what
// rasterizeTriangle does pixel by pixel: the same exact edge values, the same fill
// rule, the same float barycentrics and depth, the same depth test; only the arithmetic is laid out
// in vectors (GCC vector extensions): four lanes with SSE2, the baseline of every x86-64, eight
// with AVX2 or sixteen with AVX-512, chosen at run time (tile_coverage_kernel.h, compiled once per
// instruction set).
//
// Edge values are integers. A triangle whose vertices span little (most of a dense mesh's) keeps
// every edge value of its bounding box within 32 bits, and steps them in 32-bit lanes; larger
// ones step them in doubles, which hold them exactly (they stay under 2^49 within the guard
// band). Either converts to the same float as the 64-bit integer would.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "shadelab/core/kernels.h"
#include "shadelab/core/simd.h"
#include "shadelab/raster/rasterizer.h"

namespace shadelab {

// A tile's depth and colour buffers (one float plane per channel), row-major with the given
// stride, for the stride x stride pixels from (x0, y0): a kernel may read and write back
// (unchanged) pixels of the tile outside clipRect, never outside the tile.
struct TileColourTarget {
    float* depth;
    float* colour[3];
    int x0, y0, stride;  // stride a multiple of 8
};

// The colour a triangle gives the pixels it wins: constantColour (flat shading) or, when constant
// is false, the colours of its input vertices interpolated with interpolationWeights in mode and
// summed in input vertex order, w0 c0 + w1 c1 + w2 c2 (Gouraud): the same bits as the reference
// rasterizer's weights and the reference pipeline's sum of varyings.
struct TriangleColours {
    bool constant = false;
    float constantColour[3] = {0, 0, 0};
    const float* vertex[3] = {nullptr, nullptr, nullptr};  // three floats each, input order
    WeightMode mode = WeightMode::Perspective;
};

// Where the varyings kernel appends the pixels that pass: each one's index in the tile
// (y - y0) * stride + (x - x0) and its K varyings, one plane each, triangle after triangle (a
// triangle's own pixels, each once, in an order of the kernel's). Whole vectors are stored, so
// the planes need room for count + the pixels of clipRect + 16 entries.
template <int K>
struct PixelStream {
    std::uint32_t* pixel;
    float* varyings[K];
    std::uint32_t count = 0;
};

template <int K>
struct TileStreamTarget {
    float* depth;        // stride x stride pixels, as TileColourTarget's
    int x0, y0, stride;  // stride a multiple of 8
    PixelStream<K>* stream;
};

// The varyings a triangle interpolates: its input vertices' K each, with weights in mode;
// negate: those from the kernel's kNegatedFrom on are negated (Phong's normal, for a back face
// lit on both sides).
struct TriangleVaryings {
    const float* vertex[3] = {nullptr, nullptr, nullptr};
    WeightMode mode = WeightMode::Perspective;
    bool negate = false;
};

// Whether every edge value t can reach within its bounding box, widened by sixteen pixels each
// way for the lanes a group of pixels computes beyond it (a row group of sixteen lanes starts up
// to fifteen pixels left of the box), fits 32 bits: |e| <= 2 spanX spanY.
inline bool edgeValuesFit32Bits(const TriangleSetup& t) {
    // In vector lanes, with no branch: GCC compiled the scalar three-way min and max to
    // branches on the vertices' order, which a mesh's triangles mispredict.
    static_assert(offsetof(TriangleSetup, x) + 16 <= sizeof(TriangleSetup) &&
                  offsetof(TriangleSetup, y) + 16 <= sizeof(TriangleSetup));
    auto span = [&](std::size_t offset) {
        simd::Int4 v;
        __builtin_memcpy(&v, reinterpret_cast<const char*>(&t) + offset, sizeof v);
        v = __builtin_shufflevector(v, v, 0, 1, 2, 0);  // the three coordinates, the first again
        const simd::Int4 b = __builtin_shufflevector(v, v, 1, 2, 0, 1),
                         c = __builtin_shufflevector(v, v, 2, 0, 1, 2);
        auto maxOf = [](simd::Int4 p, simd::Int4 q) { return p > q ? p : q; };
        auto minOf = [](simd::Int4 p, simd::Int4 q) { return p < q ? p : q; };
        const simd::Int4 spans = maxOf(maxOf(v, b), c) - minOf(minOf(v, b), c);
        return std::int64_t{spans[0]};  // under 2^24: the coordinates stay below 2^23
    };
    const std::int64_t spanX = span(offsetof(TriangleSetup, x)),
                       spanY = span(offsetof(TriangleSetup, y));
    constexpr std::int64_t kMargin = 16 * kSubpixelScale;
    return (spanX + kMargin) * (spanY + kMargin) < (std::int64_t{1} << 29);
}

// The kernels (their types in core/kernels.h). TileColourFn: rasterizes t within clipRect
// (inside the target's tile): for each covered pixel whose depth is less than the stored one,
// stores the depth and the colour that colours gives it. Returns how many pixels passed, as
// rasterizeTriangle does. TileVaryingsFn<K, kNegatedFrom>: the same, appending the pixels that
// pass and their K interpolated varyings to target.stream, those from kNegatedFrom on negated
// where the triangle asks (a compile-time kNegatedFrom keeps the test out of the inner loop).

// The varyings layouts the varyings kernels are built for (tile_coverage_{sse2,avx2,avx512}.cpp
// instantiate them): those of the shaders whose pixel stage is LitInStream (Phong's: six, the
// last three a normal; and the coloured Phong's: nine, position, colour, normal).
template <int K, int kNegatedFrom>
constexpr bool kStreamKernelBuilt = (K == 6 && kNegatedFrom == 3) || (K == 9 && kNegatedFrom == 6);

// The name of the coverage kernels' instruction set (kernels.coverageIsa).
const char* tileCoverageIsa();

// The kernels for this CPU, from the kernel table. (Built with SHADELAB_FLOOR_NO_PIXEL_WORK, for
// bench/floor.sh only, they draw nothing: what a frame costs without its pixels.)
inline std::uint64_t rasterizeColourInTile(const TriangleSetup& t, const PixelRect& clipRect,
                                           const TileColourTarget& target,
                                           const TriangleColours& colours) {
#ifdef SHADELAB_FLOOR_NO_PIXEL_WORK
    (void)t, (void)clipRect, (void)target, (void)colours;
    return 0;
#else
    return kernels.tileColour(t, clipRect, target, colours);
#endif
}

template <int K, int kNegatedFrom>
inline std::uint64_t rasterizeVaryingsInTile(const TriangleSetup& t, const PixelRect& clipRect,
                                             const TileStreamTarget<K>& target,
                                             const TriangleVaryings& varyings) {
#ifdef SHADELAB_FLOOR_NO_PIXEL_WORK
    (void)t, (void)clipRect, (void)target, (void)varyings;
    return 0;
#else
    static_assert(kStreamKernelBuilt<K, kNegatedFrom>, "a layout the kernel table has");
    if constexpr (K == 9)
        return kernels.tileVaryingsPositionColourNormal(t, clipRect, target, varyings);
    else
        return kernels.tileVaryingsPositionNormal(t, clipRect, target, varyings);
#endif
}

namespace detail {
std::uint64_t rasterizeColourInTileSse2(const TriangleSetup&, const PixelRect&,
                                        const TileColourTarget&, const TriangleColours&);
std::uint64_t rasterizeColourInTileAvx2(const TriangleSetup&, const PixelRect&,
                                        const TileColourTarget&, const TriangleColours&);
std::uint64_t rasterizeColourInTileAvx512(const TriangleSetup&, const PixelRect&,
                                          const TileColourTarget&, const TriangleColours&);
template <int K, int kNegatedFrom>
std::uint64_t rasterizeVaryingsInTileSse2(const TriangleSetup&, const PixelRect&,
                                          const TileStreamTarget<K>&, const TriangleVaryings&);
template <int K, int kNegatedFrom>
std::uint64_t rasterizeVaryingsInTileAvx2(const TriangleSetup&, const PixelRect&,
                                          const TileStreamTarget<K>&, const TriangleVaryings&);
template <int K, int kNegatedFrom>
std::uint64_t rasterizeVaryingsInTileAvx512(const TriangleSetup&, const PixelRect&,
                                            const TileStreamTarget<K>&, const TriangleVaryings&);
}  // namespace detail

}  // namespace shadelab
