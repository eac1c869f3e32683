// The body of the vertex stage's lanes (vertex_lanes.h) for N = 4, 8 or 16 lanes, included by one
// source file per instruction set, each compiled with its own flags; everything it calls is
// inlined into the entry point there (flatten), so that no function built for AVX2 or AVX-512 can
// be picked by the linker for other callers (the build checks the objects' symbols).
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstring>
#include <utility>

#include "shadelab/render/vertex_lanes.h"
#include "shadelab/shading/illumination.h"

#pragma GCC diagnostic ignored "-Wpsabi"

namespace shadelab::detail {

// Rows [0, rows) of a with each element in every lane.
template <class F>
inline void splatRows(const Mat4& a, int rows, F (*out)[4]) {
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < 4; ++c) out[r][c] = lanes::splat<F>(a.at(r, c));
}

// Rows [0, rows) of a * (v, w), as operator*(Mat4, Vec4) computes them (transformPoint for
// w = 1, transformDirection for w = 0), a splatted by splatRows.
template <class F>
inline void transformRows(const F (*a)[4], const F (&v)[3], float w, F* out, int rows) {
    for (int r = 0; r < rows; ++r)
        out[r] = a[r][0] * v[0] + a[r][1] * v[1] + a[r][2] * v[2] + a[r][3] * w;
}

// What the lanes multiply by, splatted once per call: with scalars, every vector of vertices
// broadcast each matrix element and plane coefficient again, as the stores to the output could
// alias them.
template <int N>
struct LaneConstants {
    using F = typename simd::Lanes<N>::Float;
    F view[3][4], clip[4][4], normal[3][4], plane[kClipPlaneCount][4];

    explicit LaneConstants(const VertexLanesJob& job) {
        splatRows(job.viewFromObject, 3, view);
        splatRows(job.normalFromObject, 3, normal);
        splatRows(job.clipFromView, 4, clip);
        for (int q = 0; q < kClipPlaneCount; ++q) {
            const Vec4& pl = job.planes.planes[q];
            plane[q][0] = lanes::splat<F>(pl.x);
            plane[q][1] = lanes::splat<F>(pl.y);
            plane[q][2] = lanes::splat<F>(pl.z);
            plane[q][3] = lanes::splat<F>(pl.w);
        }
    }
};

// Four lanes (the quarter h of a wider vector, or the whole of a four-lane one) as SSE
// registers, for the transposes that store them vertex by vertex.
template <class V>
inline __m128 quarter(V v, int h) {
    if constexpr (sizeof(V) == 16) {
        return reinterpret_cast<__m128>(v);
    } else {
        simd::Float4 q;
        std::memcpy(&q, reinterpret_cast<const char*>(&v) + 16 * h, 16);
        return reinterpret_cast<__m128>(q);
    }
}

// Six values of four vertices (quarter h of six vectors) stored vertex by vertex, six floats
// apiece, by two 4x4 transposes: (c0 c1 c2 c3), then (c4 c5).
template <class F>
inline void storeSixPerVertex(const F (&c)[6], int h, float* out) {
    __m128 a[4] = {quarter(c[0], h), quarter(c[1], h), quarter(c[2], h), quarter(c[3], h)};
    // (The last two rows are never stored: any values do. Zeros had GCC emit register vmovq
    // instructions, which Valgrind 3.19 cannot run.)
    __m128 b[4] = {quarter(c[4], h), quarter(c[5], h), quarter(c[4], h), quarter(c[5], h)};
    _MM_TRANSPOSE4_PS(a[0], a[1], a[2], a[3]);
    _MM_TRANSPOSE4_PS(b[0], b[1], b[2], b[3]);
    for (int l = 0; l < 4; ++l) {
        _mm_storeu_ps(out + 6 * l, a[l]);
        _mm_storel_pi(reinterpret_cast<__m64*>(out + 6 * l + 4), b[l]);
    }
}

