// The tile kernels' vocabulary for N = 4, 8 or 16 lanes: vector types, broadcasts, where a
// group's lanes lie in a tile's buffers, and the edge values of a triangle in lanes. Included
// only by the kernel bodies (tile_coverage_kernel.h), which inline all of it into each entry
// point built for its instruction set.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "shadelab/core/simd.h"
#include "shadelab/raster/tile_coverage.h"

namespace shadelab::detail {

// N exact edge values in doubles, for large triangles, in vectors of four: GCC splits an
// eight-double vector through the stack on AVX2.
template <int N>
struct EdgeDoubles {
    static constexpr int kQuarters = N / 4;
    simd::Double4 part[kQuarters];

    // {start, start + step, ..., start + (N - 1) step}: exact, integers under 2^53.
    static EdgeDoubles ramp(double start, double step) {
        EdgeDoubles r;
        for (int q = 0; q < kQuarters; ++q)
            r.part[q] = start + (simd::Double4{0, 1, 2, 3} + 4.0 * q) * step;
        return r;
    }
    void operator+=(double step) {
        for (simd::Double4& p : part) p += step;
    }
    // Rounded to floats, lane by lane.
    typename simd::Lanes<N>::Float toFloat() const {
        if constexpr (N == 4) {
            return __builtin_convertvector(part[0], simd::Float4);
        } else {
            auto eight = [&](int q) {
                const simd::Float4 low = __builtin_convertvector(part[q], simd::Float4),
                                   high = __builtin_convertvector(part[q + 1], simd::Float4);
                return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7);
            };
            if constexpr (N == 8) {
                return eight(0);
            } else {
                const simd::Float8 low = eight(0), high = eight(2);
                return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
                                               13, 14, 15);
            }
        }
    }
};

// Where a group's lanes lie in the tile's buffers, from its first pixel: N pixels of one row
// (RowAccess), or four pixels of each of N / 4 rows (StampAccess, eight or sixteen lanes), for
// triangles at most eight pixels wide, which would leave most of a row's lanes idle.
template <int N>
struct RowAccess {
    using FloatN = typename simd::Lanes<N>::Float;
    using IntN = typename simd::Lanes<N>::Int;
    IntN offsets;  // of each lane's pixel from the first
    RowAccess() : offsets(simd::laneIndices<IntN>(std::make_integer_sequence<int, N>{})) {}
    FloatN load(const float* p) const {
        FloatN v;
        __builtin_memcpy(&v, p, sizeof v);
        return v;
    }
    void store(float* p, FloatN v) const { __builtin_memcpy(p, &v, sizeof v); }
    // Stores the lanes whose bit is set in passBits, with sixteen lanes only (a masked store).
    void storePassed(float* p, FloatN v, int passBits) const {
#if SHADELAB_X86_INTRINSICS
        if constexpr (N == 16)
            _mm512_mask_storeu_ps(p, static_cast<__mmask16>(passBits), reinterpret_cast<__m512>(v));
#else
        (void)p, (void)v, (void)passBits;
#endif
    }
};

