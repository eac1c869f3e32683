// The bins: the tile grid, and one range's triangles sorted by the tiles they touch, in
// submission order within each tile.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/raster/rasterizer.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/tiled/triangle_store.h"

namespace shadelab::detail {

// 128 pixels a side: a thread's depth, colour and stream buffers (about 800 KB) stay in its L2
// cache, and there are few tiles to set up and write out and few triangles that straddle two.
constexpr int kTileSize = 128;
constexpr unsigned kTileShift = 7;
static_assert(kTileSize == 1 << kTileShift);

struct TileGrid {
    int columns, rows;
    TileGrid(int width, int height)
        : columns((width + kTileSize - 1) / kTileSize),
          rows((height + kTileSize - 1) / kTileSize) {}
    int count() const { return columns * rows; }
};

// One range of triangles after the front end: the store indices of its triangles in submission
// order, and its tile bins in compressed rows: the triangles of tile t are
// store[order[binStart[t] .. binStart[t + 1])].
// Each range is set up by one thread, which appends to its vectors and counts into its counters:
// aligned to a cache line, so that no two threads' ranges share one wherever the heap puts them.
struct alignas(64) BinnedRange {
    static constexpr std::uint32_t kSeveralTiles = ~std::uint32_t{0};

    // A triangle of the range: its store index, and its one tile or kSeveralTiles. Most
    // triangles of a dense mesh lie in one tile, and binRange then reads these eight bytes for
    // it instead of its record again.
    struct Entry {
        std::uint32_t index, tile;
    };
    // The tiles of a triangle in several, first to last column and row, one for each entry of
    // kSeveralTiles in order: kept here because the records, just streamed out to memory, would
    // miss the cache when binRange read them.
    struct TileSpan {
        std::uint16_t column0, row0, column1, row1;
    };
    std::vector<Entry> triangles;
    std::vector<TileSpan> spans;
    std::vector<float> clippedVaryings;
    // Counted as the triangles are appended (countTiles), then prefix sums (binRange).
    std::vector<std::uint32_t> binStart;
    HugeVector<std::uint32_t> order;
    SetupCounters counters;

    // Empties the range for a new frame.
    void clear(const TileGrid& grid) {
        triangles.clear();
        spans.clear();
        clippedVaryings.clear();
        binStart.assign(grid.count() + 1, 0);
        counters = {};
    }
    // Counts the tiles that bounds (within the viewport, so non-negative: the divisions are
    // shifts) touch, and returns the one tile or kSeveralTiles. Inlined into the set-up loop.
    __attribute__((always_inline)) std::uint32_t countTiles(const PixelRect& bounds,
                                                            const TileGrid& grid) {
        const unsigned tx0 = static_cast<unsigned>(bounds.x0) >> kTileShift;
        const unsigned tx1 = static_cast<unsigned>(bounds.x1 - 1) >> kTileShift;
        const unsigned ty0 = static_cast<unsigned>(bounds.y0) >> kTileShift;
        const unsigned ty1 = static_cast<unsigned>(bounds.y1 - 1) >> kTileShift;
        const auto columns = static_cast<unsigned>(grid.columns);
        if (tx0 == tx1 && ty0 == ty1) {
            const std::uint32_t tile = ty0 * columns + tx0;
            ++binStart[tile + 1];
            return tile;
        }
        for (unsigned ty = ty0; ty <= ty1; ++ty)
            for (unsigned tx = tx0; tx <= tx1; ++tx) ++binStart[ty * columns + tx + 1];
        // Under 2^16: kMaxImageSide samples times SSAA 16 at most is 2048 tiles a side.
        static_assert(kMaxImageSide * 16 / kTileSize < 0x10000);
        spans.push_back({static_cast<std::uint16_t>(tx0), static_cast<std::uint16_t>(ty0),
                         static_cast<std::uint16_t>(tx1), static_cast<std::uint16_t>(ty1)});
        return kSeveralTiles;
    }
    // Appends a triangle in tile (countTiles') to the range, taking a new block of the store
    // when the last is full.
    TileTriangle& append(TriangleStore& store, std::uint32_t tile) {
        std::uint32_t index =
            triangles.empty() || (triangles.back().index + 1) % TriangleStore::kBlockTriangles == 0
                ? store.takeBlock()
                : triangles.back().index + 1;
        triangles.push_back({index, tile});
        return store[index];
    }
};

// Where a record's vertices' varyings lie (at varyingOffset from there): in the range's own store
// for the pieces of a clipped triangle, else in the vertex stage's output.
inline const float* varyingsOf(const TileTriangle& t, const BinnedRange& range,
                               const VertexStageOutput& vertices) {
    return t.clippedVaryings ? range.clippedVaryings.data() : vertices.varyings.data();
}

// A counting sort by tile, which keeps each tile's triangles in submission order: the counts
// made as the triangles were appended (countTiles) to bin starts, then the store indices into
// their bins.
void binRange(BinnedRange& range, const TileGrid& grid);

}  // namespace shadelab::detail
