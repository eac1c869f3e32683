// The definition of drawTiles (back_end.h), for the files that instantiate it.
#pragma once

#include <emmintrin.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/core/parallel.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/render/tiled/back_end.h"
#include "shadelab/render/tiled/bins.h"
#include "shadelab/shading/illumination_batch.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

// Shaders whose pixels take their colour as the tile's coverage finds them (TileColourFn): a face
// colour or interpolated colour costs less to compute than to defer. The others light each
// visible pixel once, from a stream.
template <class Shader>
constexpr bool kShadedWhileCovered = Shader::kPixelStage != PixelStage::LitInStream;

constexpr std::uint32_t kStreamFlush = 1024;
constexpr std::uint32_t kStreamCapacity = kStreamFlush + kTileSize * kTileSize + 16;

// A LitInStream shader's pixels that passed and their K varyings, lit once more than
// kStreamFlush wait (a triangle adds at most a tile's pixels, and whole vectors are stored).
template <int K>
struct TileStreamBuffers {
    alignas(64) std::uint32_t pixel[kStreamCapacity];
    alignas(64) float varyings[K][kStreamCapacity];
};
template <>
struct TileStreamBuffers<0> {};

// One tile's depth, visibility and colours: per thread, reused for every tile it draws.
// kStreamVaryings: the varyings of a LitInStream shader's stream, else 0.
template <int kStreamVaryings>
struct TileBuffers {
    alignas(64) float depth[kTileSize * kTileSize];
    alignas(64) float colour[3][kTileSize * kTileSize];  // one plane a channel
    TileStreamBuffers<kStreamVaryings> stream;
    // Encoded pixels (TileWriter), and the 16 bytes the encoder may store after the last row.
    alignas(64) std::uint8_t bytes[kTileSize * kTileSize * 3 + 16];
};

