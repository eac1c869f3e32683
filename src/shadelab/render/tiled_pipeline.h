// The tiled pipeline: the fast path, pixel for pixel equal to the reference pipeline.
//
//   front end  triangle ranges set up in parallel (geometry_stage.h), each range binning its
//              triangles into 64x64 tiles with compact per-tile index lists;
//   back end   tiles in parallel, each owned by one thread: every triangle of the tile in
//              submission order (range by range) goes through coverage and the depth test,
//              recording which triangle owns each pixel (a visibility buffer); then each
//              visible pixel is shaded once, by its owner.
//
// The output equals the reference's because each pixel sees the same triangles in the same
// order with the same depth arithmetic, and is shaded by the same last depth-passing triangle
// with the same weights; it cannot depend on the thread count because a tile is one task.
#pragma once

#include <array>
#include <optional>

#include "shadelab/render/frame_target.h"
#include "shadelab/shading/illumination_batch.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

constexpr int kTileSize = 64;

// A set-up triangle as the back end needs it. Varyings stay where they are: in the vertex stage
// output for whole triangles, or in the range's own store for pieces of clipped ones.
struct TileTriangle {
    TriangleSetup setup;
    std::uint32_t varyingOffset[3];  // in floats, per input vertex (source order)
    bool clippedVaryings;            // varyings in the range's store, not the vertex stage's
    bool backFace;
    Vec3 faceColour;
};

// One range of triangles after the front end, with its tile bins in compressed rows: the
// triangles of tile t are order[binStart[t] .. binStart[t + 1]).
struct BinnedRange {
    HugeVector<TileTriangle> triangles;
    std::vector<float> clippedVaryings;
    std::vector<std::uint32_t> binStart;
    HugeVector<std::uint32_t> order;
    SetupCounters counters;
};

// A visibility-buffer entry: the triangle that owns a pixel and the range that holds it.
struct Owner {
    const TileTriangle* triangle;
    const BinnedRange* range;
};

struct TileGrid {
    int columns, rows;
    TileGrid(int width, int height)
        : columns((width + kTileSize - 1) / kTileSize),
          rows((height + kTileSize - 1) / kTileSize) {}
    int count() const { return columns * rows; }
};

inline void binRange(BinnedRange& range, const TileGrid& grid) {
    // Counting sort by tile keeps each tile's triangles in submission order.
    std::vector<std::uint32_t>& start = range.binStart;
    start.assign(grid.count() + 1, 0);
    auto forEachTile = [&](const TileTriangle& t, auto&& visit) {
        const PixelRect& b = t.setup.bounds;
        int tx0 = b.x0 / kTileSize, tx1 = (b.x1 - 1) / kTileSize;
        int ty0 = b.y0 / kTileSize, ty1 = (b.y1 - 1) / kTileSize;
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) visit(ty * grid.columns + tx);
    };
    for (const TileTriangle& t : range.triangles)
        forEachTile(t, [&](int tile) { ++start[tile + 1]; });
    for (int i = 0; i < grid.count(); ++i) start[i + 1] += start[i];
    range.order.resize(start[grid.count()]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < range.triangles.size(); ++i)
        forEachTile(range.triangles[i],
                    [&](int tile) { range.order[fill[tile]++] = static_cast<std::uint32_t>(i); });
}

// Per-object memory the tiled pipeline keeps from frame to frame, so that a second frame of the
// same scene touches no new pages.
struct TiledWorkspace {
    VertexStageOutput vertices;
    std::vector<BinnedRange> ranges;
};

