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

#pragma GCC diagnostic ignored "-Wpsabi"

namespace shadelab::detail {

// The vector types of N lanes (a vector_size that depends on a template argument is ignored).
template <int N>
struct CoverageVectors;
template <>
struct CoverageVectors<4> {
    typedef float Float __attribute__((vector_size(16)));
    typedef std::int32_t Int __attribute__((vector_size(16)));
};
template <>
struct CoverageVectors<8> {
    typedef float Float __attribute__((vector_size(32)));
    typedef std::int32_t Int __attribute__((vector_size(32)));
};
template <>
struct CoverageVectors<16> {
    typedef float Float __attribute__((vector_size(64)));
    typedef std::int32_t Int __attribute__((vector_size(64)));
};

// N exact edge values in doubles, for large triangles, in vectors of four: GCC splits an
// eight-double vector through the stack on AVX2, which made the large-triangle loop slower with
// eight lanes than with four.
typedef double Double4 __attribute__((vector_size(32)));
typedef float Float4 __attribute__((vector_size(16)));

template <int N>
struct EdgeDoubles {
    static constexpr int kQuarters = N / 4;
    Double4 part[kQuarters];

    // {start, start + step, ..., start + (N - 1) step}: exact, integers under 2^53.
    static EdgeDoubles ramp(double start, double step) {
        EdgeDoubles r;
        for (int q = 0; q < kQuarters; ++q)
            r.part[q] = start + (Double4{0, 1, 2, 3} + 4.0 * q) * step;
        return r;
    }
    void operator+=(double step) {
        for (Double4& p : part) p += step;
    }
    // Rounded to floats, lane by lane.
    typename CoverageVectors<N>::Float toFloat() const {
        if constexpr (N == 4) {
            return __builtin_convertvector(part[0], Float4);
        } else {
            using Float8 = CoverageVectors<8>::Float;
            auto eight = [&](int q) {
                const Float4 low = __builtin_convertvector(part[q], Float4),
                             high = __builtin_convertvector(part[q + 1], Float4);
                return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7);
            };
            if constexpr (N == 8) {
                return eight(0);
            } else {
                const Float8 low = eight(0), high = eight(2);
                return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
                                               13, 14, 15);
            }
        }
    }
};

// {0, 1, ..., N - 1}: a constant. A triangle's ramps of edge values are start + lanes * step, one
// vector multiply each (element by element they took eight scalar inserts, and element-wise
// stores followed by a vector load stall on store forwarding).
template <class V, int... I>
constexpr V laneIndices(std::integer_sequence<int, I...>) {
    return V{static_cast<decltype(V{}[0])>(I)...};
}

// Where a group's lanes lie in the tile's buffers, from its first pixel: N pixels of one row
// (RowAccess), or four pixels of each of N / 4 rows (StampAccess, eight or sixteen lanes), for
// triangles at most eight pixels wide, which would leave most of a row's lanes idle.
template <int N>
struct RowAccess {
    using FloatN = typename CoverageVectors<N>::Float;
    using IntN = typename CoverageVectors<N>::Int;
    IntN offsets;  // of each lane's pixel from the first
    RowAccess() : offsets(laneIndices<IntN>(std::make_integer_sequence<int, N>{})) {}
    FloatN load(const float* p) const {
        FloatN v;
        __builtin_memcpy(&v, p, sizeof v);
        return v;
    }
    void store(float* p, FloatN v) const { __builtin_memcpy(p, &v, sizeof v); }
    // Stores the lanes whose bit is set in passBits, with sixteen lanes only (a masked store).
    void storePassed(float* p, FloatN v, int passBits) const {
        if constexpr (N == 16)
            _mm512_mask_storeu_ps(p, static_cast<__mmask16>(passBits), reinterpret_cast<__m512>(v));
    }
};

