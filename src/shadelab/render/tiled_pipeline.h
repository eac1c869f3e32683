// The tiled pipeline: the fast path, pixel for pixel equal to the reference pipeline.
//
//   front end  per object: the vertex stage, then triangle ranges set up in parallel
//              (geometry_stage.h), each range binning its triangles into 64x64 tiles with
//              compact per-tile index lists;
//   back end   once for the whole frame, tiles in parallel, each owned by one thread: every
//              triangle of the tile in submission order (object by object, range by range) goes
//              through coverage and the depth test against the tile's own depth buffer,
//              recording which triangle owns each pixel (a visibility buffer); then each
//              visible pixel is shaded once, by its owner, and the finished tile is written out
//              (as 8-bit pixels when there is no supersampling).
//
// The frame's depth and colour therefore live only in per-thread tile buffers that stay in
// cache: no frame-sized buffer is cleared, and no separate resolve pass reads one back.
// The output equals the reference's because each pixel sees the same triangles in the same
// order with the same depth arithmetic, and is shaded by the same last depth-passing triangle
// with the same weights; it cannot depend on the thread count because a tile is one task.
#pragma once

#include <array>
#include <optional>

#include "shadelab/core/colour.h"
#include "shadelab/image/image.h"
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

// The front end of one object: its vertex stage, set-up and bins, into workspace.
template <class Shader>
void prepareMeshTiled(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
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

    StageTimer timer(target.stats.setupMs);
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
}

// What the back end draws of one object: its shader (material) and its front end's output.
template <class Shader>
struct TiledDraw {
    const Shader* shader;
    const TiledWorkspace* workspace;
};

// Where the back end writes finished tiles: encoded straight into image when it is non-null
// (one sample per pixel), else as linear samples into target.colour for the SSAA resolve.
struct TileOutput {
    Image* image = nullptr;
    bool srgb = false;
    Vec3 background;
};

// A visibility-buffer entry: the triangle that owns a pixel, the range that holds it and the
// object (index into the draws) it belongs to.
struct Owner {
    const TileTriangle* triangle;
    const BinnedRange* range;
    std::size_t object;
};

// One tile's depth, visibility and colour: per thread, reused for every tile it draws.
struct TileBuffers {
    float depth[kTileSize * kTileSize];
    Owner owner[kTileSize * kTileSize];
    Vec3 colour[kTileSize * kTileSize];
};

// The tile's depth buffer as rasterizeTriangle sees it (frame coordinates).
struct TileDepth {
    float* data;
    int x0, y0;
    float& at(int x, int y) { return data[(y - y0) * kTileSize + (x - x0)]; }
};

