// The tile encoder four pixels at a time, for any x86-64 CPU (see tile_encode_kernel.h).
#include "shadelab/raster/tile_encode_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) void encodeTileLinear8Sse2(const TilePlanes& planes, int width, int height,
                                                    std::uint32_t background, std::uint8_t* bytes,
                                                    int bytesStride) {
    encodeTileLinear8(planes, width, height, background, bytes, bytesStride);
}

}  // namespace shadelab::detail
