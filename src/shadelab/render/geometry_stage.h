// The geometry stages that every rasterizer shares: the vertex stage (object -> eye -> clip
// space, the shader's vertex stage, outcodes and, for vertices inside the clip volume, their
// snapped screen position) and triangle set-up (finiteness, clipping, projection, orientation,
// culling, the flat shader's face colour). Both pipelines run exactly this code, so whatever
// they rasterize starts from bit-identical triangles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/core/parallel.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/raster/clipper.h"
#include "shadelab/raster/triangle_setup.h"
#include "shadelab/render/vertex_lanes.h"
#include "shadelab/scene/scene.h"
#include "shadelab/shading/illumination.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

// Extra pixels on each side of the viewport inside which no geometric clipping happens.
constexpr float kGuardBandPixels = 8192.0f;

inline ClipPlanes guardBandPlanes(int width, int height) {
    return makeClipPlanes(1.0f + 2.0f * kGuardBandPixels / static_cast<float>(width),
                          1.0f + 2.0f * kGuardBandPixels / static_cast<float>(height));
}

inline RasterVertex project(const Vec4& clip, int width, int height) {
    float invW = 1.0f / clip.w;
    return {(clip.x * invW + 1.0f) * 0.5f * static_cast<float>(width),
            (1.0f - clip.y * invW) * 0.5f * static_cast<float>(height), clip.z * invW * 0.5f + 0.5f,
            invW};
}

