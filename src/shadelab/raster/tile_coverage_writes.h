// What the tile kernels store for the pixels that pass the depth test, for N = 4, 8 or 16
// lanes: a colour (ColourWrite: flat and Gouraud) or the interpolated varyings appended to a
// stream (VaryingsWrite: Phong, any count K). Included only by tile_coverage_kernel.h.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_lanes.h"

namespace shadelab::detail {

// interpolationWeights lane by lane, for one triangle: the weights w of its input vertices from
// screen barycentrics b (set-up vertex order), divided by w and renormalised in perspective mode.
template <class FloatN>
struct LaneWeights {
    bool perspective, swapped;
    FloatN invW[3];

    LaneWeights(const TriangleSetup& t, WeightMode mode)
        : perspective(mode == WeightMode::Perspective),
          swapped(t.source[1] == 2),
          invW{simd::splat<FloatN>(t.invW[0]), simd::splat<FloatN>(t.invW[1]),
               simd::splat<FloatN>(t.invW[2])} {}
    void operator()(FloatN b0, FloatN b1, FloatN b2, FloatN (&w)[3]) const {
        if (perspective) {
            b0 *= invW[0];
            b1 *= invW[1];
            b2 *= invW[2];
            const FloatN invSum = 1.0f / (b0 + b1 + b2);
            b0 *= invSum;
            b1 *= invSum;
            b2 *= invSum;
        }
        w[0] = b0;
        w[1] = swapped ? b2 : b1;
        w[2] = swapped ? b1 : b2;
    }
};

// The vertex values a write interpolates. kCopied: copied in, for triangles of many groups: the
// vector stores (memcpy) may alias anything the caller holds, which would have every group reload
// it, and the copy lets the compiler broadcast each value once, before the loop. Otherwise read
// where they are, for the stamps of small triangles: one or two groups, for which broadcasting
// and keeping every value first cost more than the groups themselves.
template <bool kCopied, int K>
struct VertexValues;
template <int K>
struct VertexValues<true, K> {
    float value[3][K];
    VertexValues(const float* a, const float* b, const float* c) {
        const float* source[3] = {a, b, c};
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < K; ++k) value[i][k] = source[i][k];
    }
    float operator()(int i, int k) const { return value[i][k]; }
};
template <int K>
struct VertexValues<false, K> {
    const float* source[3];
    VertexValues(const float* a, const float* b, const float* c) : source{a, b, c} {}
    float operator()(int i, int k) const { return source[i][k]; }
};

// What the colour kernel stores for the pixels that pass: the triangle's colour there, as
// interpolationWeights and a weighted sum in input vertex order give it (as the reference
// pipeline sums varyings), or its one constant colour.
template <int N, bool kCopied = true>
struct ColourWrite {
    using FloatN = typename simd::Lanes<N>::Float;
    using IntN = typename simd::Lanes<N>::Int;
    float* plane[3];
    bool constant;
    VertexValues<kCopied, 3> vertex;  // the constant colour as vertex 0's
    LaneWeights<FloatN> weights;

    ColourWrite(const TriangleSetup& t, const TileColourTarget& target, const TriangleColours& c)
        : plane{target.colour[0], target.colour[1], target.colour[2]},
          constant(c.constant),
          vertex(c.constant ? c.constantColour : c.vertex[0],
                 c.constant ? c.constantColour : c.vertex[1],
                 c.constant ? c.constantColour : c.vertex[2]),
          weights(t, c.mode) {}
    void finish() const {}
    template <class Access>
    void operator()(const Access& access, std::ptrdiff_t pixel, IntN pass, int passBits, FloatN b0,
                    FloatN b1, FloatN b2) const {
        FloatN c[3];
        if (constant) {
            for (int k = 0; k < 3; ++k) c[k] = simd::splat<FloatN>(vertex(0, k));
        } else {
            FloatN w[3];
            weights(b0, b1, b2, w);
            for (int k = 0; k < 3; ++k)
                c[k] = w[0] * vertex(0, k) + w[1] * vertex(1, k) + w[2] * vertex(2, k);
        }
        // The kernel never reads the colour planes: with sixteen lanes the passing lanes are
        // stored alone, saving a load and a blend. (AVX2's masked stores are slow on AMD's CPUs,
        // and SSE2 has none.)
        for (int k = 0; k < 3; ++k) {
            if constexpr (N == 16) {
                access.storePassed(plane[k] + pixel, c[k], passBits);
            } else {
                const FloatN old = access.load(plane[k] + pixel);
                access.store(plane[k] + pixel, pass ? c[k] : old);
            }
        }
    }
};

