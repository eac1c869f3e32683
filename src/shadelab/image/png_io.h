// PNG reading and writing through libpng. Writing is atomic: the image goes to a temporary file
// in the destination's folder, which is renamed over the destination only once it is complete,
// so a failed or interrupted run leaves any previous file intact.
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

// Writes bytes to path atomically (temporary file + rename); throws Error(Output).
void writeFileAtomically(const std::string& path, const void* data, std::size_t size);

}  // namespace shadelab