inline bool isFiniteVec4(const Vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// Outcode of a vertex that is not finite: such a vertex makes its triangles skipped.
constexpr std::uint8_t kNonFiniteOutcode = 0x80;

struct VertexStageOutput {
    int varyingCount = 0;
    // Eye-space positions: in positionsView, or, for a shader whose first three varyings are
    // the very same floats (PositionAndNormal), only there: the vertex stage is bound by memory
    // bandwidth, so each float not written counts.
    bool positionsInVaryings = false;
    HugeVector<Vec3> positionsView;
    HugeVector<float> varyings;         // varyingCount per vertex
    HugeVector<std::uint8_t> outcodes;  // clip outcode, or kNonFiniteOutcode
    HugeVector<FixedVertex> screen;     // valid where the outcode is 0
    // Gouraud's colours not lit yet (the tiled pipeline lights only the vertices of triangles
    // that survive culling, after set-up): set-up lights the vertices of the triangles it clips
    // itself, with GouraudShader::vertex.
    bool varyingsDeferred = false;
    // Gouraud in the tiled pipeline: eye-space positions not stored but recomputed from the
    // mesh's where they are read (by the lighting after set-up and the few clipped triangles),
    // with the vertex stage's own operations (transformPoint), so the same bits and less of the
    // memory traffic that bounds the vertex stage.
    const Vec3* objectPositions = nullptr;
    Mat4 viewFromObject;

    Vec3 positionView(std::size_t i) const {
        if (positionsInVaryings) {
            const float* v = varyings.data() + i * static_cast<std::size_t>(varyingCount);
            return {v[0], v[1], v[2]};
        }
        if (objectPositions) return transformPoint(viewFromObject, objectPositions[i]);
        return positionsView[i];
    }
};

// Shaders whose varyings begin with the eye-space position (PhongShader::vertex).
template <class Shader>
constexpr bool kPositionInVaryings = Shader::kVertexStage == VertexStage::PositionAndNormal;

// Fills out (reusing its memory from an earlier frame). kBatched: the tiled pipeline's, several
// vertices at a time (vertex_lanes.h) unless the shader's vertex stage is PerVertex, and with
// LitColours left to it (varyingsDeferred: it lights only the vertices of triangles that survive
// culling, through the SIMD kernel); or the reference's, one vertex at a time with
// Shader::vertex (the scalar path kept beside it).
template <bool kBatched, class Shader>
void runVertexStage(const ShadingMesh& mesh, const Mat4& viewFromObject, const Mat4& clipFromView,
                    const Shader& shader, const ClipPlanes& planes, int width, int height,
                    int threads, VertexStageOutput& out) {
    constexpr int K = Shader::kVaryingCount;
    const std::size_t n = mesh.positions.size();
    const Mat4 normalFromObject = normalMatrix(viewFromObject);
    out.varyingCount = K;
    out.positionsInVaryings = kPositionInVaryings<Shader>;
    // Gouraud in the tiled pipeline: lit after set-up, at positions recomputed from the mesh's.
    constexpr bool kDeferredGouraud = kBatched && Shader::kVertexStage == VertexStage::LitColours;
    // The vertex lanes write positions and Phong's varyings, nothing else.
    constexpr bool kLanes = kBatched && Shader::kVertexStage != VertexStage::PerVertex;
    out.varyingsDeferred = kDeferredGouraud;
    constexpr bool kStoresPositions = !kPositionInVaryings<Shader> && !kDeferredGouraud;
    out.objectPositions = kDeferredGouraud ? mesh.positions.data() : nullptr;
    out.viewFromObject = viewFromObject;
    out.positionsView.resize(kStoresPositions ? n : 0);
    out.varyings.resize(n * K);
    out.outcodes.resize(n);
    out.screen.resize(n);
    constexpr std::size_t kRange = 4096;
    parallelFor(static_cast<int>((n + kRange - 1) / kRange), threads, [&](int task) {
        std::size_t begin = task * kRange, end = std::min(n, begin + kRange);
        std::size_t i = begin;
        if constexpr (kLanes) {
            // A vector of vertices at a time, up to a vertex that is not finite: from there the
            // rest of the range one by one.
            static_assert(Shader::kVertexStage != VertexStage::PositionOnly || K == 0,
                          "a PositionOnly vertex stage has no varyings");
            const VertexLanesJob job{mesh.positions.data(),
                                     mesh.normals.data(),
                                     viewFromObject,
                                     clipFromView,
                                     normalFromObject,
                                     planes,
                                     width,
                                     height,
                                     out.outcodes.data(),
                                     out.screen.data(),
                                     kStoresPositions ? out.positionsView.data() : nullptr,
                                     kPositionInVaryings<Shader> ? out.varyings.data() : nullptr};
            i = kernels.vertexLanes(job, begin, end);
        }
        for (; i < end; ++i) {
            Vec3 p = transformPoint(viewFromObject, mesh.positions[i]);
            Vec4 clip = clipFromView * Vec4(p, 1.0f);
            if constexpr (kStoresPositions) out.positionsView[i] = p;
            if constexpr (!kDeferredGouraud) {
                Vec3 normal =
                    normalizeForShading(transformDirection(normalFromObject, mesh.normals[i]));
                // A shader with per-vertex attributes of its own (coloured_shaders.h) is given
                // the vertex.
                if constexpr (requires { shader.vertexOf(i, p, normal, out.varyings.data()); })
                    shader.vertexOf(i, p, normal, out.varyings.data() + i * K);
                else
                    shader.vertex(p, normal, out.varyings.data() + i * K);
            }
            if (!isFiniteVec4(clip)) {
                out.outcodes[i] = kNonFiniteOutcode;
                continue;
            }
            out.outcodes[i] = static_cast<std::uint8_t>(outcode(clip, planes));
            if (out.outcodes[i] == 0) out.screen[i] = snapVertex(project(clip, width, height));
        }
    });
}

// Per-range counters, summed in range order after a parallel pass.
struct SetupCounters {
    std::uint64_t culled = 0, clipped = 0, skipped = 0, outside = 0;
};

// One triangle ready for a rasterizer. When fan is null its vertices are mesh vertices
// vertexIds[0..2] (varyings in the vertex stage output); otherwise they are fan[0..2], pieces of
// a clipped polygon carrying their own varyings.
struct SetTriangle {
    const TriangleSetup* setup;
    bool backFace;
    Vec3 faceColour;  // zero when the caller lights faces itself (kFaceColours false)
    const std::uint32_t* vertexIds;
    const ClipVertex* const* fan;
    std::uint32_t face;  // the mesh triangle it comes from
};

// A triangle wholly inside the clip volume, not culled and covering some pixel centre, as it
// comes from the vertex stage: for an emitter that sets it up itself (the tiled pipeline writes
// its record straight from the vertices, in registers). area is doubledSignedArea(a, b, c),
// never zero; bounds are triangleBounds'.
struct InsideTriangle {
    const FixedVertex *a, *b, *c;
    std::int64_t area;
    PixelRect bounds;
    const std::uint32_t* vertexIds;
    std::uint32_t face;
};

// The flat shader's lighting of face f, from what runs it: the centroid and the unnormalised
// eye-space face normal (normalised as normalizeForShading does, and negated for a back face
// lit two-sided). setUpTriangles lights faces through FlatShader::face; the tiled pipeline
// batches these inputs through the SIMD kernel instead, for the same bits.
struct FaceLightingInput {
    Vec3 centroidView, normalView;
};

inline FaceLightingInput faceLightingInput(const ShadingMesh& mesh, const VertexStageOutput& vs,
                                           const Mat4& normalFromObject, std::size_t f, bool flip) {
    const Triangle& tri = mesh.triangles[f];
    Vec3 a = vs.positionView(tri[0]), b = vs.positionView(tri[1]), c = vs.positionView(tri[2]);
    Vec3 n = transformDirection(normalFromObject, mesh.faceNormals[f]);
    return {(a + b + c) / 3.0f, flip ? -n : n};
}

// Shader::face for mesh triangle f, from what setUpTriangles gives it: the centroid and the
// unit face normal in eye space (not negated: face() negates it for a back face itself).
template <class Shader>
Vec3 faceColour(const ShadingMesh& mesh, const VertexStageOutput& vs, const Shader& shader,
                const Mat4& normalFromObject, std::size_t f, bool backFace) {
    const FaceLightingInput in = faceLightingInput(mesh, vs, normalFromObject, f, false);
    if constexpr (requires { shader.faceOf(f, in.centroidView, in.normalView, backFace); })
        return shader.faceOf(f, in.centroidView, normalizeForShading(in.normalView), backFace);
    else
        return shader.face(in.centroidView, normalizeForShading(in.normalView), backFace);
}

struct FrontEndParams {
    Mat4 clipFromView;
    CullMode cull = CullMode::None;
    bool screenSpaceVaryings = false;
    int width = 0, height = 0;
    ClipPlanes planes;
};

// Sets up triangles [begin, end) in order, calling emit(const SetTriangle&) for each piece
// that survives clipping and culling; or emit(const InsideTriangle&) for a triangle wholly
// inside where emit takes one (then without its face colour, which the caller makes).
// kFaceColours false leaves every face colour to the caller (see FaceLightingInput).
template <bool kFaceColours = true, class Shader, class Emit>
void setUpTriangles(const ShadingMesh& mesh, const VertexStageOutput& vs, const Shader& shader,
                    const Mat4& normalFromObject, const FrontEndParams& params, std::size_t begin,
                    std::size_t end, SetupCounters& counters, Emit&& emit) {
    constexpr int K = Shader::kVaryingCount;
    const PixelRect viewport{0, 0, params.width, params.height};
    const CullMode cull = params.cull;
    auto isCulled = [cull](bool backFace) {
        return (cull == CullMode::Back && backFace) || (cull == CullMode::Front && !backFace);
    };
    auto faceColourOf = [&](std::size_t f, bool backFace) {
        if constexpr (Shader::kFaceStage == FaceStage::None || !kFaceColours)
            return Vec3{};
        else
            return faceColour(mesh, vs, shader, normalFromObject, f, backFace);
    };

    // The arrays and the culling mode in locals, and each triangle's indices read once: emit's
    // stores could alias them all, and the loop reloaded them for every triangle (most of the
    // instructions of one that is culled).
    const Triangle* const triangles = mesh.triangles.data();
    const std::uint8_t* const outcodes = vs.outcodes.data();
    const FixedVertex* const screen = vs.screen.data();
    for (std::size_t f = begin; f < end; ++f) {
        // The screen positions of a triangle 32 ahead: a mesh whose triangles take their
        // vertices from all over it would miss the caches on every one, and a second thread
        // sharing them makes it worse; for a mesh in order they are in cache already.
        constexpr std::size_t kPrefetchAhead = 32;
        if (f + kPrefetchAhead < end) {
            const Triangle& soon = triangles[f + kPrefetchAhead];
            for (int k = 0; k < 3; ++k) __builtin_prefetch(screen + soon[k]);
        }
        const Triangle& tri = triangles[f];
        const std::uint32_t i0 = tri[0], i1 = tri[1], i2 = tri[2];
        unsigned codes[3] = {outcodes[i0], outcodes[i1], outcodes[i2]};
        if ((codes[0] | codes[1] | codes[2]) & kNonFiniteOutcode) {
            ++counters.skipped;
            continue;
        }
        if (codes[0] & codes[1] & codes[2]) {
            ++counters.outside;
            continue;
        }
        if ((codes[0] | codes[1] | codes[2]) == 0) {
            // Wholly inside: the common case, straight from the vertex stage.
            const FixedVertex &a = screen[i0], &b = screen[i1], &c = screen[i2];
            // Cull on the sign of the area before the rest of the set-up: with back faces
            // culled, half of a closed mesh goes no further. (The set-up gives the same facing:
            // frontFacing is area < 0.) Read in place: copying the vertices first and reading
            // them back costs more than the test.
            const std::int64_t area = doubledSignedArea(a, b, c);
            if (cull != CullMode::None && area != 0 && isCulled(area > 0)) {
                ++counters.culled;
                continue;
            }
            if constexpr (requires { emit(std::declval<const InsideTriangle&>()); }) {
                if (area == 0) continue;
                const PixelRect bounds = triangleBounds(a, b, c, viewport);
                if (isEmpty(bounds)) continue;
                emit(InsideTriangle{&a, &b, &c, area, bounds, tri.data(),
                                    static_cast<std::uint32_t>(f)});
                continue;
            }
            TriangleSetup setup;
            if (!setupTriangleWithArea(a, b, c, area, viewport, setup)) continue;
            const bool backFace = !setup.frontFacing;  // not culled: the test above
            emit(SetTriangle{&setup, backFace, faceColourOf(f, backFace), tri.data(), nullptr,
                             static_cast<std::uint32_t>(f)});
            continue;
        }

        TriangleSetup setup;
        ClipVertex in[3];
        for (int k = 0; k < 3; ++k) {
            // Recomputed rather than stored for every vertex: the same expression as in the
            // vertex stage, so the same bits, and only the few clipped triangles need it.
            in[k].position = params.clipFromView * Vec4(vs.positionView(tri[k]), 1.0f);
            if (vs.varyingsDeferred) {
                // As the reference's vertex stage lights it.
                shader.vertex(
                    vs.positionView(tri[k]),
                    normalizeForShading(transformDirection(normalFromObject, mesh.normals[tri[k]])),
                    in[k].varyings);
                continue;
            }
            for (int v = 0; v < K; ++v) in[k].varyings[v] = vs.varyings[tri[k] * K + v];
        }
        ClipVertex polygon[kMaxClippedVertices];
        ClipResult clip = clipTriangle(in, K, params.planes, params.screenSpaceVaryings, polygon);
        ++counters.clipped;
        if (clip.vertexCount == 0) {
            ++counters.outside;
            continue;
        }
        bool drewAny = false, culledAny = false, haveFaceColour = false;
        Vec3 faceColour{};
        for (int i = 1; i + 1 < clip.vertexCount; ++i) {
            const ClipVertex* fan[3] = {&polygon[0], &polygon[i], &polygon[i + 1]};
            RasterVertex rv[3];
            for (int k = 0; k < 3; ++k)
                rv[k] = project(fan[k]->position, params.width, params.height);
            if (!setupTriangle(rv, viewport, setup)) continue;
            bool backFace = !setup.frontFacing;
            if (isCulled(backFace)) {
                culledAny = true;
                continue;
            }
            if (!haveFaceColour) {
                // Clipping keeps orientation, so every piece of the polygon shares it.
                faceColour = faceColourOf(f, backFace);
                haveFaceColour = true;
            }
            emit(SetTriangle{&setup, backFace, faceColour, nullptr, fan,
                             static_cast<std::uint32_t>(f)});
            drewAny = true;
        }
        if (!drewAny && culledAny) ++counters.culled;
    }
}

}  // namespace shadelab::detail
