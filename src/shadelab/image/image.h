// Image: 8-bit RGB pixels, row 0 at the top, rows tightly packed, and an optional alpha plane.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"

namespace shadelab {

struct Image {
    int width = 0, height = 0;
    // width * height * 3 bytes, R G B. (Image(w, h) zeroes them; pixels.resize(n) leaves new ones
    // uninitialised, for the renderer, which writes every pixel.)
    std::vector<std::uint8_t, DefaultInitHugePageAllocator<std::uint8_t>> pixels;
    // Empty for an opaque image; else width * height bytes of straight (not premultiplied)
    // opacity, 255 opaque, written as a PNG's alpha channel.
    std::vector<std::uint8_t> alpha;

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0) {}
    std::uint8_t* at(int x, int y) {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    }
};

}  // namespace shadelab
