// Tile coverage eight lanes at a time, for CPUs with AVX2 but not AVX-512 (this file is compiled
// with -mavx2 and without FMA; see tile_coverage_kernel.h).
#include "shadelab/raster/tile_coverage_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) std::uint64_t rasterizeColourInTileAvx2(const TriangleSetup& t,
                                                                 const PixelRect& clipRect,
                                                                 const TileColourTarget& target,
                                                                 const TriangleColours& colours) {
    return rasterizeColourLanes<8>(t, clipRect, target, colours);
}

__attribute__((flatten)) std::uint64_t rasterizeVaryingsInTileAvx2(
    const TriangleSetup& t, const PixelRect& clipRect, const TileStreamTarget& target,
    const TriangleVaryings& varyings) {
    return rasterizeVaryingsLanes<8>(t, clipRect, target, varyings);
}

}  // namespace shadelab::detail
