// The tile encoder eight pixels at a time, for CPUs with AVX2 (compiled with -mavx2; see
// tile_encode_kernel.h).
#include "shadelab/raster/tile_encode_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) void encodeTileLinear8Avx2(const TilePlanes& planes, int width, int height,
                                                    std::uint32_t background, std::uint8_t* bytes,
                                                    int bytesStride) {
    encodeTileLinear8(planes, width, height, background, bytes, bytesStride);
}

}  // namespace shadelab::detail
