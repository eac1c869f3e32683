// The counting sort of a range's triangles into tile bins (see bins.h).
#include "shadelab/render/tiled/bins.h"

namespace shadelab::detail {

void binRange(BinnedRange& range, const TileGrid& grid) {
    std::vector<std::uint32_t>& start = range.binStart;
    for (int i = 0; i < grid.count(); ++i) start[i + 1] += start[i];
    range.order.resize(start[grid.count()]);
    thread_local std::vector<std::uint32_t> fill;
    fill.assign(start.begin(), start.end() - 1);
    std::uint32_t* const order = range.order.data();
    const BinnedRange::TileSpan* span = range.spans.data();
    for (const BinnedRange::Entry& entry : range.triangles) {
        const std::uint32_t i = entry.index;
        if (entry.tile != BinnedRange::kSeveralTiles) {
            order[fill[entry.tile]++] = i;
            continue;
        }
        const BinnedRange::TileSpan& tiles = *span++;
        for (int ty = tiles.row0; ty <= tiles.row1; ++ty)
            for (int tx = tiles.column0; tx <= tiles.column1; ++tx)
                order[fill[ty * grid.columns + tx]++] = i;
    }
}

}  // namespace shadelab::detail
