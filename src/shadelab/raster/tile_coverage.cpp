// Run-time choice of the tile kernels: coverage (tile_coverage.h) and encoding (tile_encode.h).
#include "shadelab/raster/tile_coverage.h"

#include "shadelab/core/cpu_features.h"
#include "shadelab/raster/tile_encode.h"

namespace shadelab {

TileColourFn tileColourForThisCpu() {
    return useAvx2Kernels() ? detail::rasterizeColourInTileAvx2 : detail::rasterizeColourInTileSse2;
}

TileVaryingsFn tileVaryingsForThisCpu() {
    return useAvx2Kernels() ? detail::rasterizeVaryingsInTileAvx2
                            : detail::rasterizeVaryingsInTileSse2;
}

TileEncodeFn tileEncodeForThisCpu() {
    return useAvx2Kernels() ? detail::encodeTileLinear8Avx2 : detail::encodeTileLinear8Sse2;
}

}  // namespace shadelab
