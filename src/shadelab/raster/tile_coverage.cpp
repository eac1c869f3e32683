// Run-time choice of the tile kernels: coverage (tile_coverage.h) and encoding (tile_encode.h).
#include "shadelab/raster/tile_coverage.h"

#include "shadelab/core/cpu_features.h"
#include "shadelab/raster/tile_encode.h"

namespace shadelab {

TileColourFn tileColourForThisCpu() {
    if (useAvx512CoverageKernels()) return detail::rasterizeColourInTileAvx512;
    return useAvx2Kernels() ? detail::rasterizeColourInTileAvx2 : detail::rasterizeColourInTileSse2;
}

template <int K, int kNegatedFrom>
TileVaryingsFn<K, kNegatedFrom> tileVaryingsForThisCpu() {
    if (useAvx512CoverageKernels()) return detail::rasterizeVaryingsInTileAvx512<K, kNegatedFrom>;
    return useAvx2Kernels() ? detail::rasterizeVaryingsInTileAvx2<K, kNegatedFrom>
                            : detail::rasterizeVaryingsInTileSse2<K, kNegatedFrom>;
}
template TileVaryingsFn<6, 3> tileVaryingsForThisCpu<6, 3>();

const char* tileCoverageIsa() {
    if (useAvx512CoverageKernels()) return "avx512";
    return useAvx2Kernels() ? "avx2" : "sse2";
}

TileEncodeFn tileEncodeForThisCpu() {
    return useAvx2Kernels() ? detail::encodeTileLinear8Avx2 : detail::encodeTileLinear8Sse2;
}

}  // namespace shadelab
