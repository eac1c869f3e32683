// The arithmetic the illumination model is written in, for one lane (float) or 4, 8 or 16 lanes
// (the vector types of core/simd.h; the compiler splits a vector wider than the unit into halves).
// The model is one template instantiated for both, so the scalar reference and the SIMD fast path
// perform the very same IEEE operations in the same order and produce the same bits. Only +, -, *,
// /, sqrt, comparisons, selects, integer conversions and bit casts are used: each is exactly
// rounded (or exact) in scalar and vector form alike.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/simd.h"

namespace shadelab::lanes {

// The lane types and broadcasts of core/simd.h, by their names in the model's arithmetic.
using simd::Float16;
using simd::Float4;
using simd::Float8;
using simd::Int16;
using simd::Int4;
using simd::Int8;
using simd::IntOf;
using simd::MaskOf;
using simd::splat;

inline float select(bool m, float a, float b) { return m ? a : b; }
inline Float4 select(Int4 m, Float4 a, Float4 b) { return m ? a : b; }
inline Int4 select(Int4 m, Int4 a, Int4 b) { return m ? a : b; }
inline Float8 select(Int8 m, Float8 a, Float8 b) { return m ? a : b; }
inline std::int32_t select(bool m, std::int32_t a, std::int32_t b) { return m ? a : b; }
inline Int8 select(Int8 m, Int8 a, Int8 b) { return m ? a : b; }
inline Float16 select(Int16 m, Float16 a, Float16 b) { return m ? a : b; }
inline Int16 select(Int16 m, Int16 a, Int16 b) { return m ? a : b; }

inline bool both(bool a, bool b) { return a && b; }
inline Int4 both(Int4 a, Int4 b) { return a & b; }
inline Int8 both(Int8 a, Int8 b) { return a & b; }
inline Int16 both(Int16 a, Int16 b) { return a & b; }

template <class F>
inline F maxOf(F a, F b) {
    return select(a > b, a, b);
}
template <class F>
inline F minOf(F a, F b) {
    return select(a < b, a, b);
}

// The vector square root instruction: correctly rounded like the scalar one, so the lanes agree
// with std::sqrt bit for bit (a per-lane std::sqrt would also test each lane for errno's sake).
inline float squareRoot(float a) { return std::sqrt(a); }
// The square root of a vector as its two halves, for a vector wider than one instruction takes.
template <class Half, class Whole, class HalfRoot>
inline Whole squareRootByHalves(Whole a, HalfRoot halfRoot) {
    Half low, high;
    std::memcpy(&low, &a, sizeof low);
    std::memcpy(&high, reinterpret_cast<const char*>(&a) + sizeof low, sizeof high);
    low = halfRoot(low);
    high = halfRoot(high);
    Whole r;
    std::memcpy(&r, &low, sizeof low);
    std::memcpy(reinterpret_cast<char*>(&r) + sizeof low, &high, sizeof high);
    return r;
}

inline Float4 squareRoot(Float4 a) {
#if defined(__wasm_simd128__)
    return reinterpret_cast<Float4>(wasm_f32x4_sqrt(reinterpret_cast<v128_t>(a)));
#else
    return __builtin_ia32_sqrtps(a);
#endif
}
inline Float8 squareRoot(Float8 a) {
#if defined(__AVX__)
    return __builtin_ia32_sqrtps256(a);
#else
    return squareRootByHalves<Float4>(a, [](Float4 h) { return squareRoot(h); });
#endif
}
inline Float16 squareRoot(Float16 a) {
    return squareRootByHalves<Float8>(a, [](Float8 h) { return squareRoot(h); });
}

inline std::int32_t bitsOf(float a) { return bitCast<std::int32_t>(a); }
inline Int4 bitsOf(Float4 a) { return bitCast<Int4>(a); }
inline Int8 bitsOf(Float8 a) { return bitCast<Int8>(a); }
inline Int16 bitsOf(Float16 a) { return bitCast<Int16>(a); }
inline float floatFromBits(std::int32_t a) { return bitCast<float>(a); }
inline Float4 floatFromBits(Int4 a) { return bitCast<Float4>(a); }
inline Float8 floatFromBits(Int8 a) { return bitCast<Float8>(a); }
inline Float16 floatFromBits(Int16 a) { return bitCast<Float16>(a); }
inline std::int32_t truncateToInt(float a) { return static_cast<std::int32_t>(a); }
inline Int4 truncateToInt(Float4 a) { return __builtin_convertvector(a, Int4); }
inline Int8 truncateToInt(Float8 a) { return __builtin_convertvector(a, Int8); }
inline Int16 truncateToInt(Float16 a) { return __builtin_convertvector(a, Int16); }
inline float toFloat(std::int32_t a) { return static_cast<float>(a); }
inline Float4 toFloat(Int4 a) { return __builtin_convertvector(a, Float4); }
inline Float8 toFloat(Int8 a) { return __builtin_convertvector(a, Float8); }
inline Float16 toFloat(Int16 a) { return __builtin_convertvector(a, Float16); }

// x^n for x >= 0 and n >= 0, as exp2(n log2 x) with polynomials accurate to a few parts in
// 10^7 (std::pow differs between libm builds; this is the same everywhere). 0^0 = 1, as pow.
template <class F>
inline F powNonNegative(F x, F n) {
    using I = IntOf<F>;
    const F kMinNormal = splat<F>(1.17549435e-38f);
    // log2 x = e + log2 m with m in [sqrt(1/2), sqrt(2)), by the series of atanh.
    I bits = bitsOf(x);
    I exponent = ((bits >> 23) & 0xff) - 127;
    F m = floatFromBits((bits & 0x007fffff) | 0x3f800000);
    auto big = m > splat<F>(1.41421356f);
    m = select(big, m * splat<F>(0.5f), m);
    exponent = select(big, exponent + 1, exponent);
    F t = (m - splat<F>(1.0f)) / (m + splat<F>(1.0f));
    F t2 = t * t;
    F series = splat<F>(2.0f / 9.0f);
    series = series * t2 + splat<F>(2.0f / 7.0f);
    series = series * t2 + splat<F>(2.0f / 5.0f);
    series = series * t2 + splat<F>(2.0f / 3.0f);
    series = series * t2 + splat<F>(2.0f);
    F log2x = toFloat(exponent) + t * series * splat<F>(1.44269504f);  // 1 / ln 2

    // exp2 y = 2^k * 2^f with k = round(y), f in [-1/2, 1/2], by its Taylor series.
    F y = n * log2x;
    y = minOf(maxOf(y, splat<F>(-126.0f)), splat<F>(126.0f));
    F half = select(y >= splat<F>(0.0f), splat<F>(0.5f), splat<F>(-0.5f));
    I k = truncateToInt(y + half);
    F f = (y - toFloat(k)) * splat<F>(0.693147181f);  // ln 2
    F p = splat<F>(1.0f / 5040.0f);
    p = p * f + splat<F>(1.0f / 720.0f);
    p = p * f + splat<F>(1.0f / 120.0f);
    p = p * f + splat<F>(1.0f / 24.0f);
    p = p * f + splat<F>(1.0f / 6.0f);
    p = p * f + splat<F>(0.5f);
    p = p * f + splat<F>(1.0f);
    p = p * f + splat<F>(1.0f);
    F result = p * floatFromBits((k + 127) << 23);

    // x below the normal range counts as 0 (its power is below float precision anyway).
    F zeroPower = select(n > splat<F>(0.0f), splat<F>(0.0f), splat<F>(1.0f));
    return select(x < kMinNormal, zeroPower, result);
}

// x^n for x >= 0 and a whole n in [0, kMaxSquaringExponent], by repeated squaring: at most
// 2 log2 n + 1 multiplications (five for the default shininess 32) instead of powNonNegative's
// two polynomials and a division, and closer to the true power. The bits of n drive a scalar loop,
// so every lane (and the scalar path) performs the same multiplications in the same order.
constexpr float kMaxSquaringExponent = 4096.0f;

inline bool isSquaringExponent(float n) {
    return n >= 0.0f && n <= kMaxSquaringExponent && n == static_cast<float>(static_cast<int>(n));
}

// The squaring loop for a whole n. (Always inlined, as the helpers below: a vector-returning helper
// that GCC declines to inline is a -Wpsabi error in the SSE2 kernel, which the pragma above
// cannot silence.)
template <class F>
__attribute__((always_inline)) inline F powBySquaring(F x, unsigned n) {
    F result = splat<F>(1.0f);
    bool first = true;  // result is still 1: take the factor itself, with no multiplication
    F power = x;
    for (auto bits = n; bits != 0; bits >>= 1) {
        if (bits & 1u) {
            result = first ? power : result * power;
            first = false;
        }
        if (bits > 1u) power = power * power;
    }
    return result;
}

// body(power) with power(x) = x^n for a whole n in [0, kMaxSquaringExponent]: for the usual
// shininesses with n known to the compiler, which unrolls the loop into just its
// multiplications (no tests and shifts per light and per group of lanes); the same
// multiplications in the same order either way.
// A caller that takes many powers with one n chooses once, outside its loops.
template <class F, class Body>
__attribute__((always_inline)) inline decltype(auto) withWholeExponent(unsigned n, Body&& body) {
    switch (n) {
#define SHADELAB_FIXED_EXPONENT(k) \
    case k:                        \
        return body([](F x) { return powBySquaring(x, k##u); });
        SHADELAB_FIXED_EXPONENT(1)
        SHADELAB_FIXED_EXPONENT(2)
        SHADELAB_FIXED_EXPONENT(4)
        SHADELAB_FIXED_EXPONENT(5)
        SHADELAB_FIXED_EXPONENT(8)
        SHADELAB_FIXED_EXPONENT(10)
        SHADELAB_FIXED_EXPONENT(16)
        SHADELAB_FIXED_EXPONENT(20)
        SHADELAB_FIXED_EXPONENT(32)
        SHADELAB_FIXED_EXPONENT(50)
        SHADELAB_FIXED_EXPONENT(64)
        SHADELAB_FIXED_EXPONENT(100)
        SHADELAB_FIXED_EXPONENT(128)
#undef SHADELAB_FIXED_EXPONENT
        default:
            break;
    }
    return body([n](F x) { return powBySquaring(x, n); });
}

// x^n for a whole n in [0, kMaxSquaringExponent].
template <class F>
__attribute__((always_inline)) inline F powOfWholeExponent(F x, unsigned n) {
    return withWholeExponent<F>(n, [x](auto power) { return power(x); });
}

// x^n for x >= 0 and n >= 0: by squaring for a whole n (the usual shininess), else exp2(n log2 x).
template <class F>
__attribute__((always_inline)) inline F powOfExponent(F x, float n) {
    if (!isSquaringExponent(n)) return powNonNegative(x, splat<F>(n));
    return powOfWholeExponent(x, static_cast<unsigned>(n));
}

}  // namespace shadelab::lanes