#if SHADELAB_X86_INTRINSICS
// AVX-512 only, below: sixteen vertices' values read and stored vertex by vertex with two-source
// permutes (element inserts and four-lane transposes need several times as many instructions
// with sixteen lanes). A permute's indices number the second source's lanes from 16.
struct Permute16 {
    alignas(64) std::int32_t index[16];
};

// A then B, element by element: {a0, b0, a1, b1, ...}, in two halves.
inline void interleave16(__m512 a, __m512 b, __m512 (&out)[2]) {
    static constexpr Permute16 kHalves[2] = {
        {{0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23}},
        {{8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31}}};
    for (int h = 0; h < 2; ++h)
        out[h] = _mm512_permutex2var_ps(a, _mm512_load_si512(kHalves[h].index), b);
}

// The permutes that store three sources of L lanes (16 floats, or 8 pairs of floats as 64-bit
// lanes) three to a group, vertex by vertex: element g of the output is lane g / 3 of source
// g % 3; each output vector takes two permutes (sources 0 and 1, then 2).
template <class Index, int L>
struct ThreeWay {
    alignas(64) Index first[3][L] = {}, second[3][L] = {};
    constexpr ThreeWay() {
        for (int k = 0; k < 3; ++k)
            for (int e = 0; e < L; ++e) {
                const int g = L * k + e, lane = g / 3, source = g % 3;
                first[k][e] = source == 0 ? lane : source == 1 ? L + lane : 0;
                second[k][e] = source == 2 ? L + lane : e;
            }
    }
};

inline void interleaveThree(const __m512 (&src)[3], __m512 (&out)[3]) {
    static constexpr ThreeWay<std::int32_t, 16> kIndex{};
    for (int k = 0; k < 3; ++k) {
        const __m512 t = _mm512_permutex2var_ps(src[0], _mm512_load_si512(kIndex.first[k]), src[1]);
        out[k] = _mm512_permutex2var_ps(t, _mm512_load_si512(kIndex.second[k]), src[2]);
    }
}

inline void interleaveThreePairs(const __m512 (&src)[3], __m512 (&out)[3]) {
    static constexpr ThreeWay<std::int64_t, 8> kIndex{};
    auto pd = [](__m512 v) { return _mm512_castps_pd(v); };
    for (int k = 0; k < 3; ++k) {
        const __m512d t =
            _mm512_permutex2var_pd(pd(src[0]), _mm512_load_si512(kIndex.first[k]), pd(src[1]));
        out[k] = _mm512_castpd_ps(
            _mm512_permutex2var_pd(t, _mm512_load_si512(kIndex.second[k]), pd(src[2])));
    }
}

// Six values of sixteen vertices stored vertex by vertex (AVX-512 only): as pairs, (c0, c1),
// (c2, c3), (c4, c5), three pairs a vertex.
inline void storeSixPerVertex16(const simd::Float16 (&c)[6], float* out) {
    auto ps = [](simd::Float16 v) { return reinterpret_cast<__m512>(v); };
    __m512 pairs[3][2];
    for (int q = 0; q < 3; ++q) interleave16(ps(c[2 * q]), ps(c[2 * q + 1]), pairs[q]);
    for (int h = 0; h < 2; ++h) {
        const __m512 src[3] = {pairs[0][h], pairs[1][h], pairs[2][h]};
        __m512 vertices[3];
        interleaveThreePairs(src, vertices);
        for (int k = 0; k < 3; ++k) _mm512_storeu_ps(out + 48 * h + 16 * k, vertices[k]);
    }
}
#endif  // SHADELAB_X86_INTRINSICS

// Component c of N consecutive vectors, as one vector (built from its elements, which the compiler
// turns into loads and inserts).
template <class F, std::size_t... L>
inline F componentOf(const Vec3* v, int c, std::index_sequence<L...>) {
    return F{v[L][c]...};
}

