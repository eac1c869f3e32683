// PNG reading (libpng) and writing. The file is written by writeOutputFile (core/output_file.h):
// "-" is standard output, links are followed, special files are written in place, and a regular
// file is replaced atomically.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/image/image.h"

namespace shadelab {

// Rows of samples other than an Image's RGB: height rows of width pixels of channels samples
// (1 grey, 3 RGB, 4 RGBA) of bitDepth bits (8, or 16 stored big-endian as PNG wants), tightly
// packed; and tEXt chunks (keyword, Latin-1 text) written before the image data.
struct PngRaster {
    int width = 0, height = 0;
    const std::uint8_t* data = nullptr;
    int channels = 3;
    int bitDepth = 8;
    std::vector<std::pair<std::string, std::string>> text;

    std::size_t rowBytes() const {
        return static_cast<std::size_t>(width) * channels * (bitDepth / 8);
    }
    const std::uint8_t* row(int y) const { return data + static_cast<std::size_t>(y) * rowBytes(); }
};

// Throws Error(Output) naming the path when the file cannot be written. Compresses on up to
// `threads` threads (0: all cores); the file's bytes do not depend on the number. An image with
// an alpha plane is written as RGBA.
void writePng(const Image& image, const std::string& path, int threads = 0);
void writePng(const PngRaster& raster, const std::string& path, int threads = 0);

// Reads an 8-bit RGB or RGBA PNG (palette and grey expanded; a file's alpha channel into the
// image's alpha plane, the colour as stored). Throws
// Error(Input) naming the path on failure.
Image readPng(const std::string& path);

}  // namespace shadelab
