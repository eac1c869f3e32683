// Run-time choice of the tile coverage (see tile_coverage.h).
#include "shadelab/raster/tile_coverage.h"

#include <cstdlib>
#include <string_view>

namespace shadelab {

TileCoverageFn tileCoverageForThisCpu() {
#if defined(__x86_64__) || defined(__i386__)
    const char* forced = std::getenv("SHADELAB_ISA");
    if (std::string_view(forced ? forced : "") != "sse2" && __builtin_cpu_supports("avx2"))
        return detail::rasterizeCoverageInTileAvx2;
#endif
    return detail::rasterizeCoverageInTileSse2;
}

}  // namespace shadelab