// The permutes that gather component k of sixteen Vec3 from their 48 floats in three vectors:
// element j is float 3j + k, in the first two below 32, else in the third.
struct ThreeWaySplit {
    alignas(64) std::int32_t first[3][16] = {}, second[3][16] = {};
    constexpr ThreeWaySplit() {
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 16; ++j) {
                const int at = 3 * j + k;
                first[k][j] = at < 32 ? at : 0;
                second[k][j] = at < 32 ? j : 16 + (at - 32);
            }
    }
};

// The three components of N consecutive vectors: with sixteen lanes three loads and two
// permutes a component, where building each from its sixteen elements takes about twenty
// instructions.
template <int N, class F>
inline void componentsOf(const Vec3* v, F (&out)[3]) {
#if SHADELAB_X86_INTRINSICS
    if constexpr (N == 16) {
        static constexpr ThreeWaySplit kIndex{};
        const float* f = &v[0].x;
        const __m512 a = _mm512_loadu_ps(f), b = _mm512_loadu_ps(f + 16),
                     c = _mm512_loadu_ps(f + 32);
        for (int k = 0; k < 3; ++k) {
            const __m512 ab = _mm512_permutex2var_ps(a, _mm512_load_si512(kIndex.first[k]), b);
            out[k] = reinterpret_cast<F>(
                _mm512_permutex2var_ps(ab, _mm512_load_si512(kIndex.second[k]), c));
        }
    } else
#endif
    {
        for (int c = 0; c < 3; ++c) out[c] = componentOf<F>(v, c, std::make_index_sequence<N>{});
    }
}

