// The tile writer: a finished tile's colours, encoded into the image or stored as linear samples
// for the SSAA resolve.
#pragma once

#include <cstdint>

#include "shadelab/core/vec_math.h"
#include "shadelab/image/image.h"
#include "shadelab/raster/rasterizer.h"
#include "shadelab/render/frame_target.h"
#include "shadelab/render/tiled/bins.h"

namespace shadelab::detail {

// Where the back end writes finished tiles: encoded straight into image when it is non-null
// (one sample per pixel), else as linear samples into target.colour for the SSAA resolve.
struct TileOutput {
    Image* image = nullptr;
    bool srgb = false;
    Vec3 background;
};

// Writes a tile's finished colours where TileOutput says: encoded into a tile-sized byte buffer
// that stays in L1 and is copied to the image row by row (byte stores straight into the image
// alias everything, and miss), or as linear samples into target.colour.
class TileWriter {
public:
    TileWriter(const TileOutput& output, FrameTarget& target);

    // The tile's pixels from its depth and colour planes (kTileSize x kTileSize, from the tile's
    // corner): the colour where a triangle was drawn (depth below its cleared 1), else the
    // background. bytes: the tile's kTileSize x kTileSize x 3 buffer and 16 bytes of room after.
    void writeColourPlanes(std::uint8_t* bytes, const PixelRect& rect, const float* depth,
                           const float (&colour)[3][kTileSize * kTileSize]) const;
    // A tile no triangle touches, written out directly.
    void writeEmptyTile(const PixelRect& rect) const;
    // Copies the encoded tile in bytes to the image (nothing for linear samples).
    void finishTile(const std::uint8_t* bytes, const PixelRect& rect) const;

private:
    // Whether write() stores quantize() of each channel (8-bit output without the sRGB curve).
    bool encodesLinearBytes() const { return output_.image && !output_.srgb; }
    // (x, y) in frame coordinates; (tx, ty) the tile's corner.
    void write(std::uint8_t* bytes, int tx, int ty, int x, int y, float r, float g, float b) const;
    // n pixels of background from (x, y) on.
    void writeBackground(std::uint8_t* bytes, int tx, int ty, int x, int y, int n) const;

    const TileOutput& output_;
    FrameTarget& target_;
    std::uint8_t backgroundRow_[kTileSize * 3];  // a tile's row of encoded background
};

}  // namespace shadelab::detail
