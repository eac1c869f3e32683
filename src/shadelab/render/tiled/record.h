// The record format: a set-up triangle as the back end reads it, two cache lines, and the
// front end's way of writing one for a triangle wholly inside straight from its vertices.
#pragma once

#include <emmintrin.h>

#include <cstddef>
#include <cstdint>

#include "shadelab/core/vec_math.h"
#include "shadelab/raster/triangle_setup.h"
#include "shadelab/render/geometry_stage.h"

namespace shadelab::detail {

// A set-up triangle as the back end needs it. Varyings stay where they are: in the vertex stage
// output for whole triangles, or in the range's own store for pieces of clipped ones. Aligned to
// a cache line, the 106 bytes take exactly two, the two the back end prefetches; unaligned, a
// record would span three lines in two cases of three.
struct alignas(64) TileTriangle {
    TriangleSetup setup;
    std::uint32_t varyingOffset[3];  // in floats, per input vertex (source order)
    bool clippedVaryings;            // varyings in the range's store, not the vertex stage's
    bool backFace;
    Vec3 faceColour;
};

// Writes the record of a triangle wholly inside (InsideTriangle) with K varyings per vertex into
// slot, as setupTriangleWithArea and the emitters of prepareMeshTiled would fill it field by
// field: its eight 16-byte pieces built in registers from the three vertices (each a FixedVertex
// of x, y, z, invW, so the set-up is mostly their transpose), and streamed out whole. A record
// filled field by field and then copied would be read back in pieces that its narrower stores
// cannot forward to, a stall for every triangle.
template <int K>
__attribute__((always_inline)) inline void writeInsideRecord(TileTriangle& slot,
                                                             const InsideTriangle& t,
                                                             __m128 faceColour = _mm_setzero_ps()) {
    static_assert(sizeof(FixedVertex) == 16 && offsetof(FixedVertex, y) == 4 &&
                  offsetof(FixedVertex, z) == 8 && offsetof(FixedVertex, invW) == 12);
    static_assert(offsetof(TriangleSetup, y) == 12 && offsetof(TriangleSetup, doubleArea) == 24 &&
                  offsetof(TriangleSetup, invDoubleArea) == 32 &&
                  offsetof(TriangleSetup, z) == 36 && offsetof(TriangleSetup, invW) == 48 &&
                  offsetof(TriangleSetup, source) == 60 &&
                  offsetof(TriangleSetup, frontFacing) == 63 &&
                  offsetof(TriangleSetup, bounds) == 64 && sizeof(TriangleSetup) == 80);
    static_assert(offsetof(TileTriangle, varyingOffset) == 80 &&
                  offsetof(TileTriangle, clippedVaryings) == 92 &&
                  offsetof(TileTriangle, backFace) == 93 &&
                  offsetof(TileTriangle, faceColour) == 96 && sizeof(TileTriangle) == 128);
    auto load = [](const FixedVertex* v) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(v));
    };
    const __m128i a = load(t.a), b = load(t.b), c = load(t.c);
    // A front face (negative area) swaps its second and third vertices, as the set-up does.
    const bool front = t.area < 0;
    const __m128i swap = _mm_set1_epi32(-static_cast<int>(front));
    const __m128i second = _mm_or_si128(_mm_and_si128(swap, c), _mm_andnot_si128(swap, b));
    const __m128i third = _mm_or_si128(_mm_and_si128(swap, b), _mm_andnot_si128(swap, c));
    const std::int64_t doubleArea = front ? -t.area : t.area;
    const float invDoubleArea = 1.0f / static_cast<float>(doubleArea);
    // source {0, 1, 2} or {0, 2, 1}, then frontFacing: the bytes 60-63, little-endian.
    const std::int32_t sourceAndFacing = front ? 0x01010200 : 0x00020100;

    const __m128i xyAS = _mm_unpacklo_epi32(a, second);  // a.x s.x a.y s.y
    const __m128i zwAS = _mm_unpackhi_epi32(a, second);  // a.z s.z a.w s.w
    __m128i piece[8];
    // x0 x1 x2 y0
    piece[0] = _mm_unpacklo_epi64(xyAS, _mm_unpacklo_epi32(third, _mm_shuffle_epi32(a, 0x55)));
    // y1 y2, doubleArea
    piece[1] = _mm_unpackhi_epi64(_mm_unpacklo_epi32(second, third),
                                  _mm_slli_si128(_mm_cvtsi64_si128(doubleArea), 8));
    // invDoubleArea z0 z1 z2
    const __m128i zAST = _mm_unpacklo_epi64(zwAS, _mm_unpackhi_epi32(third, _mm_setzero_si128()));
    piece[2] = _mm_or_si128(_mm_slli_si128(zAST, 4), _mm_castps_si128(_mm_set_ss(invDoubleArea)));
    // invW0 invW1 invW2, source and frontFacing
    piece[3] = _mm_unpackhi_epi64(
        zwAS, _mm_unpackhi_epi32(third, _mm_set_epi32(sourceAndFacing, 0, 0, 0)));
    piece[4] = _mm_set_epi32(t.bounds.y1, t.bounds.x1, t.bounds.y0, t.bounds.x0);
    // varyingOffset, clippedVaryings false, backFace (byte 93)
    piece[5] = _mm_set_epi32(front ? 0 : 0x100, static_cast<std::int32_t>(t.vertexIds[2] * K),
                             static_cast<std::int32_t>(t.vertexIds[1] * K),
                             static_cast<std::int32_t>(t.vertexIds[0] * K));
    piece[6] = _mm_castps_si128(faceColour);  // faceColour, then 4 bytes of padding
    piece[7] = _mm_setzero_si128();           // the padding
    auto* out = reinterpret_cast<__m128i*>(&slot);
    for (int i = 0; i < 8; ++i) _mm_stream_si128(out + i, piece[i]);
}

}  // namespace shadelab::detail
