// The body of the tile encoder (tile_encode.h), included by one source file per instruction set,
// each compiled with its own flags; everything it calls is inlined into the entry point there
// (flatten), as for the coverage kernels (tile_coverage_kernel.h).
#pragma once

#include <emmintrin.h>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <cstring>

#include "shadelab/core/colour.h"
#include "shadelab/raster/tile_encode.h"

namespace shadelab::detail {

// quantize() of four lanes: !(v > 0) -> 0 (NaN too, as maxps returns its second operand for a
// NaN), min(v, 1), then v * 255 + 0.5 truncated.
inline __m128i quantizeLanes(__m128 v) {
    v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    v = _mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f));
#if defined(__wasm_simd128__)
    // Emscripten's _mm_cvttps_epi32 goes lane by lane, for the x86 result out of range; v is in
    // [0.5, 255.5] here, where the saturating conversion gives the same.
    return wasm_i32x4_trunc_sat_f32x4(v);
#else
    return _mm_cvttps_epi32(v);
#endif
}
#if defined(__AVX2__)
inline __m256i quantizeLanes(__m256 v) {
    v = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    return _mm256_cvttps_epi32(
        _mm256_add_ps(_mm256_mul_ps(v, _mm256_set1_ps(255.0f)), _mm256_set1_ps(0.5f)));
}
#endif

// One row of the tile: in groups of eight (AVX2) or four, then one by one.
inline void encodeRowLinear8(const TilePlanes& p, int row, int width, std::uint32_t background,
                             std::uint8_t* out) {
    const float* depth = p.depth + row;
    const float* const colour[3] = {p.colour[0] + row, p.colour[1] + row, p.colour[2] + row};
    int x = 0;
#if defined(__AVX2__)
    {
        // The words' three low bytes packed within each 128-bit half (12 bytes of 16), stored as
        // two overlapping 16-byte stores: the next group's overwrites the spare four.
        const __m256i pack =
            _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5,
                             6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
        const __m256i backgroundWords = _mm256_set1_epi32(static_cast<int>(background));
        const __m256 one = _mm256_set1_ps(1.0f);
        for (; x + 8 <= width; x += 8) {
            const __m256 drawn = _mm256_cmp_ps(_mm256_loadu_ps(depth + x), one, _CMP_LT_OQ);
            __m256i words = backgroundWords;
            if (_mm256_movemask_ps(drawn) != 0) {
                const __m256i r = quantizeLanes(_mm256_loadu_ps(colour[0] + x));
                const __m256i g = quantizeLanes(_mm256_loadu_ps(colour[1] + x));
                const __m256i b = quantizeLanes(_mm256_loadu_ps(colour[2] + x));
                const __m256i rgb = _mm256_or_si256(
                    r, _mm256_or_si256(_mm256_slli_epi32(g, 8), _mm256_slli_epi32(b, 16)));
                words = _mm256_blendv_epi8(backgroundWords, rgb, _mm256_castps_si256(drawn));
            }
            const __m256i bytes = _mm256_shuffle_epi8(words, pack);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 3 * x),
                             _mm256_castsi256_si128(bytes));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 3 * x + 12),
                             _mm256_extracti128_si256(bytes, 1));
        }
    }
#endif
    {
        // Four at a time, each packed word stored as 4 bytes 3 bytes apart, overwriting the
        // spare byte of the one before.
        const __m128i backgroundWords = _mm_set1_epi32(static_cast<int>(background));
        const __m128 one = _mm_set1_ps(1.0f);
        for (; x + 4 <= width; x += 4) {
            const __m128 drawn = _mm_cmplt_ps(_mm_loadu_ps(depth + x), one);
            __m128i words = backgroundWords;
            if (_mm_movemask_ps(drawn) != 0) {
                const __m128i r = quantizeLanes(_mm_loadu_ps(colour[0] + x));
                const __m128i g = quantizeLanes(_mm_loadu_ps(colour[1] + x));
                const __m128i b = quantizeLanes(_mm_loadu_ps(colour[2] + x));
                const __m128i rgb =
                    _mm_or_si128(r, _mm_or_si128(_mm_slli_epi32(g, 8), _mm_slli_epi32(b, 16)));
                const __m128i mask = _mm_castps_si128(drawn);
                words = _mm_or_si128(_mm_and_si128(mask, rgb), _mm_andnot_si128(mask, words));
            }
            alignas(16) std::uint32_t word[4];
            _mm_store_si128(reinterpret_cast<__m128i*>(word), words);
            for (int l = 0; l < 4; ++l) std::memcpy(out + 3 * (x + l), &word[l], 4);
        }
    }
    for (; x < width; ++x) {
        std::uint8_t* pixel = out + 3 * x;
        if (depth[x] < 1.0f) {
            for (int c = 0; c < 3; ++c) pixel[c] = quantize(colour[c][x]);
        } else {
            for (int c = 0; c < 3; ++c) pixel[c] = static_cast<std::uint8_t>(background >> (8 * c));
        }
    }
}

inline void encodeTileLinear8(const TilePlanes& planes, int width, int height,
                              std::uint32_t background, std::uint8_t* bytes, int bytesStride) {
    for (int y = 0; y < height; ++y)
        encodeRowLinear8(planes, y * planes.stride, width, background, bytes + y * bytesStride);
}

}  // namespace shadelab::detail