template <class Shader>
void drawTiles(const std::vector<TiledDraw<Shader>>& draws, FrameTarget& target,
               const TileOutput& output) {
    constexpr int K = Shader::kVaryingCount;
    using Buffers = TileBuffers<kShadedWhileCovered<Shader> ? 0 : K>;
    StageTimer timer(target.stats.rasterMs);
    const TileGrid grid(target.width, target.height);
    const TileWriter writer(output, target);
    std::vector<std::uint64_t> covered(grid.count(), 0);
    parallelFor(grid.count(), target.threads, [&](int tile) {
        const int tx = (tile % grid.columns) * kTileSize, ty = (tile / grid.columns) * kTileSize;
        const PixelRect rect{tx, ty, std::min(tx + kTileSize, target.width),
                             std::min(ty + kTileSize, target.height)};
        const int rectWidth = rect.x1 - rect.x0;
        // The tile's entries over every bin: the triangles whose bounding boxes touch it.
        std::size_t entries = 0;
        for (const TiledDraw<Shader>& draw : draws)
            for (const BinnedRange& range : draw.workspace->ranges)
                entries += range.binStart[tile + 1] - range.binStart[tile];
        if (entries == 0) {
            writer.writeEmptyTile(rect);
            return;
        }
        // On the heap, made on a thread's first tile and left uninitialised: a thread_local
        // object would be part of every thread's static TLS block, which the C library clears
        // (and faults in) when it starts a thread. On one huge page (HugePageAllocator), not
        // some 150 pages of 4 KiB a thread.
        struct FreeBuffers {
            void operator()(Buffers* b) const { HugePageAllocator<Buffers>().deallocate(b, 1); }
        };
        thread_local std::unique_ptr<Buffers, FreeBuffers> ownBuffers;
        if (!ownBuffers) ownBuffers.reset(HugePageAllocator<Buffers>().allocate(1));
        Buffers& buffers = *ownBuffers;
        auto index = [&](int x, int y) { return (y - ty) * kTileSize + (x - tx); };
        // Only the rows of this tile are cleared: edge tiles are smaller.
        for (int y = rect.y0; y < rect.y1; ++y)
            std::fill_n(buffers.depth + index(rect.x0, y), rectWidth, 1.0f);
        // Calls visit(object, workspace, range, triangle) for the tile's triangles in draw
        // order. They are listed first, object by object and range by range, so that the
        // prefetches below run ahead across the bins: a dense mesh's tile gathers its triangles
        // from many short bins, and prefetching within each bin would leave the first records of
        // every one to miss.
        struct BinnedTriangle {
            const TileTriangle* triangle;
            const BinnedRange* range;
            std::size_t object;
        };
        thread_local std::vector<BinnedTriangle> listed;
        auto forEachBinnedTriangle = [&](auto&& visit) {
            listed.clear();
            // Room for them all at once: grown by doubling, a first frame's list would be copied
            // into fresh pages again and again.
            listed.reserve(entries);
            for (std::size_t object = 0; object < draws.size(); ++object) {
                const TriangleStore& store = draws[object].workspace->triangles;
                for (const BinnedRange& range : draws[object].workspace->ranges)
                    for (std::uint32_t i = range.binStart[tile], end = range.binStart[tile + 1];
                         i < end; ++i)
                        listed.push_back({&store[range.order[i]], &range, object});
            }
            const std::size_t count = listed.size();
            // The triangles were written by the front end in mesh order and are read here in
            // tile order, mostly from memory: ask for both cache lines of the record of a
            // triangle a few ahead and, once that record is in, for its vertices' varyings,
            // which the kernel reads first. The first records are asked for all at once, so
            // that their misses overlap.
            constexpr std::size_t kRecordsAhead = 16, kVaryingsAhead = 8;
            auto prefetchRecord = [&](std::size_t i) {
                const char* record = reinterpret_cast<const char*>(listed[i].triangle);
                __builtin_prefetch(record);
                __builtin_prefetch(record + sizeof(TileTriangle) - 1);
            };
            for (std::size_t i = 0; i < std::min(count, kRecordsAhead); ++i) prefetchRecord(i);
            for (std::size_t i = 0; i < count; ++i) {
                if (i + kRecordsAhead < count) prefetchRecord(i + kRecordsAhead);
                if constexpr (K > 0)
                    if (i + kVaryingsAhead < count) {
                        const BinnedTriangle& soon = listed[i + kVaryingsAhead];
                        const float* varyings = varyingsOf(*soon.triangle, *soon.range,
                                                           draws[soon.object].workspace->vertices);
                        for (int k = 0; k < 3; ++k)
                            __builtin_prefetch(varyings + soon.triangle->varyingOffset[k]);
                    }
                const BinnedTriangle& b = listed[i];
                visit(b.object, *draws[b.object].workspace, *b.range, *b.triangle);
            }
        };
        // Counted in locals: an increment through covered[tile] in the pixel loop is a store
        // the compiler cannot keep in a register.
        std::uint64_t coveredHere = 0;
        if constexpr (kShadedWhileCovered<Shader>) {
            // Each pixel that passes the depth test takes its colour at once, as in the
            // reference rasterizer. A face colour or interpolated colour is a few operations, so
            // colouring the pixels that a later triangle overdraws (few, on a closed mesh) costs
            // less than a visibility buffer's second pass over the tile.
            const TileColourTarget colourTarget{
                buffers.depth,
                {buffers.colour[0], buffers.colour[1], buffers.colour[2]},
                tx,
                ty,
                kTileSize};
            forEachBinnedTriangle([&](std::size_t object, const TiledWorkspace& workspace,
                                      const BinnedRange& range, const TileTriangle& t) {
                TriangleColours colours;
                if constexpr (Shader::kPixelStage == PixelStage::FaceColour) {
                    colours.constant = true;
                    for (int c = 0; c < 3; ++c) colours.constantColour[c] = t.faceColour[c];
                } else {
                    static_assert(Shader::kPixelStage == PixelStage::ColourVaryings);
                    // Shader::pixel: three of the varyings, chosen by the facing.
                    const float* varyings = varyingsOf(t, range, workspace.vertices) +
                                            draws[object].shader->colourVaryingOffset(t.backFace);
                    for (int k = 0; k < 3; ++k) colours.vertex[k] = varyings + t.varyingOffset[k];
                    colours.mode = target.weights;
                }
                coveredHere += rasterizeColourInTile(t.setup, rect, colourTarget, colours);
            });
            writer.writeColourPlanes(buffers.bytes, rect, buffers.depth, buffers.colour);
        } else {
            // LitInStream (Phong): the kernel appends each pixel that passes, with its
            // interpolated varyings, to a stream, lit where it lies in the order the pixels
            // passed (so a pixel that a later triangle overdraws takes the later colour),
            // whichever triangles of one object (one shader) they belong to.
            constexpr int kNegatedFrom = Shader::kNegatedVaryingsFrom;
            static_assert(kStreamKernelBuilt<K, kNegatedFrom>,
                          "instantiate the varyings kernels for this layout");
            PixelStream<K> stream{buffers.stream.pixel, {}, 0};
            for (int v = 0; v < K; ++v) stream.varyings[v] = buffers.stream.varyings[v];
            const TileStreamTarget<K> streamTarget{buffers.depth, tx, ty, kTileSize, &stream};
            std::size_t streamObject = 0;
            // Lit where the stream lies, each colour stored at its pixel in the stream's order.
            auto lightStream = [&] {
                VaryingStream<K> points{{},
                                        stream.pixel,
                                        stream.count,
                                        {buffers.colour[0], buffers.colour[1], buffers.colour[2]}};
                for (int v = 0; v < K; ++v) points.varyings[v] = stream.varyings[v];
                draws[streamObject].shader->lightStream(points);
                stream.count = 0;
            };
            forEachBinnedTriangle([&](std::size_t object, const TiledWorkspace& workspace,
                                      const BinnedRange& range, const TileTriangle& t) {
                if (stream.count > 0 && (object != streamObject || stream.count > kStreamFlush))
                    lightStream();
                streamObject = object;
                const float* varyings = varyingsOf(t, range, workspace.vertices);
                TriangleVaryings v;
                for (int k = 0; k < 3; ++k) v.vertex[k] = varyings + t.varyingOffset[k];
                v.mode = target.weights;
                v.negate = draws[object].shader->negatesVaryings(t.backFace);
                coveredHere +=
                    rasterizeVaryingsInTile<K, kNegatedFrom>(t.setup, rect, streamTarget, v);
            });
            if (stream.count > 0) lightStream();
            writer.writeColourPlanes(buffers.bytes, rect, buffers.depth, buffers.colour);
        }
        writer.finishTile(buffers.bytes, rect);
        covered[tile] = coveredHere;
    });
    for (int tile = 0; tile < grid.count(); ++tile) {
        target.stats.pixelsCovered += covered[tile];
        target.stats.pixelsShaded += covered[tile];  // each pixel is shaded as it passes
    }
}

}  // namespace shadelab::detail