template <int N>
struct StampAccess {
    static constexpr int kRows = N / 4;
    using FloatN = typename simd::Lanes<N>::Float;
    using IntN = typename simd::Lanes<N>::Int;
    std::ptrdiff_t stride;
    IntN offsets;
    explicit StampAccess(int rowStride) : stride(rowStride) {
        const IntN lane = simd::laneIndices<IntN>(std::make_integer_sequence<int, N>{});
        offsets = (lane & 3) + (lane >> 2) * rowStride;
    }
    FloatN load(const float* p) const {
        simd::Float4 row[kRows];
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
    // with a masked store, where store() and a blend with load() take four loads, a blend, and
    // shuffles both ways.
    void storePassed(float* p, FloatN v, int passBits) const {
#if SHADELAB_X86_INTRINSICS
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
#else
        (void)p, (void)v, (void)passBits;
#endif
    }

private:
    static void storeRow(float* p, simd::Float4 row) { __builtin_memcpy(p, &row, sizeof row); }
};

// The three edges' set-up in 32 bits, side by side in the lanes of one vector (edge k in lane k;
// its vertices a = k + 1 and b = k + 2, mod 3), at the centre of pixel (x, y): edgeValuesAt's
// values there (whose products stay under 2^29 near a triangle that edgeValuesFit32Bits admits),
// edgeStepX, edgeStepY, and the limit each value must exceed: e + fillRuleBias >= 0 is
// e > -bias - 1, a greater-than being one instruction where AVX2 has no integer
// greater-or-equal. fillRuleBias is 0 where dy < 0, or dy == 0 and dx > 0, else -1, so that limit
// is the test's mask (-1 or 0).
struct EdgeSetup32 {
    simd::Int4 start, stepX, stepY, below;
};

inline EdgeSetup32 edgeSetup32(const TriangleSetup& t, int x, int y) {
    constexpr auto kScale = static_cast<std::int32_t>(kSubpixelScale);
    const std::int32_t px = x * kScale + kScale / 2, py = y * kScale + kScale / 2;
    // Sixteen bytes from each array, then lane 3 cleared: copying twelve into a vector goes
    // through the stack, two narrow stores read back by one wide load, which stalls store
    // forwarding for every triangle. The fourth int lies inside the set-up: y[0] after x, the
    // area after y.
    static_assert(offsetof(TriangleSetup, x) + 16 <= sizeof(TriangleSetup) &&
                  offsetof(TriangleSetup, y) + 16 <= sizeof(TriangleSetup));
    const char* setupBytes = reinterpret_cast<const char*>(&t);
    simd::Int4 vx, vy;
    __builtin_memcpy(&vx, setupBytes + offsetof(TriangleSetup, x), sizeof vx);
    __builtin_memcpy(&vy, setupBytes + offsetof(TriangleSetup, y), sizeof vy);
    vx = __builtin_shufflevector(vx, simd::Int4{}, 0, 1, 2, 4);
    vy = __builtin_shufflevector(vy, simd::Int4{}, 0, 1, 2, 4);
    const simd::Int4 ax = __builtin_shufflevector(vx, vx, 1, 2, 0, 3),
                     bx = __builtin_shufflevector(vx, vx, 2, 0, 1, 3),
                     ay = __builtin_shufflevector(vy, vy, 1, 2, 0, 3),
                     by = __builtin_shufflevector(vy, vy, 2, 0, 1, 3);
    const simd::Int4 dx = bx - ax, dy = by - ay;
    return {dx * (py - ay) - dy * (px - ax), -(dy * kScale), dx * kScale,
            (dy < 0) | ((dy == 0) & (dx > 0))};
}

// Lane K of a four-lane vector in all N lanes (a permute, not a trip through a general
// register).
template <int N, int K>
inline typename simd::Lanes<N>::Int laneOf(simd::Int4 v) {
#if SHADELAB_X86_INTRINSICS
    if constexpr (N == 16)
        // (GCC builds the sixteen-lane shuffle through the stack: a store and a load that stall.)
        return reinterpret_cast<typename simd::Lanes<N>::Int>(_mm512_maskz_broadcastd_epi32(
            0xffff, reinterpret_cast<__m128i>(__builtin_shufflevector(v, v, K, K, K, K))));
    else
#endif
        if constexpr (N == 8)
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

// One bit per lane (movmskps): a horizontal test in one instruction.
template <int N>
inline int laneBits(typename simd::Lanes<N>::Int mask) {
#if defined(__wasm_simd128__)
    static_assert(N == 4, "WebAssembly has four-lane vectors only");
    return wasm_i32x4_bitmask(reinterpret_cast<v128_t>(mask));
#else
    using FloatN = typename simd::Lanes<N>::Float;
#if SHADELAB_X86_INTRINSICS
    if constexpr (N == 16)
        return static_cast<int>(_mm512_movepi32_mask(reinterpret_cast<__m512i>(mask)));
    else
#endif
        if constexpr (N == 8)
        return __builtin_ia32_movmskps256(reinterpret_cast<FloatN>(mask));
    else
        return __builtin_ia32_movmskps(reinterpret_cast<FloatN>(mask));
#endif
}

}  // namespace shadelab::detail
