// The definition of prepareMeshTiled (front_end.h), for the files that instantiate it.
#pragma once

#include <emmintrin.h>

#include <algorithm>
#include <atomic>
#include <type_traits>

#include "shadelab/core/atomic_ref.h"
#include "shadelab/core/parallel.h"
#include "shadelab/render/tiled/face_batch.h"
#include "shadelab/render/tiled/front_end.h"
#include "shadelab/render/tiled/record.h"
#include "shadelab/render/tiled/streaming_store.h"
#include "shadelab/render/vertex_lanes.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

// The call operators of several lambdas in one object (the set-up's two kinds of triangle).
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
// (C++20 deduces an aggregate's arguments without it; clang 14 does not.)
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

inline int roundUpToMultiple(int n, int m) { return (n + m - 1) / m * m; }

template <class Shader>
void prepareMeshTiled(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                      FrameTarget& target, TiledWorkspace& workspace) {
    constexpr int K = Shader::kVaryingCount;
    constexpr std::size_t kRangeTriangles = 1 << 13;  // at most, in a range of the set-up

    const FrontEndParams params{
        draw.clipFromView, draw.cull,     draw.screenSpaceVaryings,
        target.width,      target.height, guardBandPlanes(target.width, target.height)};
    VertexStageOutput& vs = workspace.vertices;
    {
        StageTimer timer(target.stats.vertexMs);
        runVertexStage<true>(mesh, draw.viewFromObject, draw.clipFromView, shader, params.planes,
                             target.width, target.height, target.threads, vs);
    }
    // Gouraud: which vertices the triangles that survive set-up use, lit afterwards.
    constexpr bool kLightsUsedVertices = Shader::kVertexStage == VertexStage::LitColours;
    static_assert(!kLightsUsedVertices || std::is_base_of_v<ShaderInputs, Shader>,
                  "the Gouraud lanes light with ShaderInputs' lighting and twoSided");
    if constexpr (kLightsUsedVertices)
        workspace.usedBlocks.assign((mesh.positions.size() + kGouraudBlock - 1) / kGouraudBlock, 0);
    const Mat4 normalFromObject = normalMatrix(draw.viewFromObject);
    const TileGrid grid(target.width, target.height);

    StageTimer setUpTimer(target.stats.setupMs);
    const std::size_t triangleCount = mesh.triangles.size();
    const int workers = target.threads > 0 ? target.threads : hardwareThreads();
    auto rangesOf = [&](std::size_t size) {
        return static_cast<int>((triangleCount + size - 1) / size);
    };
    // Ranges of at most kRangeTriangles, as many for each worker and at least two, in equal
    // parts, so that no worker waits for another's last, partial range. Not below a thousand
    // triangles a range, where a range costs more than it shares. Each tile still takes its
    // triangles in submission order, so the image does not depend on the split.
    const int rangeCount = std::max(
        1, std::min(roundUpToMultiple(rangesOf(kRangeTriangles), 2 * workers), rangesOf(1024)));
    const std::size_t rangeTriangles = (triangleCount + rangeCount - 1) / rangeCount;
    std::vector<BinnedRange>& ranges = workspace.ranges;
    ranges.resize(rangeCount);
    TriangleStore& store = workspace.triangles;
    store.reset(triangleCount, static_cast<std::size_t>(rangeCount));
    parallelFor(rangeCount, target.threads, [&](int r) {
        BinnedRange& range = ranges[r];
        range.clear(grid);
        const std::size_t begin = std::min(triangleCount, r * rangeTriangles);
        const std::size_t end = std::min(triangleCount, begin + rangeTriangles);
        // Room for every triangle of the range at once: grown by doubling, a first frame's
        // vectors would be copied into fresh memory again and again.
        range.triangles.reserve(end - begin);
        // Face colours lit by FaceBatch, or made here by face() (kFaceColours: in set-up for
        // the clipped pieces, in emitInside for the others).
        constexpr bool kBatchedFaces = Shader::kFaceStage == FaceStage::LitAtCentroid;
        constexpr bool kFaceColours = Shader::kFaceStage == FaceStage::PerTriangle;
        static_assert(!kBatchedFaces || (K == 0 && std::is_base_of_v<ShaderInputs, Shader>),
                      "FaceBatch lights with ShaderInputs and writes records without varyings");
        struct NoFaceBatch {};
        auto faceBatch = [&] {
            if constexpr (kBatchedFaces)
                return FaceBatch(mesh, vs, shader, normalFromObject);
            else
                return NoFaceBatch{};
        }();
        // A piece of a clipped triangle (setUpTriangles gives every triangle wholly inside to
        // emitInside): its varyings go to the range's own store.
        auto emitClipped = [&](const SetTriangle& s) {
            TileTriangle& slot = range.append(store, range.countTiles(s.setup->bounds, grid));
            TileTriangle local{};  // whole lines are streamed: the padding too
            TileTriangle& t = kBatchedFaces ? slot : local;
            t.setup = *s.setup;
            t.backFace = s.backFace;
            t.faceColour = s.faceColour;
            t.clippedVaryings = true;
            for (int k = 0; k < 3; ++k) {
                t.varyingOffset[k] = static_cast<std::uint32_t>(range.clippedVaryings.size());
                range.clippedVaryings.insert(range.clippedVaryings.end(), s.fan[k]->varyings,
                                             s.fan[k]->varyings + K);
            }
            if constexpr (kBatchedFaces) {
                faceBatch.addClipped(slot, s.face);
            } else {
                // Streamed to the store, so that the set-up does not wait for each line to be
                // read in first.
                static_assert(sizeof(TileTriangle) % 16 == 0 && alignof(TileTriangle) >= 16);
                streamAligned(&slot, &local, sizeof local);
            }
        };
        // Inlined into the set-up loop: called out of line, its register saves and restores
        // would be a fifth of its instructions.
        auto emitInside = [&](const InsideTriangle& s) __attribute__((always_inline)) {
            TileTriangle& slot = range.append(store, range.countTiles(s.bounds, grid));
            if constexpr (kLightsUsedVertices)
                for (int k = 0; k < 3; ++k) {
                    // Ranges share vertices. Read first, so that a block's flag is written once:
                    // a store for each vertex of each triangle would have the cores take the
                    // same cache lines from each other all through the set-up.
                    AtomicRef<std::uint8_t> block(
                        workspace.usedBlocks[s.vertexIds[k] / kGouraudBlock]);
                    if (!block.load(std::memory_order_relaxed))
                        block.store(1, std::memory_order_relaxed);
                }
            if constexpr (kBatchedFaces) {
                faceBatch.addInside(slot, s);
            } else if constexpr (kFaceColours) {
                const Vec3 c = faceColour(mesh, vs, shader, normalFromObject, s.face, s.area > 0);
                writeInsideRecord<K>(slot, s, _mm_setr_ps(c.x, c.y, c.z, 0.0f));
            } else {
                writeInsideRecord<K>(slot, s);
            }
        };
        setUpTriangles<kFaceColours>(mesh, vs, shader, normalFromObject, params, begin, end,
                                     range.counters, Overloaded{emitClipped, emitInside});
        if constexpr (kBatchedFaces) faceBatch.flush();
        _mm_sfence();  // the streamed records are ordered before the range's task ends
        binRange(range, grid);
    });
    for (const BinnedRange& range : ranges) {
        target.addCounters(range.counters);
        target.stats.trianglesBinned += range.triangles.size();
        target.stats.binEntries += range.order.size();
    }
    setUpTimer.stop();
    if constexpr (kLightsUsedVertices) {
        StageTimer timer(target.stats.vertexMs);
        // About a third of a closed mesh's vertices, seen from outside with back faces culled.
        constexpr std::size_t kChunk = 4096;
        const std::size_t n = mesh.positions.size();
        const GouraudLanesJob job{mesh.positions.data(),
                                  mesh.normals.data(),
                                  draw.viewFromObject,
                                  normalFromObject,
                                  shader.lighting,
                                  shader.twoSided && draw.cull != CullMode::Back,
                                  workspace.usedBlocks.data(),
                                  vs.varyings.data()};
        parallelFor(static_cast<int>((n + kChunk - 1) / kChunk), target.threads, [&](int chunk) {
            const std::size_t first = chunk * kChunk;
            kernels.gouraudLanes(job, first, std::min(n, first + kChunk));
        });
    }
}

}  // namespace shadelab::detail