// The back end of a frame: every tile, with every object's triangles in draw order.
template <class Shader>
void drawTiles(const std::vector<TiledDraw<Shader>>& draws, FrameTarget& target,
               const TileOutput& output) {
    constexpr int K = Shader::kVaryingCount;
    StageTimer timer(target.stats.rasterMs);
    const TileGrid grid(target.width, target.height);
    std::vector<std::uint64_t> covered(grid.count(), 0), shaded(grid.count(), 0);
    parallelFor(grid.count(), target.threads, [&](int tile) {
        const int tx = (tile % grid.columns) * kTileSize, ty = (tile / grid.columns) * kTileSize;
        const PixelRect rect{tx, ty, std::min(tx + kTileSize, target.width),
                             std::min(ty + kTileSize, target.height)};
        const int rectWidth = rect.x1 - rect.x0;
        thread_local TileBuffers buffers;
        auto index = [&](int x, int y) { return (y - ty) * kTileSize + (x - tx); };
        // Only the rows of this tile are cleared: edge tiles are smaller.
        for (int y = rect.y0; y < rect.y1; ++y) {
            std::fill_n(buffers.depth + index(rect.x0, y), rectWidth, 1.0f);
            std::fill_n(buffers.owner + index(rect.x0, y), rectWidth, Owner{});
        }
        TileDepth depth{buffers.depth, tx, ty};
        for (std::size_t object = 0; object < draws.size(); ++object)
            for (const BinnedRange& range : draws[object].workspace->ranges)
                for (std::uint32_t i = range.binStart[tile]; i < range.binStart[tile + 1]; ++i) {
                    const TileTriangle& t = range.triangles[range.order[i]];
                    covered[tile] += rasterizeTriangle<false>(
                        t.setup, rect, depth, target.weights, [&](int x, int y, const float*) {
                            buffers.owner[index(x, y)] = {&t, &range, object};
                        });
                }

        // Shade each visible pixel once, by the triangle that owns it.
        auto interpolate = [&](const Owner& o, int x, int y, float* interpolated) {
            const TileTriangle& t = *o.triangle;
            std::int64_t e[3];
            float b[3], w[3];
            edgeValuesAt(t.setup, x, y, e);
            screenBarycentrics(t.setup, e, b);
            interpolationWeights(t.setup, b, target.weights, w);
            const float* store = t.clippedVaryings
                                     ? o.range->clippedVaryings.data()
                                     : draws[o.object].workspace->vertices.varyings.data();
            for (int v = 0; v < K; ++v)
                interpolated[v] = w[0] * store[t.varyingOffset[0] + v] +
                                  w[1] * store[t.varyingOffset[1] + v] +
                                  w[2] * store[t.varyingOffset[2] + v];
        };
        if constexpr (std::is_same_v<Shader, PhongShader>) {
            // Per-pixel lighting eight pixels at a time, whichever triangles of one object
            // (one material) they belong to.
            const IlluminateBatchFn illuminate = illuminateBatchForThisCpu();
            IlluminationBatch batch;
            int where[kBatchLanes];
            int lanes = 0;
            const Shader* batchShader = nullptr;
            auto flush = [&] {
                for (int l = lanes; l < kBatchLanes; ++l)  // idle lanes: any valid point
                    for (int c = 0; c < 3; ++c) {
                        batch.positionView[c][l] = batch.positionView[c][0];
                        batch.normalView[c][l] = batch.normalView[c][0];
                    }
                illuminate(*batchShader->lighting, *batchShader->material, batch);
                for (int l = 0; l < lanes; ++l)
                    buffers.colour[where[l]] = {batch.colour[0][l], batch.colour[1][l],
                                                batch.colour[2][l]};
                lanes = 0;
            };
            for (int y = rect.y0; y < rect.y1; ++y)
                for (int x = rect.x0; x < rect.x1; ++x) {
                    const int i = index(x, y);
                    const Owner& o = buffers.owner[i];
                    if (!o.triangle) {
                        buffers.colour[i] = output.background;
                        continue;
                    }
                    const Shader* shader = draws[o.object].shader;
                    if (lanes > 0 && shader != batchShader) flush();
                    batchShader = shader;
                    float v[K];
                    interpolate(o, x, y, v);
                    // The back face's flipped normal, as PhongShader::pixel (negation is exact).
                    float sign = o.triangle->backFace && shader->twoSided ? -1.0f : 1.0f;
                    for (int c = 0; c < 3; ++c) {
                        batch.positionView[c][lanes] = v[c];
                        batch.normalView[c][lanes] = sign * v[3 + c];
                    }
                    where[lanes++] = i;
                    if (lanes == kBatchLanes) flush();
                    ++shaded[tile];
                }
            if (lanes > 0) flush();
        } else {
            for (int y = rect.y0; y < rect.y1; ++y)
                for (int x = rect.x0; x < rect.x1; ++x) {
                    const int i = index(x, y);
                    const Owner& o = buffers.owner[i];
                    if (!o.triangle) {
                        buffers.colour[i] = output.background;
                        continue;
                    }
                    float interpolated[K > 0 ? K : 1];
                    interpolate(o, x, y, interpolated);
                    buffers.colour[i] = draws[o.object].shader->pixel(
                        interpolated, o.triangle->faceColour, o.triangle->backFace);
                    ++shaded[tile];
                }
        }

        // Write the finished tile out.
        for (int y = rect.y0; y < rect.y1; ++y) {
            const Vec3* row = buffers.colour + index(rect.x0, y);
            if (output.image) {
                std::uint8_t* out = output.image->at(rect.x0, y);
                for (int x = 0; x < rectWidth; ++x, out += 3)
                    encodePixel(row[x].x, row[x].y, row[x].z, output.srgb, out);
            } else {
                std::copy_n(
                    row, rectWidth,
                    target.colour.begin() + static_cast<std::size_t>(y) * target.width + rect.x0);
            }
        }
    });
    for (int tile = 0; tile < grid.count(); ++tile) {
        target.stats.pixelsCovered += covered[tile];
        target.stats.pixelsShaded += shaded[tile];
    }
}

}  // namespace shadelab::detail
