// Encoding a finished tile as 8-bit linear RGB: each pixel's colour planes quantised (quantize()
// of core/colour.h) where a triangle was drawn (depth below its cleared 1), else the
// background's bytes. The tiled pipeline's last pass over every tile it draws; with the rows
// packed by byte shuffles (AVX2, eight pixels a store) it is a fifth of the instructions of four
// 32-bit stores per four pixels (SSE2 has no byte shuffle).
#pragma once

#include <cstdint>

#include "shadelab/core/kernels.h"

namespace shadelab {

// A tile's planes as the tile kernels leave them (tile_coverage.h): depth and one float plane a
// channel, row-major with the given stride.
struct TilePlanes {
    const float* depth;
    const float* colour[3];
    int stride;
};

// Writes width x height pixels of planes, three bytes each, row y at bytes + y * bytesStride.
// background: the background's bytes as the word r | g << 8 | b << 16. Whole vectors are
// stored: up to 16 bytes after each row's last pixel may be overwritten, so the buffer needs 16
// bytes of room after its last row.
// (TileEncodeFn, core/kernels.h; kernels.tileEncode is the one for this CPU: AVX2 or SSE2.)

namespace detail {
void encodeTileLinear8Sse2(const TilePlanes&, int, int, std::uint32_t, std::uint8_t*, int);
void encodeTileLinear8Avx2(const TilePlanes&, int, int, std::uint32_t, std::uint8_t*, int);
}  // namespace detail

}  // namespace shadelab