template <int N>
inline std::size_t vertexLanes(const VertexLanesJob& job, std::size_t first, std::size_t end) {
    using F = typename simd::Lanes<N>::Float;
    using I = typename simd::Lanes<N>::Int;
    using simd::Double4;
    static_assert(sizeof(FixedVertex) == 16 && sizeof(Vec3) == 12);
    const LaneConstants<N> m(job);
    const float width = static_cast<float>(job.width), height = static_cast<float>(job.height);
    std::size_t i = first;
    for (; i + N <= end; i += N) {
        F in[3];
        componentsOf<N>(job.positions + i, in);
        F p[3], clip[4];
        transformRows(m.view, in, 1.0f, p, 3);
        transformRows(m.clip, p, 1.0f, clip, 4);
        auto finite = [](F v) {
            return (lanes::bitsOf(v) & 0x7fffffff) < 0x7f800000;  // not infinite, not NaN
        };
        const I allFinite = finite(clip[0]) & finite(clip[1]) & finite(clip[2]) & finite(clip[3]);
        bool everyLaneFinite = true;
        for (int l = 0; l < N; ++l) everyLaneFinite = everyLaneFinite && allFinite[l] != 0;
        if (!everyLaneFinite) return i;

        I codes{};
        for (int q = 0; q < kClipPlaneCount; ++q) {
            const F* plane = m.plane[q];
            F d = plane[0] * clip[0] + plane[1] * clip[1] + plane[2] * clip[2] + plane[3] * clip[3];
            codes |= (d < 0.0f) & (1 << q);
        }
        // project(), then snapToSubpixels() in doubles; lanes outside the guard band get any
        // position (only outcode-0 vertices are read), kept in range for the conversion.
        const F invW = 1.0f / clip[3];
        const F sx = (clip[0] * invW + 1.0f) * 0.5f * width;
        const F sy = (1.0f - clip[1] * invW) * 0.5f * height;
        const F sz = clip[2] * invW * 0.5f + 0.5f;
        const I inside = codes == 0;
        auto snapQuarter = [&](F pixels, int h) {
            pixels = inside ? pixels : F{};
            simd::Float4 q;
            std::memcpy(&q, reinterpret_cast<const char*>(&pixels) + 16 * h, 16);
            Double4 scaled =
                __builtin_convertvector(q, Double4) * static_cast<double>(kSubpixelScale);
            // scaled < 0 exactly where pixels < 0; tested on the floats, since SSE2 compares a
            // four-double vector one lane at a time.
            const simd::Float4 half = q < 0.0f ? simd::Float4{} - 0.5f : simd::Float4{} + 0.5f;
            Double4 rounded = scaled + __builtin_convertvector(half, Double4);
            return __builtin_convertvector(rounded, simd::Int4);  // truncation, as the cast
        };

        F unit[3] = {};
        if (job.phongVaryings) {
            F normalIn[3];
            componentsOf<N>(job.normals + i, normalIn);
            F n[3];
            transformRows(m.normal, normalIn, 0.0f, n, 3);
            const Vec3Lanes<F> u = normalizeOrZeroLanes(Vec3Lanes<F>{n[0], n[1], n[2]});
            unit[0] = u.x, unit[1] = u.y, unit[2] = u.z;
        }
#if SHADELAB_X86_INTRINSICS
        if constexpr (N == 16) {
            auto ps = [](auto v) { return reinterpret_cast<__m512>(v); };
            simd::Int16 fx, fy;
            for (int h = 0; h < 4; ++h) {
                const simd::Int4 qx = snapQuarter(sx, h), qy = snapQuarter(sy, h);
                std::memcpy(reinterpret_cast<char*>(&fx) + 16 * h, &qx, 16);
                std::memcpy(reinterpret_cast<char*>(&fy) + 16 * h, &qy, 16);
            }
            // (x, y) and (z, 1/w) pairs, then the two pairs of each vertex side by side.
            __m512 xy[2], zw[2];
            interleave16(ps(fx), ps(fy), xy);
            interleave16(ps(sz), ps(invW), zw);
            for (int h = 0; h < 2; ++h) {
                const __m512d a = _mm512_castps_pd(xy[h]), b = _mm512_castps_pd(zw[h]);
                const __m512d low =
                    _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11), b);
                const __m512d high =
                    _mm512_permutex2var_pd(a, _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15), b);
                _mm512_storeu_pd(reinterpret_cast<double*>(job.screen + i + 8 * h), low);
                _mm512_storeu_pd(reinterpret_cast<double*>(job.screen + i + 8 * h + 4), high);
            }
            if (job.positionsView) {
                const __m512 src[3] = {ps(p[0]), ps(p[1]), ps(p[2])};
                __m512 out[3];
                interleaveThree(src, out);
                float* to = &job.positionsView[i].x;
                for (int k = 0; k < 3; ++k) _mm512_storeu_ps(to + 16 * k, out[k]);
            }
            if (job.phongVaryings) {
                const F varyings[6] = {p[0], p[1], p[2], unit[0], unit[1], unit[2]};
                storeSixPerVertex16(varyings, job.phongVaryings + i * 6);
            }
            _mm_storeu_si128(reinterpret_cast<__m128i*>(job.outcodes + i),
                             _mm512_maskz_cvtepi32_epi8(0xffff, reinterpret_cast<__m512i>(codes)));
            continue;
        }
#endif
        // Lanes to vertices by 4x4 transposes, stored whole, four vertices at a time: extracting
        // each lane's values one by one takes more shuffles than the arithmetic above.
        for (int h = 0; h < N / 4; ++h) {
            const std::size_t at = i + 4 * static_cast<std::size_t>(h);
            const simd::Int4 fx = snapQuarter(sx, h), fy = snapQuarter(sy, h);
            __m128 screen[4] = {reinterpret_cast<__m128>(fx), reinterpret_cast<__m128>(fy),
                                quarter(sz, h), quarter(invW, h)};
            _MM_TRANSPOSE4_PS(screen[0], screen[1], screen[2], screen[3]);
            for (int l = 0; l < 4; ++l)
                std::memcpy(static_cast<void*>(job.screen + at + l), &screen[l], 16);
            if (job.positionsView) {
                __m128 view[4] = {quarter(p[0], h), quarter(p[1], h), quarter(p[2], h),
                                  _mm_setzero_ps()};
                _MM_TRANSPOSE4_PS(view[0], view[1], view[2], view[3]);
                for (int l = 0; l < 4; ++l)
                    std::memcpy(static_cast<void*>(job.positionsView + at + l), &view[l], 12);
            }
            if (job.phongVaryings) {
                const F varyings[6] = {p[0], p[1], p[2], unit[0], unit[1], unit[2]};
                storeSixPerVertex(varyings, h, job.phongVaryings + at * 6);
            }
            simd::Int4 words;  // each under 256
            std::memcpy(&words, reinterpret_cast<const char*>(&codes) + 16 * h, 16);
            const __m128i w = reinterpret_cast<__m128i>(words);
            const std::int32_t packed =
                _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(w, w), w));
            std::memcpy(job.outcodes + at, &packed, 4);
        }
    }
    return i;
}

