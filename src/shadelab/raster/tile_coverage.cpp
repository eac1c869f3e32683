// Run-time choice of the tile kernels: coverage (tile_coverage.h) and encoding (tile_encode.h).
#include "shadelab/raster/tile_coverage.h"

#include <cstdlib>
#include <string_view>

#include "shadelab/raster/tile_encode.h"

namespace shadelab {

namespace {

bool useAvx2() {
#if defined(__x86_64__) || defined(__i386__)
    const char* forced = std::getenv("SHADELAB_ISA");
    return std::string_view(forced ? forced : "") != "sse2" && __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

}  // namespace

TileColourFn tileColourForThisCpu() {
    return useAvx2() ? detail::rasterizeColourInTileAvx2 : detail::rasterizeColourInTileSse2;
}

TileVaryingsFn tileVaryingsForThisCpu() {
    return useAvx2() ? detail::rasterizeVaryingsInTileAvx2 : detail::rasterizeVaryingsInTileSse2;
}

TileEncodeFn tileEncodeForThisCpu() {
    return useAvx2() ? detail::encodeTileLinear8Avx2 : detail::encodeTileLinear8Sse2;
}

}  // namespace shadelab
