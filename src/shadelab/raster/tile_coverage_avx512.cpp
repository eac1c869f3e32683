// Tile coverage sixteen lanes at a time, for CPUs with AVX-512 (this file is compiled with
// -mavx512f -mavx512bw -mavx512dq -mavx512vl and without FMA; see tile_coverage_kernel.h): 4x4
// stamps for triangles at most eight pixels wide, where AVX2 takes two 4x2 stamps, so that a
// dense mesh's triangles of two to eight rows take half the groups, and AVX-512's compress
// packs the Phong pixels that pass.
#include "shadelab/raster/tile_coverage_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) std::uint64_t rasterizeColourInTileAvx512(const TriangleSetup& t,
                                                                   const PixelRect& clipRect,
                                                                   const TileColourTarget& target,
                                                                   const TriangleColours& colours) {
    return rasterizeColourLanes<16>(t, clipRect, target, colours);
}

template <int K, int kNegatedFrom>
__attribute__((flatten)) std::uint64_t rasterizeVaryingsInTileAvx512(
    const TriangleSetup& t, const PixelRect& clipRect, const TileStreamTarget<K>& target,
    const TriangleVaryings& varyings) {
    return rasterizeVaryingsLanes<16, K, kNegatedFrom>(t, clipRect, target, varyings);
}

// For each layout of kStreamKernelBuilt.
template std::uint64_t rasterizeVaryingsInTileAvx512<6, 3>(const TriangleSetup&, const PixelRect&,
                                                           const TileStreamTarget<6>&,
                                                           const TriangleVaryings&);
template std::uint64_t rasterizeVaryingsInTileAvx512<9, 6>(const TriangleSetup&, const PixelRect&,
                                                           const TileStreamTarget<9>&,
                                                           const TriangleVaryings&);

}  // namespace shadelab::detail
