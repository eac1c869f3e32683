// Clipping of triangles in homogeneous clip space, before the perspective divide, so that a
// triangle crossing the near plane (or surrounding the camera) becomes a polygon that lies
// wholly in front of it. Sutherland-Hodgman against the near and far planes and a guard band
// (planes far outside the viewport that keep screen coordinates small enough for exact
// fixed-point edge functions without changing any pixel inside the image).
#pragma once

#include "shadelab/core/vec_math.h"

namespace shadelab {

// The most varyings of any shader (the coloured Phong's nine), rounded up so that a ClipVertex
// is one 64-byte line.
constexpr int kMaxVaryings = 12;
constexpr int kClipPlaneCount = 6;
constexpr int kMaxClippedVertices = 3 + kClipPlaneCount;

struct ClipVertex {
    Vec4 position;  // clip space
    float varyings[kMaxVaryings];
};

// Planes as 4-vectors p: a clip-space point v is inside when dot(p, v) >= 0.
struct ClipPlanes {
    Vec4 planes[kClipPlaneCount];
};

// Near (z >= -w), far (z <= w), and x, y within guardBand * w (guardBand in NDC units).
ClipPlanes makeClipPlanes(float guardBandX, float guardBandY);

// Bit p is set when v is outside plane p. A triangle whose three outcodes are zero needs no
// clipping; one whose outcodes share a bit is wholly outside. Inline: the vertex stage calls it
// for every vertex.
inline unsigned outcode(const Vec4& v, const ClipPlanes& planes) {
    unsigned mask = 0;
    for (int p = 0; p < kClipPlaneCount; ++p) {
        const Vec4& q = planes.planes[p];
        if (q.x * v.x + q.y * v.y + q.z * v.z + q.w * v.w < 0.0f) mask |= 1u << p;
    }
    return mask;
}

// Varyings at a new vertex are interpolated linearly in clip space, which is what a
// perspective-correct rasterizer needs. With screenSpaceVaryings they are instead interpolated
// linearly along the projected edge, matching a rasterizer that interpolates in screen space.
struct ClipResult {
    int vertexCount = 0;  // 0: outside; 3: unchanged; more: a convex polygon (a fan)
    bool clipped = false;
};

ClipResult clipTriangle(const ClipVertex in[3], int varyingCount, const ClipPlanes& planes,
                        bool screenSpaceVaryings, ClipVertex out[kMaxClippedVertices]);

}  // namespace shadelab
