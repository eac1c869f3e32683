// Fills the kernel table (core/kernels.h) once, from the CPU's features and SHADELAB_ISA.
#include "shadelab/core/kernels.h"

#include "shadelab/core/cpu_features.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_encode.h"
#include "shadelab/render/vertex_lanes.h"
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {
namespace {

// AVX-512 where it exists: the faster on the benchmarks' machine (bench/README.md). Timing the
// variants at start-up was tried and dropped: on a shared machine the choice flipped from one
// process to the next.
Kernels chooseKernels() {
#if !defined(__x86_64__) && !defined(__i386__)
    // One kernel set elsewhere: the portable sources (the *_sse2 files), which WebAssembly builds
    // with SIMD128 through Emscripten's SSE2 headers; the AVX2 and AVX-512 ones are not built.
    Kernels k;
    k.tileColour = detail::rasterizeColourInTileSse2;
    k.tileVaryingsPositionNormal = detail::rasterizeVaryingsInTileSse2<6, 3>;
    k.tileVaryingsPositionColourNormal = detail::rasterizeVaryingsInTileSse2<9, 6>;
    k.coverageIsa = "sse2";
    k.tileEncode = detail::encodeTileLinear8Sse2;
    k.illuminateBatch = detail::illuminateBatchSse2;
    k.illuminateStream = detail::illuminateStreamSse2;
    k.illuminateColouredStream = detail::illuminateColouredStreamSse2;
    k.illuminationIsa = "sse2";
    k.vertexLanes = detail::vertexLanesSse2;
    k.gouraudLanes = detail::gouraudLanesSse2;
    return k;
#else
    // The table is filled before other constructors run, possibly before the one that reads the
    // CPU's features for __builtin_cpu_supports.
    __builtin_cpu_init();
    Kernels k;
    const bool avx2 = useAvx2Kernels();
    if (useAvx512CoverageKernels()) {
        k.tileColour = detail::rasterizeColourInTileAvx512;
        k.tileVaryingsPositionNormal = detail::rasterizeVaryingsInTileAvx512<6, 3>;
        k.tileVaryingsPositionColourNormal = detail::rasterizeVaryingsInTileAvx512<9, 6>;
        k.coverageIsa = "avx512";
    } else {
        k.tileColour = avx2 ? detail::rasterizeColourInTileAvx2 : detail::rasterizeColourInTileSse2;
        k.tileVaryingsPositionNormal = avx2 ? detail::rasterizeVaryingsInTileAvx2<6, 3>
                                            : detail::rasterizeVaryingsInTileSse2<6, 3>;
        k.tileVaryingsPositionColourNormal = avx2 ? detail::rasterizeVaryingsInTileAvx2<9, 6>
                                                  : detail::rasterizeVaryingsInTileSse2<9, 6>;
        k.coverageIsa = avx2 ? "avx2" : "sse2";
    }
    k.tileEncode = avx2 ? detail::encodeTileLinear8Avx2 : detail::encodeTileLinear8Sse2;
    if (useAvx512Kernels()) {
        k.illuminateBatch = detail::illuminateBatchAvx512;
        k.illuminateStream = detail::illuminateStreamAvx512;
        k.illuminateColouredStream = detail::illuminateColouredStreamAvx512;
        k.illuminationIsa = "avx512";
        k.vertexLanes = detail::vertexLanesAvx512;
        k.gouraudLanes = detail::gouraudLanesAvx512;
    } else {
        k.illuminateBatch = avx2 ? detail::illuminateBatchAvx2 : detail::illuminateBatchSse2;
        k.illuminateStream = avx2 ? detail::illuminateStreamAvx2 : detail::illuminateStreamSse2;
        k.illuminateColouredStream =
            avx2 ? detail::illuminateColouredStreamAvx2 : detail::illuminateColouredStreamSse2;
        k.illuminationIsa = avx2 ? "avx2" : "sse2";
        k.vertexLanes = avx2 ? detail::vertexLanesAvx2 : detail::vertexLanesSse2;
        k.gouraudLanes = avx2 ? detail::gouraudLanesAvx2 : detail::gouraudLanesSse2;
    }
    return k;
#endif
}

}  // namespace

__attribute__((init_priority(101))) const Kernels kernels = chooseKernels();

const char* tileCoverageIsa() { return kernels.coverageIsa; }
const char* illuminationBatchIsa() { return kernels.illuminationIsa; }

}  // namespace shadelab