template <int N>
inline void gouraudLanes(const GouraudLanesJob& job, std::size_t first, std::size_t end) {
    using F = typename simd::Lanes<N>::Float;
    constexpr int G = 2;  // vectors lit together (each light's tests made once for both)
    constexpr std::size_t kStep = G * N;
    F viewMatrix[3][4], normalMatrix[3][4];
    splatRows(job.viewFromObject, 3, viewMatrix);
    splatRows(job.normalFromObject, 3, normalMatrix);
    for (std::size_t i = first; i < end; i += kStep) {
        static_assert(kGouraudBlock % kStep == 0);
        if (!job.usedBlocks[i / kGouraudBlock]) continue;
        const int count = static_cast<int>(std::min<std::size_t>(kStep, end - i));
        // The three components of vertices i + g N ...: the step's last vertex for the lanes
        // past the end.
        auto componentsAt = [&](const Vec3* v, int g, F(&out)[3]) {
            if (count == static_cast<int>(kStep)) {
                componentsOf<N>(v + i + static_cast<std::size_t>(g * N), out);
                return;
            }
            for (int c = 0; c < 3; ++c)
                for (int l = 0; l < N; ++l)
                    out[c][l] = v[i + static_cast<std::size_t>(std::min(g * N + l, count - 1))][c];
        };
        Vec3Lanes<F> position[G], front[G], back[G], unit[G], flipped[G];
        for (int g = 0; g < G; ++g) {
            F object[3] = {}, in[3] = {};  // (initialised for the compiler: every lane is set)
            componentsAt(job.positions, g, object);
            componentsAt(job.normals, g, in);
            F p[3], n[3];
            transformRows(viewMatrix, object, 1.0f, p, 3);
            transformRows(normalMatrix, in, 0.0f, n, 3);
            position[g] = {p[0], p[1], p[2]};
            unit[g] = normalizeOrZeroLanes(Vec3Lanes<F>{n[0], n[1], n[2]});
            if (job.backColours)
                flipped[g] = normalizeOrZeroLanes(Vec3Lanes<F>{-n[0], -n[1], -n[2]});
        }
        evaluateIlluminationGroups<F, G>(*job.lighting, position, unit, front);
        if (job.backColours)
            evaluateIlluminationGroups<F, G>(*job.lighting, position, flipped, back);
        for (int g = 0; g < G; ++g) {
            const Vec3Lanes<F>& b = job.backColours ? back[g] : front[g];
            const F channels[6] = {front[g].x, front[g].y, front[g].z, b.x, b.y, b.z};
            if (count == static_cast<int>(kStep)) {
                float* out = job.varyings + (i + static_cast<std::size_t>(g * N)) * 6;
#if SHADELAB_X86_INTRINSICS
                if constexpr (N == 16) {
                    storeSixPerVertex16(channels, out);
                } else
#endif
                {
                    for (int h = 0; h < N / 4; ++h) storeSixPerVertex(channels, h, out + 24 * h);
                }
                continue;
            }
            for (int l = 0; l < N && g * N + l < count; ++l) {
                float* v = job.varyings + (i + static_cast<std::size_t>(g * N + l)) * 6;
                for (int k = 0; k < 6; ++k) v[k] = channels[k][l];
            }
        }
    }
}

}  // namespace shadelab::detail
