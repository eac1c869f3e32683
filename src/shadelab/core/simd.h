// The one SIMD vocabulary of the kernels: GCC vector types of 4, 8 and 16 lanes (one register of
// SSE2, AVX2 and AVX-512), their integer and mask types, and broadcasts. The illumination model
// (shading/lanes.h), the tile coverage (raster/tile_lanes.h) and the vertex stage
// (render/vertex_lanes_kernel.h) are written in these. Arithmetic on them is IEEE per lane, as
// on float, so a kernel written over a lane type gives the scalar path's bits.
#pragma once

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include <cstdint>
#include <type_traits>
#include <utility>

// The vector functions are inline and never cross a translation unit boundary by value, so the
// note that their ABI depends on -mavx does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

// The x86 intrinsics of every instruction set are declared on x86 (by GCC's and clang's headers,
// whatever the -m flags), so the kernel bodies' AVX-512 branches compile in every kernel file
// there; Emscripten's headers have none of AVX-512, and its build leaves those branches out.
#if defined(__x86_64__) || defined(__i386__)
#define SHADELAB_X86_INTRINSICS 1
#else
#define SHADELAB_X86_INTRINSICS 0
#endif

namespace shadelab::simd {

typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));
typedef float Float8 __attribute__((vector_size(32)));
typedef std::int32_t Int8 __attribute__((vector_size(32)));
typedef float Float16 __attribute__((vector_size(64)));
typedef std::int32_t Int16 __attribute__((vector_size(64)));
typedef double Double4 __attribute__((vector_size(32)));

// The vector types of N lanes (a vector_size that depends on a template argument is ignored).
template <int N>
struct Lanes;
template <>
struct Lanes<4> {
    using Float = Float4;
    using Int = Int4;
};
template <>
struct Lanes<8> {
    using Float = Float8;
    using Int = Int8;
};
template <>
struct Lanes<16> {
    using Float = Float16;
    using Int = Int16;
};

// The integer and comparison-mask types of a lane type (float for one lane).
template <class F>
struct Traits;
template <>
struct Traits<float> {
    using Int = std::int32_t;
    using Mask = bool;
};
template <>
struct Traits<Float4> {
    using Int = Int4;
    using Mask = Int4;
};
template <>
struct Traits<Float8> {
    using Int = Int8;
    using Mask = Int8;
};
template <>
struct Traits<Float16> {
    using Int = Int16;
    using Mask = Int16;
};
template <class F>
using IntOf = typename Traits<F>::Int;
template <class F>
using MaskOf = typename Traits<F>::Mask;

// v in every lane, exactly as the scalar path has it: a broadcast (F{} + v would be an addition
// the compiler must keep, and it turns -0 into +0).
#if defined(__clang__)
template <class F, int... I>
inline F splatLanes(float v, std::integer_sequence<int, I...>) {
    return __builtin_shufflevector(F{v}, F{v}, (I & 0)...);
}
#endif
template <class F>
inline F splat(float v) {
    if constexpr (std::is_same_v<F, float>) {
        return v;
    } else {
#if defined(__clang__)
        // (clang has no __builtin_shuffle; its constant shuffle is the same broadcast.)
        return splatLanes<F>(v, std::make_integer_sequence<int, sizeof(F) / sizeof(float)>{});
#else
        return __builtin_shuffle(F{v}, IntOf<F>{});
#endif
    }
}

// The lanes of v in the order index gives, result[i] = v[index[i]] (every index a lane of v):
// a variable shuffle. GCC's __builtin_shuffle; with clang, WebAssembly's byte swizzle of each
// lane's four bytes for four lanes, else lane by lane.
template <class V, class I>
inline V permuteLanes(V v, I index) {
#if !defined(__clang__)
    return __builtin_shuffle(v, index);
#else
#if defined(__wasm_simd128__)
    if constexpr (sizeof(V) == 16) {
        // Lane k's bytes are 4k .. 4k + 3; an index below 4 keeps each byte's sum below 16.
        const I bytes = index * 0x04040404 + 0x03020100;
        return reinterpret_cast<V>(
            wasm_i8x16_swizzle(reinterpret_cast<v128_t>(v), reinterpret_cast<v128_t>(bytes)));
    }
#endif
    V result;
    for (int i = 0; i < static_cast<int>(sizeof(V) / sizeof(v[0])); ++i) result[i] = v[index[i]];
    return result;
#endif
}

// {0, 1, ..., N - 1} as a vector V: a constant.
template <class V, int... I>
constexpr V laneIndices(std::integer_sequence<int, I...>) {
    return V{static_cast<decltype(V{}[0])>(I)...};
}

}  // namespace shadelab::simd