template <int N>
struct StampAccess {
    static constexpr int kRows = N / 4;
    using FloatN = typename CoverageVectors<N>::Float;
    using IntN = typename CoverageVectors<N>::Int;
    std::ptrdiff_t stride;
    IntN offsets;
    explicit StampAccess(int rowStride) : stride(rowStride) {
        const IntN lane = laneIndices<IntN>(std::make_integer_sequence<int, N>{});
        offsets = (lane & 3) + (lane >> 2) * rowStride;
    }
    FloatN load(const float* p) const {
        Float4 row[kRows];
        for (int r = 0; r < kRows; ++r) __builtin_memcpy(&row[r], p + r * stride, sizeof row[r]);
        const auto top = __builtin_shufflevector(row[0], row[1], 0, 1, 2, 3, 4, 5, 6, 7);
        if constexpr (kRows == 2) {
            return top;
        } else {
            const auto bottom = __builtin_shufflevector(row[2], row[3], 0, 1, 2, 3, 4, 5, 6, 7);
            return __builtin_shufflevector(top, bottom, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
                                           13, 14, 15);
        }
    }
    void store(float* p, FloatN v) const {
        [&]<int... R>(std::integer_sequence<int, R...>) {
            (storeRow(p + R * stride,
                      __builtin_shufflevector(v, v, 4 * R, 4 * R + 1, 4 * R + 2, 4 * R + 3)),
             ...);
        }
        (std::make_integer_sequence<int, kRows>{});
    }

    // Stores the lanes whose bit is set in passBits, with sixteen lanes only: each row's four
    // with a masked store, where store() and a blend with load() took four loads, a blend, and
    // shuffles both ways.
    void storePassed(float* p, FloatN v, int passBits) const {
        if constexpr (N == 16) {
            [&]<int... R>(std::integer_sequence<int, R...>) {
                (_mm_mask_storeu_ps(p + R * stride,
                                    static_cast<__mmask8>((passBits >> (4 * R)) & 15),
                                    reinterpret_cast<__m128>(__builtin_shufflevector(
                                        v, v, 4 * R, 4 * R + 1, 4 * R + 2, 4 * R + 3))),
                 ...);
            }
            (std::make_integer_sequence<int, kRows>{});
        }
    }

private:
    static void storeRow(float* p, Float4 row) { __builtin_memcpy(p, &row, sizeof row); }
};

// v in every lane: a broadcast (FloatN{} + v is an addition the compiler must keep, as it turns
// -0 into +0).
template <class FloatN>
inline FloatN splatFloat(float v) {
    using IntN = decltype(FloatN{} < FloatN{});
    return __builtin_shuffle(FloatN{v}, IntN{});
}

// interpolationWeights lane by lane, for one triangle: the weights w of its input vertices from
// screen barycentrics b (set-up vertex order), divided by w and renormalised in perspective mode.
template <class FloatN>
struct LaneWeights {
    bool perspective, swapped;
    FloatN invW[3];

    LaneWeights(const TriangleSetup& t, WeightMode mode)
        : perspective(mode == WeightMode::Perspective),
          swapped(t.source[1] == 2),
          invW{splatFloat<FloatN>(t.invW[0]), splatFloat<FloatN>(t.invW[1]),
               splatFloat<FloatN>(t.invW[2])} {}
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
    using FloatN = typename CoverageVectors<N>::Float;
    using IntN = typename CoverageVectors<N>::Int;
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
            for (int k = 0; k < 3; ++k) c[k] = splatFloat<FloatN>(vertex(0, k));
        } else {
            FloatN w[3];
            weights(b0, b1, b2, w);
            for (int k = 0; k < 3; ++k)
                c[k] = w[0] * vertex(0, k) + w[1] * vertex(1, k) + w[2] * vertex(2, k);
        }
        // The kernel never reads the colour planes: with sixteen lanes the passing lanes are
        // stored alone (bunny Gouraud frames 2-2.6% faster). (AVX2's masked stores are slow on
        // AMD's CPUs, and SSE2 has none.)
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

