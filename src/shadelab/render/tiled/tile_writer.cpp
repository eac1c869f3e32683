// Writing finished tiles (see tile_writer.h).
#include "shadelab/render/tiled/tile_writer.h"

#include <emmintrin.h>

#include <algorithm>
#include <cstring>

#include "shadelab/core/colour.h"
#include "shadelab/raster/tile_encode.h"
#include "shadelab/render/tiled/streaming_store.h"

namespace shadelab::detail {

TileWriter::TileWriter(const TileOutput& output, FrameTarget& target)
    : output_(output), target_(target) {
    for (int x = 0; x < kTileSize; ++x)
        encodePixel(output.background.x, output.background.y, output.background.z, output.srgb,
                    backgroundRow_ + 3 * x);
}

void TileWriter::write(std::uint8_t* bytes, int tx, int ty, int x, int y, float r, float g,
                       float b) const {
    if (output_.image)
        encodePixel(r, g, b, output_.srgb, bytes + ((y - ty) * kTileSize + (x - tx)) * 3);
    else
        target_.colour[static_cast<std::size_t>(y) * target_.width + x] = {r, g, b};
}

void TileWriter::writeBackground(std::uint8_t* bytes, int tx, int ty, int x, int y, int n) const {
    if (output_.image) {
        std::uint8_t* out = bytes + ((y - ty) * kTileSize + (x - tx)) * 3;
        std::memcpy(out, backgroundRow_, static_cast<std::size_t>(n) * 3);
    } else {
        std::fill_n(target_.colour.begin() + static_cast<std::ptrdiff_t>(y) * target_.width + x, n,
                    output_.background);
    }
}

void TileWriter::writeColourPlanes(std::uint8_t* bytes, const PixelRect& rect, const float* depth,
                                   const float (&colour)[3][kTileSize * kTileSize]) const {
    const int tx = rect.x0, ty = rect.y0;
    if (encodesLinearBytes()) {
        const std::uint32_t background =
            backgroundRow_[0] | (backgroundRow_[1] << 8) | (backgroundRow_[2] << 16);
        kernels.tileEncode(TilePlanes{depth, {colour[0], colour[1], colour[2]}, kTileSize},
                           rect.x1 - rect.x0, rect.y1 - rect.y0, background, bytes, kTileSize * 3);
        return;
    }
    for (int y = rect.y0; y < rect.y1; ++y) {
        const int row = (y - ty) * kTileSize;
        for (int x = 0; x < rect.x1 - rect.x0; ++x) {
            const int i = row + x;
            if (depth[i] < 1.0f)
                write(bytes, tx, ty, tx + x, y, colour[0][i], colour[1][i], colour[2][i]);
            else
                writeBackground(bytes, tx, ty, tx + x, y, 1);
        }
    }
}

void TileWriter::writeEmptyTile(const PixelRect& rect) const {
    const std::size_t rowBytes = static_cast<std::size_t>(rect.x1 - rect.x0) * 3;
    for (int y = rect.y0; y < rect.y1; ++y) {
        if (output_.image)
            streamCopy(output_.image->at(rect.x0, y), backgroundRow_, rowBytes);
        else
            writeBackground(nullptr, rect.x0, rect.y0, rect.x0, y, rect.x1 - rect.x0);
    }
    if (output_.image) _mm_sfence();  // ordered before the tile's task ends
}

// The image is written once per frame and not read back by the renderer: its rows go out with
// streaming stores where they are 16-byte aligned (whole tiles of a width that is a multiple of
// 16, as 1920).
void TileWriter::finishTile(const std::uint8_t* bytes, const PixelRect& rect) const {
    if (!output_.image) return;
    const std::size_t rowBytes = static_cast<std::size_t>(rect.x1 - rect.x0) * 3;
    for (int y = rect.y0; y < rect.y1; ++y)
        streamCopy(output_.image->at(rect.x0, y), bytes + (y - rect.y0) * kTileSize * 3, rowBytes);
    _mm_sfence();  // the streaming stores are ordered before the tile's task ends
}

}  // namespace shadelab::detail
