// The kernel table (core/kernels.h) follows the CPU and SHADELAB_ISA, which the ctest entries
// PortableKernels.* and Avx2Kernels.* set for this binary (tests/render/sources.cmake).
#include <gtest/gtest.h>

#include <string>

#include "shadelab/core/cpu_features.h"
#include "shadelab/core/kernels.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_encode.h"
#include "shadelab/render/vertex_lanes.h"
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {
namespace {

TEST(KernelTable, TakesTheInstructionSetThatTheCpuAndShadelabIsaAllow) {
    const std::string forced(forcedIsa());
    const bool avx2 = forced != "sse2" && __builtin_cpu_supports("avx2");
    const bool avx512 = forced != "sse2" && forced != "avx2" && __builtin_cpu_supports("avx512f");
    const bool avx512Coverage = avx512 && cpuHasAvx512Coverage();
    const std::string coverage = avx512Coverage ? "avx512" : avx2 ? "avx2" : "sse2";
    const std::string illumination = avx512 ? "avx512" : avx2 ? "avx2" : "sse2";
    EXPECT_EQ(kernels.coverageIsa, coverage);
    EXPECT_EQ(kernels.illuminationIsa, illumination);
    EXPECT_EQ(tileCoverageIsa(), coverage);
    EXPECT_EQ(illuminationBatchIsa(), illumination);
    if (forced == "sse2") {
        EXPECT_EQ(kernels.tileColour, detail::rasterizeColourInTileSse2);
        EXPECT_EQ(kernels.tileEncode, detail::encodeTileLinear8Sse2);
        EXPECT_EQ(kernels.illuminateStream, detail::illuminateStreamSse2);
        EXPECT_EQ(kernels.illuminateColouredStream, detail::illuminateColouredStreamSse2);
        EXPECT_EQ(kernels.tileVaryingsPositionColourNormal,
                  (detail::rasterizeVaryingsInTileSse2<9, 6>));
        EXPECT_EQ(kernels.vertexLanes, detail::vertexLanesSse2);
        EXPECT_EQ(kernels.gouraudLanes, detail::gouraudLanesSse2);
    }
    if (forced == "avx2" && avx2) {
        EXPECT_EQ(kernels.tileColour, detail::rasterizeColourInTileAvx2);
        EXPECT_EQ(kernels.illuminateBatch, detail::illuminateBatchAvx2);
        EXPECT_EQ(kernels.illuminateColouredStream, detail::illuminateColouredStreamAvx2);
        EXPECT_EQ(kernels.vertexLanes, detail::vertexLanesAvx2);
    }
}

}  // namespace
}  // namespace shadelab