// What the Phong kernel stores for the pixels that pass: appends each one's index in the tile
// and its six varyings (the weights of interpolationWeights, summed in input vertex order as the
// reference pipeline does; the normal negated for a back face lit on both
// sides, as PhongShader::pixel does) to the stream, group by group.
template <int N, bool kCopied = true>
struct VaryingsWrite {
    using FloatN = typename CoverageVectors<N>::Float;
    using IntN = typename CoverageVectors<N>::Int;
    static constexpr int K = PixelStream::kVaryings;
    // Sixteen lanes pack with AVX-512's compress (a table of shuffles would take 4 MB).
    static constexpr PackingShuffles<(N <= 8 ? N : 1)> kPacking{};
    // The stream in locals, as ColourWrite's planes; count is written back by finish().
    float* plane[K];
    std::uint32_t* pixelOut;
    PixelStream* stream;
    mutable std::uint32_t count;
    bool negateNormal;
    VertexValues<kCopied, K> vertex;
    LaneWeights<FloatN> weights;

    VaryingsWrite(const TriangleSetup& t, const TileStreamTarget& target, const TriangleVaryings& v)
        : pixelOut(target.stream->pixel),
          stream(target.stream),
          count(target.stream->count),
          negateNormal(v.negateNormal),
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
                return __builtin_shuffle(v, pack);
            } else if constexpr (std::is_same_v<decltype(v), FloatN>) {
                return reinterpret_cast<FloatN>(
                    _mm512_maskz_compress_ps(static_cast<__mmask16>(passBits), v));
            } else {
                return reinterpret_cast<IntN>(_mm512_maskz_compress_epi32(
                    static_cast<__mmask16>(passBits), reinterpret_cast<__m512i>(v)));
            }
        };
        for (int k = 0; k < K; ++k) {
            FloatN value = w[0] * vertex(0, k) + w[1] * vertex(1, k) + w[2] * vertex(2, k);
            if (k >= 3 && negateNormal) value = -value;
            value = packed(value);
            __builtin_memcpy(plane[k] + count, &value, sizeof value);
        }
        const IntN pixels = packed(IntN{} + static_cast<std::int32_t>(pixel) + access.offsets);
        __builtin_memcpy(pixelOut + count, &pixels, sizeof pixels);
        count += static_cast<std::uint32_t>(__builtin_popcount(passBits));
    }
    void finish() const { stream->count = count; }
};

using Int4 = CoverageVectors<4>::Int;

// The three edges' set-up in 32 bits, side by side in the lanes of one vector (edge k in lane k;
// its vertices a = k + 1 and b = k + 2, mod 3), at the centre of pixel (x, y): edgeValuesAt's
// values there (whose products stay under 2^29 near a triangle that edgeValuesFit32Bits admits),
// edgeStepX, edgeStepY, and the limit each value must exceed: e + fillRuleBias >= 0 is
// e > -bias - 1, a greater-than being one instruction where AVX2 has no integer
// greater-or-equal. fillRuleBias is 0 where dy < 0, or dy == 0 and dx > 0, else -1, so that limit
// is the test's mask (-1 or 0).
struct EdgeSetup32 {
    Int4 start, stepX, stepY, below;
};

inline EdgeSetup32 edgeSetup32(const TriangleSetup& t, int x, int y) {
    constexpr auto kScale = static_cast<std::int32_t>(kSubpixelScale);
    const std::int32_t px = x * kScale + kScale / 2, py = y * kScale + kScale / 2;
    // Sixteen bytes from each array, then lane 3 cleared: copying twelve into a vector went
    // through the stack, two narrow stores read back by one wide load, which stalls store
    // forwarding for every triangle (a tenth of a dense mesh's frame). The fourth int lies
    // inside the set-up: y[0] after x, the area after y.
    static_assert(offsetof(TriangleSetup, x) + 16 <= sizeof(TriangleSetup) &&
                  offsetof(TriangleSetup, y) + 16 <= sizeof(TriangleSetup));
    const char* setupBytes = reinterpret_cast<const char*>(&t);
    Int4 vx, vy;
    __builtin_memcpy(&vx, setupBytes + offsetof(TriangleSetup, x), sizeof vx);
    __builtin_memcpy(&vy, setupBytes + offsetof(TriangleSetup, y), sizeof vy);
    vx = __builtin_shufflevector(vx, Int4{}, 0, 1, 2, 4);
    vy = __builtin_shufflevector(vy, Int4{}, 0, 1, 2, 4);
    const Int4 ax = __builtin_shufflevector(vx, vx, 1, 2, 0, 3),
               bx = __builtin_shufflevector(vx, vx, 2, 0, 1, 3),
               ay = __builtin_shufflevector(vy, vy, 1, 2, 0, 3),
               by = __builtin_shufflevector(vy, vy, 2, 0, 1, 3);
    const Int4 dx = bx - ax, dy = by - ay;
    return {dx * (py - ay) - dy * (px - ax), -(dy * kScale), dx * kScale,
            (dy < 0) | ((dy == 0) & (dx > 0))};
}

