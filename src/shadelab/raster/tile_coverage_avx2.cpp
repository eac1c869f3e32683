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

template <int K, int kNegatedFrom>
__attribute__((flatten)) std::uint64_t rasterizeVaryingsInTileAvx2(
    const TriangleSetup& t, const PixelRect& clipRect, const TileStreamTarget<K>& target,
    const TriangleVaryings& varyings) {
    return rasterizeVaryingsLanes<8, K, kNegatedFrom>(t, clipRect, target, varyings);
}

// For each layout of kStreamKernelBuilt.
template std::uint64_t rasterizeVaryingsInTileAvx2<6, 3>(const TriangleSetup&, const PixelRect&,
                                                         const TileStreamTarget<6>&,
                                                         const TriangleVaryings&);
template std::uint64_t rasterizeVaryingsInTileAvx2<9, 6>(const TriangleSetup&, const PixelRect&,
                                                         const TileStreamTarget<9>&,
                                                         const TriangleVaryings&);

}  // namespace shadelab::detail
