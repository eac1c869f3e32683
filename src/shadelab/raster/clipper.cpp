// Sutherland-Hodgman clipping in homogeneous coordinates (see clipper.h).
#include "shadelab/raster/clipper.h"

#include <utility>

namespace shadelab {
namespace {

float planeDistance(const Vec4& p, const Vec4& v) {
    return p.x * v.x + p.y * v.y + p.z * v.z + p.w * v.w;
}

ClipVertex lerpVertex(const ClipVertex& a, const ClipVertex& b, float t, int varyingCount,
                      bool screenSpaceVaryings) {
    ClipVertex r;
    r.position = a.position + (b.position - a.position) * t;
    // In screen space the same point lies at s along the projected edge: s = t w_b / w_r.
    float s = t;
    if (screenSpaceVaryings && r.position.w != 0.0f) s = t * b.position.w / r.position.w;
    for (int i = 0; i < varyingCount; ++i)
        r.varyings[i] = a.varyings[i] + (b.varyings[i] - a.varyings[i]) * s;
    return r;
}

}  // namespace

ClipPlanes makeClipPlanes(float guardBandX, float guardBandY) {
    return {{
        Vec4(0, 0, 1, 1),            // near: z + w >= 0
        Vec4(0, 0, -1, 1),           // far: w - z >= 0
        Vec4(1, 0, 0, guardBandX),   // x >= -g w
        Vec4(-1, 0, 0, guardBandX),  // x <= g w
        Vec4(0, 1, 0, guardBandY),   // y >= -g w
        Vec4(0, -1, 0, guardBandY),  // y <= g w
    }};
}

ClipResult clipTriangle(const ClipVertex in[3], int varyingCount, const ClipPlanes& planes,
                        bool screenSpaceVaryings, ClipVertex out[kMaxClippedVertices]) {
    // Trivial accept and reject first: nearly every triangle is one or the other.
    unsigned outsideAll = (1u << kClipPlaneCount) - 1, outsideAny = 0;
    for (int v = 0; v < 3; ++v) {
        unsigned mask = outcode(in[v].position, planes);
        outsideAll &= mask;
        outsideAny |= mask;
    }
    if (outsideAll != 0) return {0, false};
    if (outsideAny == 0) {
        for (int v = 0; v < 3; ++v) out[v] = in[v];
        return {3, false};
    }

    ClipVertex bufferA[kMaxClippedVertices], bufferB[kMaxClippedVertices];
    ClipVertex* src = bufferA;
    ClipVertex* dst = bufferB;
    int count = 3;
    for (int v = 0; v < 3; ++v) src[v] = in[v];
    for (int p = 0; p < kClipPlaneCount && count > 0; ++p) {
        if (!(outsideAny & (1u << p))) continue;
        const Vec4& plane = planes.planes[p];
        int n = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex& a = src[i];
            const ClipVertex& b = src[(i + 1) % count];
            float da = planeDistance(plane, a.position), db = planeDistance(plane, b.position);
            if (da >= 0.0f) dst[n++] = a;
            if ((da >= 0.0f) != (db >= 0.0f)) {
                // Always interpolate from the inside vertex, so both triangles sharing this
                // edge compute the very same new vertex (no cracks along clipped edges).
                bool aInside = da >= 0.0f;
                const ClipVertex& from = aInside ? a : b;
                const ClipVertex& to = aInside ? b : a;
                float dFrom = aInside ? da : db, dTo = aInside ? db : da;
                dst[n++] =
                    lerpVertex(from, to, dFrom / (dFrom - dTo), varyingCount, screenSpaceVaryings);
            }
        }
        count = n;
        std::swap(src, dst);
    }
    for (int v = 0; v < count; ++v) out[v] = src[v];
    return {count >= 3 ? count : 0, true};
}

}  // namespace shadelab
