// Writing an image in the format its path asks for: PNG (png_io.h), binary PPM (P6) or JPEG
// (libjpeg-turbo). The file is written by writeOutputFile (core/output_file.h), so "-" is
// standard output and links and special files are handled as there.
#pragma once

#include <string>

#include "shadelab/core/image_format.h"
#include "shadelab/image/image.h"

namespace shadelab {

// The format to write path in: requested, unless it is Auto; then the extension's, matched
// case-insensitively (.png, .ppm, .jpg, .jpeg); PNG for "-" and for a stream without an
// extension (isStreamOutput: /dev/stdout, /dev/null, a FIFO). Throws Error(Usage) naming the path
// for any other extension or none.
ImageFormat imageFormatForPath(const std::string& path, ImageFormat requested);

// Throws Error(Usage) naming path, the option and the format when format cannot hold
// an alpha channel (JPEG, PPM): an image with one is PNG only.
void refuseAlphaUnlessPng(const std::string& path, ImageFormat format);

// Writes image to path in format (not Auto); an image with an alpha plane only as PNG (else
// refuseAlphaUnlessPng's error); jpegQuality (1 to 100) is libjpeg's quality
// scale. PNG is compressed on up to threads threads (0: all cores). Throws Error(Output) naming
// the path when the file cannot be written.
void writeImage(const Image& image, const std::string& path, ImageFormat format, int jpegQuality,
                int threads = 0);

}  // namespace shadelab
