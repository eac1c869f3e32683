// PNG reading (libpng) and writing. The file is written by writeOutputFile (core/output_file.h):
// "-" is standard output, links are followed, special files are written in place, and a regular
// file is replaced atomically.
#pragma once

#include <string>

#include "shadelab/image/image.h"

namespace shadelab {

// Throws Error(Output) naming the path when the file cannot be written. Compresses on up to
// `threads` threads (0: all cores); the file's bytes do not depend on the number.
void writePng(const Image& image, const std::string& path, int threads = 0);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped, palette and grey expanded). Throws
// Error(Input) naming the path on failure.
Image readPng(const std::string& path);

}  // namespace shadelab
