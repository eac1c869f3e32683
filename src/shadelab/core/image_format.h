// The file formats an image can be written in: the vocabulary that the scene's [output] table
// (scene/) and the image writers (image/) share.
#pragma once

namespace shadelab {

// Auto: from the output path's extension (PNG for "-", standard output).
enum class ImageFormat { Auto, Png, Ppm, Jpeg };

}  // namespace shadelab