// Lane K of a four-lane vector in all N lanes (a permute, not a trip through a general
// register).
template <int N, int K>
inline typename CoverageVectors<N>::Int laneOf(Int4 v) {
    if constexpr (N == 16)
        // (GCC builds the sixteen-lane shuffle through the stack: a store and a load that stall.)
        return reinterpret_cast<typename CoverageVectors<N>::Int>(_mm512_maskz_broadcastd_epi32(
            0xffff, reinterpret_cast<__m128i>(__builtin_shufflevector(v, v, K, K, K, K))));
    else if constexpr (N == 8)
        return __builtin_shufflevector(v, v, K, K, K, K, K, K, K, K);
    else
        return __builtin_shufflevector(v, v, K, K, K, K);
}

// f(std::integral_constant<int, k>{}) for the edges k = 0, 1, 2.
template <class F>
inline void forEachEdge(F&& f) {
    f(std::integral_constant<int, 0>{});
    f(std::integral_constant<int, 1>{});
    f(std::integral_constant<int, 2>{});
}

// Rasterizes t within clipRect (inside the target's tile): for each covered pixel whose depth
// is less than the stored one, stores the depth and has a write store what else the pixel gets.
// makeWrite(std::bool_constant<kCopied>) makes that write (kCopied: see VertexValues), called as
// write(access, pixel, pass, passBits, b0, b1, b2) with where the group's lanes lie, the index of
// its first pixel in the tile's buffers, which lanes passed as a mask and as bits, and their
// screen barycentrics, then write.finish(). Returns how many pixels passed, as
// rasterizeTriangle does.
template <int N, class Target, class MakeWrite>
inline std::uint64_t rasterizeLanes(const TriangleSetup& t, const PixelRect& clipRect,
                                    const Target& target, const MakeWrite& makeWrite) {
    using FloatN = typename CoverageVectors<N>::Float;
    using IntN = typename CoverageVectors<N>::Int;
    const int x0 = std::max(t.bounds.x0, clipRect.x0), x1 = std::min(t.bounds.x1, clipRect.x1);
    const int y0 = std::max(t.bounds.y0, clipRect.y0), y1 = std::min(t.bounds.y1, clipRect.y1);
    if (x0 >= x1 || y0 >= y1) return 0;

    // Groups of N pixels aligned to the tile's columns, so that no group leaves its row.
    const int groupX0 = target.x0 + ((x0 - target.x0) & ~(N - 1));
    const bool fits32Bits = edgeValuesFit32Bits(t);
    // The target in locals, as the writes keep theirs (see VertexValues).
    float* const depth = target.depth;
    const int tileX0 = target.x0, tileY0 = target.y0, stride = target.stride;
    const FloatN invArea = splatFloat<FloatN>(t.invDoubleArea);
    const FloatN z0 = splatFloat<FloatN>(t.z[0]), z1 = splatFloat<FloatN>(t.z[1]),
                 z2 = splatFloat<FloatN>(t.z[2]);
    const auto lanes = std::make_integer_sequence<int, N>{};
    const IntN lane = laneIndices<IntN>(lanes);
    std::uint64_t passed = 0;
    // One bit per lane (movmskps): a horizontal test in one instruction.
    auto laneBits = [](IntN mask) {
        if constexpr (N == 16)
            return static_cast<int>(_mm512_movepi32_mask(reinterpret_cast<__m512i>(mask)));
        else if constexpr (N == 8)
            return __builtin_ia32_movmskps256(reinterpret_cast<FloatN>(mask));
        else
            return __builtin_ia32_movmskps(reinterpret_cast<FloatN>(mask));
    };

    // The depth test of one group of N pixels at x, given which are inside the edges and
    // their edge values as floats.
    // A triangle of a few groups of pixels (a dense mesh's) writes each of them without testing
    // whether any of its pixels passed: those tests are hard to predict. Counted in the groups
    // it is drawn in: stamps (below) for one at most eight pixels wide, N / 4 rows a group, else
    // rows. (Counted in rows for stamps as well, a bunny's triangle five to eight rows tall took
    // the tests with sixteen lanes, and mispredicted them.)
    const bool stamped = N >= 8 && fits32Bits && y1 - y0 >= 2 && x1 - x0 <= 8;
    const int groupRows = stamped ? (y1 - y0 + N / 4 - 1) / (N / 4) : y1 - y0;
    const int groupColumns = stamped ? (x1 - x0 <= 4 ? 1 : 2) : (x1 - groupX0 + N - 1) / N;
    const bool fewGroups = groupRows * groupColumns <= 4;
    // (covered: inside the edges and the clipped bounds; pixel: the group's first.)
    auto shade = [&](const auto& write, const auto& access, std::ptrdiff_t pixel, IntN covered,
                     const FloatN f[3]) {
        FloatN b0 = f[0] * invArea, b1 = f[1] * invArea, b2 = f[2] * invArea;
        FloatN z = b0 * z0 + b1 * z1 + b2 * z2;
        const FloatN stored = access.load(depth + pixel);
        IntN pass = covered & (z < stored);
        const int passBits = laneBits(pass);
        if (passBits == 0 && !fewGroups) return;
        // (Blended and stored whole, not a masked store: the next triangle's load of the same
        // pixels is then forwarded from the store.)
        access.store(depth + pixel, pass ? z : stored);
        write(access, pixel, pass, passBits, b0, b1, b2);
        passed += static_cast<std::uint64_t>(__builtin_popcount(passBits));
    };
    const RowAccess<N> rowAccess;
    auto shadeGroup = [&](const auto& write, std::ptrdiff_t rowPixel, int x, IntN covered,
                          const FloatN f[3]) {
        const IntN column = IntN{} + x + lane;
        covered &= (column > x0 - 1) & (column < x1);
        shade(write, rowAccess, rowPixel + x, covered, f);
    };
    // The index in the tile's buffers of pixel (0, y): buffers start at the tile's corner.
    auto rowPixelOf = [&](int y) {
        return static_cast<std::ptrdiff_t>(y - tileY0) * stride - tileX0;
    };

    if constexpr (N >= 8) {
        // At most eight pixels wide: stamps four pixels wide and N / 4 rows tall (4x2 with eight
        // lanes, 4x4 with sixteen), one or two side by side (a dense mesh's triangles cover a
        // few pixels over two to eight rows, a few lanes of each row's group). The stamps stay
        // inside the tile's buffers (stride x stride pixels): moved left at its right edge, and
        // up, all of them, by the rows the last would reach below its bottom; the lanes outside
        // the bounds, and those of a second stamp moved over the first, are masked off. Edge
        // values in 32 bits (edgeSetup32): the stamps reach at most three pixels beyond the
        // bounds, inside the margin of edgeValuesFit32Bits.
        auto stamps = [&](auto columnsTag) {
            constexpr int kColumns = decltype(columnsTag)::value;
            constexpr int kStampRows = StampAccess<N>::kRows;
            const int stampedRows = (y1 - y0 + kStampRows - 1) / kStampRows * kStampRows;
            const int stampY = std::min(y0, tileY0 + stride - stampedRows);
            const IntN columnOfLane = lane & 3, rowOfLane = lane >> 2;
            int stampX[kColumns];
            IntN inColumns[kColumns];
            for (int c = 0; c < kColumns; ++c) {
                stampX[c] = std::min(x0 + 4 * c, tileX0 + stride - 4);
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
            const StampAccess<N> stampAccess(stride);
            const auto write = makeWrite(std::false_type{});
            for (int y = stampY; y < y1; y += kStampRows) {
                const IntN row = IntN{} + y + rowOfLane;
                const IntN inRows = (row > y0 - 1) & (row < y1);
                for (int c = 0; c < kColumns; ++c) {
                    IntN ec[3] = {e[0], e[1], e[2]};
                    if (c == 1)
                        for (int k = 0; k < 3; ++k) ec[k] += nextColumns[k];
                    const IntN covered = (ec[0] > below[0]) & (ec[1] > below[1]) &
                                         (ec[2] > below[2]) & inColumns[c] & inRows;
                    if (fewGroups || laneBits(covered) != 0) {
                        const FloatN f[3] = {__builtin_convertvector(ec[0], FloatN),
                                             __builtin_convertvector(ec[1], FloatN),
                                             __builtin_convertvector(ec[2], FloatN)};
                        shade(write, stampAccess, rowPixelOf(y) + stampX[c], covered, f);
                    }
                }
                for (int k = 0; k < 3; ++k) e[k] += stampStep[k];
            }
            write.finish();
            return passed;
        };
        if (stamped) {
            if (x1 - x0 <= 4) return stamps(std::integral_constant<int, 1>{});
            return stamps(std::integral_constant<int, 2>{});
        }
    }
    const auto write = makeWrite(std::true_type{});
    if (fits32Bits) {
        // Everything in 32 bits (edgeSetup32), with no 64-bit value kept live: the edge values
        // at the first group, spread over its lanes.
        const EdgeSetup32 edges = edgeSetup32(t, groupX0, y0);
        IntN row[3], groupStep[3], below[3], rowStep[3];
        forEachEdge([&](auto k) {
            constexpr int i = decltype(k)::value;
            row[i] = laneOf<N, i>(edges.start) + lane * laneOf<N, i>(edges.stepX);
            groupStep[i] = laneOf<N, i>(edges.stepX * N);
            below[i] = laneOf<N, i>(edges.below);
            rowStep[i] = laneOf<N, i>(edges.stepY);
        });
        for (int y = y0; y < y1; ++y) {
            const std::ptrdiff_t rowPixel = rowPixelOf(y);
            IntN e[3] = {row[0], row[1], row[2]};
            for (int x = groupX0; x < x1; x += N) {
                IntN covered = (e[0] > below[0]) & (e[1] > below[1]) & (e[2] > below[2]);
                if (fewGroups || laneBits(covered) != 0) {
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
        return passed;
    }

    // A large triangle: exact edge values in 64 bits, stepped in doubles.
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
        if (std::max({left, right, left + rows, right + rows}) < threshold[k]) return 0;
    }
    EdgeDoubles<N> row[3];
    double groupStep[3];
    FloatN limitF[3];
    for (int k = 0; k < 3; ++k) {
        row[k] =
            EdgeDoubles<N>::ramp(static_cast<double>(rowStart[k]), static_cast<double>(stepX[k]));
        groupStep[k] = static_cast<double>(N * stepX[k]);
        limitF[k] = splatFloat<FloatN>(static_cast<float>(threshold[k]));
    }
    for (int y = y0; y < y1; ++y) {
        const std::ptrdiff_t rowPixel = rowPixelOf(y);
        EdgeDoubles<N> e[3] = {row[0], row[1], row[2]};
        for (int x = groupX0; x < x1; x += N) {
            // Rounding to float keeps an integer's order against 0 and 1 (the thresholds), so
            // the edge test can be made on the floats the depth needs anyway.
            const FloatN f[3] = {e[0].toFloat(), e[1].toFloat(), e[2].toFloat()};
            IntN covered = (f[0] >= limitF[0]) & (f[1] >= limitF[1]) & (f[2] >= limitF[2]);
            if (laneBits(covered) != 0) shadeGroup(write, rowPixel, x, covered, f);
            for (int k = 0; k < 3; ++k) e[k] += groupStep[k];
        }
        for (int k = 0; k < 3; ++k) row[k] += static_cast<double>(stepY[k]);
    }
    write.finish();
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

template <int N>
inline std::uint64_t rasterizeVaryingsLanes(const TriangleSetup& t, const PixelRect& clipRect,
                                            const TileStreamTarget& target,
                                            const TriangleVaryings& varyings) {
    return rasterizeLanes<N>(t, clipRect, target, [&](auto copied) {
        return VaryingsWrite<N, decltype(copied)::value>(t, target, varyings);
    });
}

}  // namespace shadelab::detail