// For each N-bit mask, the lanes whose bit is set, in order, then zeros: the shuffle that packs
// the lanes that passed to the front of a vector (AVX2 has no compress instruction).
template <int N>
struct PackingShuffles {
    std::int32_t lanes[1 << N][N];
    constexpr PackingShuffles() : lanes{} {
        for (int mask = 0; mask < (1 << N); ++mask)
            for (int lane = 0, next = 0; lane < N; ++lane)
                if (mask & (1 << lane)) lanes[mask][next++] = lane;
    }
};

// What the varyings kernel stores for the pixels that pass: appends each one's index in the tile
// and its K varyings (the weights of interpolationWeights, summed in input vertex order as the
// reference pipeline does; those from kNegatedFrom on negated where the triangle asks) to the
// stream, group by group.
template <int N, int K, int kNegatedFrom, bool kCopied = true>
struct VaryingsWrite {
    using FloatN = typename simd::Lanes<N>::Float;
    using IntN = typename simd::Lanes<N>::Int;
    // Sixteen lanes pack with AVX-512's compress (a table of shuffles would take 4 MB).
    static constexpr PackingShuffles<(N <= 8 ? N : 1)> kPacking{};
    // The stream in locals, as ColourWrite's planes; count is written back by finish().
    float* plane[K];
    std::uint32_t* pixelOut;
    PixelStream<K>* stream;
    mutable std::uint32_t count;
    bool negate;
    VertexValues<kCopied, K> vertex;
    LaneWeights<FloatN> weights;

    VaryingsWrite(const TriangleSetup& t, const TileStreamTarget<K>& target,
                  const TriangleVaryings& v)
        : pixelOut(target.stream->pixel),
          stream(target.stream),
          count(target.stream->count),
          negate(v.negate),
          vertex(v.vertex[0], v.vertex[1], v.vertex[2]),
          weights(t, v.mode) {
        for (int k = 0; k < K; ++k) plane[k] = target.stream->varyings[k];
    }
    template <class Access>
    void operator()(const Access& access, std::ptrdiff_t pixel, IntN, int passBits, FloatN b0,
                    FloatN b1, FloatN b2) const {
        FloatN w[3];
        weights(b0, b1, b2, w);
        // The lanes that passed, moved to the front.
        IntN pack{};
        if constexpr (N <= 8) __builtin_memcpy(&pack, kPacking.lanes[passBits], sizeof pack);
        auto packed = [&](auto v) {
            if constexpr (N <= 8) {
                return simd::permuteLanes(v, pack);
#if SHADELAB_X86_INTRINSICS
            } else if constexpr (std::is_same_v<decltype(v), FloatN>) {
                return reinterpret_cast<FloatN>(
                    _mm512_maskz_compress_ps(static_cast<__mmask16>(passBits), v));
            } else {
                return reinterpret_cast<IntN>(_mm512_maskz_compress_epi32(
                    static_cast<__mmask16>(passBits), reinterpret_cast<__m512i>(v)));
#endif
            }
        };
        for (int k = 0; k < K; ++k) {
            FloatN value = w[0] * vertex(0, k) + w[1] * vertex(1, k) + w[2] * vertex(2, k);
            if (k >= kNegatedFrom && negate) value = -value;
            value = packed(value);
            __builtin_memcpy(plane[k] + count, &value, sizeof value);
        }
        const IntN pixels = packed(IntN{} + static_cast<std::int32_t>(pixel) + access.offsets);
        __builtin_memcpy(pixelOut + count, &pixels, sizeof pixels);
        count += static_cast<std::uint32_t>(__builtin_popcount(passBits));
    }
    void finish() const { stream->count = count; }
};

}  // namespace shadelab::detail