template <class Shader>
void drawMeshTiled(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                   FrameTarget& target, TiledWorkspace& workspace) {
    constexpr int K = Shader::kVaryingCount;
    constexpr std::size_t kRangeTriangles = 1 << 14;

    const FrontEndParams params{draw.cull, draw.screenSpaceVaryings, target.width, target.height,
                                guardBandPlanes(target.width, target.height)};
    VertexStageOutput& vs = workspace.vertices;
    {
        StageTimer timer(target.stats.vertexMs);
        runVertexStage<true>(mesh, draw.viewFromObject, draw.clipFromView, shader, params.planes,
                             target.width, target.height, target.threads,
                             draw.cull != CullMode::Back, vs);
    }
    const Mat4 normalFromObject = normalMatrix(draw.viewFromObject);
    const TileGrid grid(target.width, target.height);

    // Front end.
    std::optional<StageTimer> timer(std::in_place, target.stats.setupMs);
    const std::size_t triangleCount = mesh.triangles.size();
    const int rangeCount =
        static_cast<int>((triangleCount + kRangeTriangles - 1) / kRangeTriangles);
    std::vector<BinnedRange>& ranges = workspace.ranges;
    ranges.resize(rangeCount);
    parallelFor(rangeCount, target.threads, [&](int r) {
        BinnedRange& range = ranges[r];
        range.triangles.clear();
        range.clippedVaryings.clear();
        range.counters = {};
        std::size_t begin = r * kRangeTriangles;
        std::size_t end = std::min(triangleCount, begin + kRangeTriangles);
        range.triangles.reserve(end - begin);
        setUpTriangles(
            mesh, vs, shader, normalFromObject, params, begin, end, range.counters,
            [&](const SetTriangle& s) {
                TileTriangle t;
                t.setup = *s.setup;
                t.backFace = s.backFace;
                t.faceColour = s.faceColour;
                t.clippedVaryings = s.fan != nullptr;
                for (int k = 0; k < 3; ++k) {
                    if (!s.fan) {
                        t.varyingOffset[k] = s.vertexIds[k] * K;
                        continue;
                    }
                    t.varyingOffset[k] = static_cast<std::uint32_t>(range.clippedVaryings.size());
                    range.clippedVaryings.insert(range.clippedVaryings.end(), s.fan[k]->varyings,
                                                 s.fan[k]->varyings + K);
                }
                range.triangles.push_back(t);
            });
        binRange(range, grid);
    });
    for (const BinnedRange& range : ranges) {
        target.addCounters(range.counters);
        target.stats.trianglesBinned += range.triangles.size();
        target.stats.binEntries += range.order.size();
    }

    // Back end.
    timer.emplace(target.stats.rasterMs);
    std::vector<std::uint64_t> covered(grid.count(), 0), shaded(grid.count(), 0);
    parallelFor(grid.count(), target.threads, [&](int tile) {
        const int tx = (tile % grid.columns) * kTileSize, ty = (tile / grid.columns) * kTileSize;
        const PixelRect rect{tx, ty, std::min(tx + kTileSize, target.width),
                             std::min(ty + kTileSize, target.height)};
        // The visibility buffer: which triangle (and so which range) owns each pixel. Only the
        // rows of this tile are cleared: a cleared 64 x 64 buffer per tile is measurable.
        thread_local std::array<Owner, kTileSize * kTileSize> owner;
        for (int y = rect.y0; y < rect.y1; ++y)
            std::fill_n(owner.begin() + (y - ty) * kTileSize, rect.x1 - rect.x0, Owner{});
        for (const BinnedRange& range : ranges)
            for (std::uint32_t i = range.binStart[tile]; i < range.binStart[tile + 1]; ++i) {
                const TileTriangle& t = range.triangles[range.order[i]];
                covered[tile] += rasterizeTriangle<false>(
                    t.setup, rect, target.depth, target.weights, [&](int x, int y, const float*) {
                        owner[(y - ty) * kTileSize + (x - tx)] = {&t, &range};
                    });
            }
        // Shade each visible pixel once, by the triangle that owns it.
        auto interpolate = [&](const TileTriangle& t, const BinnedRange& range, int x, int y,
                               float* interpolated) {
            std::int64_t e[3];
            float b[3], w[3];
            edgeValuesAt(t.setup, x, y, e);
            screenBarycentrics(t.setup, e, b);
            interpolationWeights(t.setup, b, target.weights, w);
            const float* store =
                t.clippedVaryings ? range.clippedVaryings.data() : vs.varyings.data();
            for (int v = 0; v < K; ++v)
                interpolated[v] = w[0] * store[t.varyingOffset[0] + v] +
                                  w[1] * store[t.varyingOffset[1] + v] +
                                  w[2] * store[t.varyingOffset[2] + v];
        };
        if constexpr (std::is_same_v<Shader, PhongShader>) {
            // Per-pixel lighting eight pixels at a time, whichever triangles they belong to.
            const IlluminateBatchFn illuminate = illuminateBatchForThisCpu();
            IlluminationBatch batch;
            std::size_t where[kBatchLanes];
            int lanes = 0;
            auto flush = [&] {
                for (int l = lanes; l < kBatchLanes; ++l)  // idle lanes: any valid point
                    for (int c = 0; c < 3; ++c) {
                        batch.positionView[c][l] = batch.positionView[c][0];
                        batch.normalView[c][l] = batch.normalView[c][0];
                    }
                illuminate(*shader.lighting, *shader.material, batch);
                for (int l = 0; l < lanes; ++l)
                    target.colour[where[l]] = {batch.colour[0][l], batch.colour[1][l],
                                               batch.colour[2][l]};
                lanes = 0;
            };
            for (int y = rect.y0; y < rect.y1; ++y)
                for (int x = rect.x0; x < rect.x1; ++x) {
                    const Owner& o = owner[(y - ty) * kTileSize + (x - tx)];
                    const TileTriangle* t = o.triangle;
                    if (!t) continue;
                    float v[K];
                    interpolate(*t, *o.range, x, y, v);
                    // The back face's flipped normal, as PhongShader::pixel (negation is exact).
                    float sign = t->backFace && shader.twoSided ? -1.0f : 1.0f;
                    for (int c = 0; c < 3; ++c) {
                        batch.positionView[c][lanes] = v[c];
                        batch.normalView[c][lanes] = sign * v[3 + c];
                    }
                    where[lanes++] = static_cast<std::size_t>(y) * target.width + x;
                    if (lanes == kBatchLanes) flush();
                    ++shaded[tile];
                }
            if (lanes > 0) flush();
        } else {
            for (int y = rect.y0; y < rect.y1; ++y)
                for (int x = rect.x0; x < rect.x1; ++x) {
                    const Owner& o = owner[(y - ty) * kTileSize + (x - tx)];
                    const TileTriangle* t = o.triangle;
                    if (!t) continue;
                    float interpolated[K > 0 ? K : 1];
                    interpolate(*t, *o.range, x, y, interpolated);
                    target.colour[static_cast<std::size_t>(y) * target.width + x] =
                        shader.pixel(interpolated, t->faceColour, t->backFace);
                    ++shaded[tile];
                }
        }
    });
    for (int tile = 0; tile < grid.count(); ++tile) {
        target.stats.pixelsCovered += covered[tile];
        target.stats.pixelsShaded += shaded[tile];
    }
}

}  // namespace shadelab::detail
