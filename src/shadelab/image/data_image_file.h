// Writing data images (depth, normals, object ids; render/data_images.h) as NumPy
// .npy arrays or PNG images, by the file's extension. Files are written by writeOutputFile
// (core/output_file.h), as the colour image is: "-" is standard output, links are followed,
// special files are written in place, a regular file is replaced atomically keeping its mode.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "shadelab/core/vec_math.h"

namespace shadelab {

enum class DataFileFormat {
    Npy,  // NumPy format 1.0, little-endian, C order: numpy.load reads it
    Png,
};

// The format of path by its extension, matched case-insensitively (.npy, .png). Throws
// Error(Usage) naming option ("--depth") and path for any other extension or none.
DataFileFormat dataFileFormatForPath(const std::string& path, std::string_view option);

// Depth (width x height, +infinity for the background). .npy: float32 of shape (height, width)
// as given, infinity kept. PNG: 16-bit grey, 0 for the background, else
// 1 + round((depth - nearPlane) / (farPlane - nearPlane) * 65534) clamped to 1..65535, with
// tEXt chunks "near" and "far" holding the range and "Description" the mapping.
void writeDepthFile(const std::string& path, DataFileFormat format, int width, int height,
                    const float* depth, float nearPlane, float farPlane);

// Unit normals ((0, 0, 0) for the background). .npy: float32 of shape (height, width, 3). PNG:
// 8-bit RGB of n * 0.5 + 0.5 per component, rounded; the background (0, 0, 0) is written black,
// which no unit normal gives.
void writeNormalFile(const std::string& path, DataFileFormat format, int width, int height,
                     const Vec3* normal);

// Object indices (-1 for the background). .npy: int32 of shape (height, width), -1 kept. PNG:
// 16-bit grey of index + 1, so 0 is the background; an index over 65534 is an Error(Limit).
void writeObjectIdFile(const std::string& path, DataFileFormat format, int width, int height,
                       const std::int32_t* objectId);

}  // namespace shadelab
