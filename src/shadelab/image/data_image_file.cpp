// Data image files (data_image_file.h).
#include "shadelab/image/data_image_file.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the .npy writer stores the machine's floats and ints as little-endian");

// NumPy's format 1.0 (numpy.lib.format): the magic, the version, a little-endian 16-bit header
// length, then a Python dict literal padded with spaces and ended by a newline so that the data
// start at a multiple of 64 bytes; then the array's bytes in C order.
void writeNpy(const std::string& path, const char* descr, const std::string& shape,
              const void* data, std::size_t bytes) {
    std::string header =
        std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
    const std::size_t unpadded = 10 + header.size() + 1;
    header.append((64 - unpadded % 64) % 64, ' ');
    header += '\n';
    std::string head = "\x93NUMPY";
    head += static_cast<char>(1);
    head += static_cast<char>(0);
    head += static_cast<char>(header.size() & 0xff);
    head += static_cast<char>(header.size() >> 8);
    head += header;
    writeOutputFile(path, {{head.data(), head.size()}, {data, bytes}});
}

std::string shapeOf(int height, int width, int channels = 1) {
    std::string shape = "(" + std::to_string(height) + ", " + std::to_string(width);
    if (channels > 1) shape += ", " + std::to_string(channels);
    return shape + ")";
}

void storeBigEndian16(std::uint8_t* p, std::uint16_t v) {
    p[0] = static_cast<std::uint8_t>(v >> 8);
    p[1] = static_cast<std::uint8_t>(v);
}

}  // namespace

DataFileFormat dataFileFormatForPath(const std::string& path, std::string_view option) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".npy") return DataFileFormat::Npy;
    if (ext == ".png") return DataFileFormat::Png;
    throw Error(ErrorKind::Usage, path + ": " + std::string(option) +
                                      " writes .npy or .png files; cannot tell the format of '" +
                                      path + "' by its extension");
}

void writeDepthFile(const std::string& path, DataFileFormat format, int width, int height,
                    const float* depth, float nearPlane, float farPlane) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (format == DataFileFormat::Npy) {
        writeNpy(path, "<f4", shapeOf(height, width), depth, n * sizeof(float));
        return;
    }
    std::vector<std::uint8_t> samples(2 * n);
    const float scale = 65534.0f / (farPlane - nearPlane);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint16_t v = 0;
        if (std::isfinite(depth[i])) {
            float level = std::clamp((depth[i] - nearPlane) * scale, 0.0f, 65534.0f);
            v = static_cast<std::uint16_t>(1 + static_cast<int>(level + 0.5f));
        }
        storeBigEndian16(&samples[2 * i], v);
    }
    PngRaster raster{width, height, samples.data(), 1, 16, {}};
    raster.text = {{"Description",
                    "planar eye-space depth: 0 is the background; a value v from "
                    "1 to 65535 is the depth near + (v - 1) / 65534 * (far - near)"},
                   {"near", formatFloat(nearPlane)},
                   {"far", formatFloat(farPlane)}};
    writePng(raster, path);
}

void writeNormalFile(const std::string& path, DataFileFormat format, int width, int height,
                     const Vec3* normal) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    static_assert(sizeof(Vec3) == 3 * sizeof(float));
    if (format == DataFileFormat::Npy) {
        writeNpy(path, "<f4", shapeOf(height, width, 3), normal, n * sizeof(Vec3));
        return;
    }
    std::vector<std::uint8_t> rgb(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 v = normal[i];
        if (v == Vec3{}) continue;  // the background: black
        for (int c = 0; c < 3; ++c) rgb[3 * i + c] = quantize(v[c] * 0.5f + 0.5f);
    }
    writePng(PngRaster{width, height, rgb.data(), 3, 8, {}}, path);
}

void writeObjectIdFile(const std::string& path, DataFileFormat format, int width, int height,
                       const std::int32_t* objectId) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (format == DataFileFormat::Npy) {
        writeNpy(path, "<i4", shapeOf(height, width), objectId, n * sizeof(std::int32_t));
        return;
    }
    std::vector<std::uint8_t> samples(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        if (objectId[i] > 65534)
            throw Error(ErrorKind::Limit, path +
                                              ": a 16-bit PNG holds object ids up to 65534, not " +
                                              std::to_string(objectId[i]) + " (write .npy)");
        storeBigEndian16(&samples[2 * i], static_cast<std::uint16_t>(objectId[i] + 1));
    }
    PngRaster raster{width, height, samples.data(), 1, 16, {}};
    raster.text = {{"Description", "object index + 1 of the scene's objects; 0 is the background"}};
    writePng(raster, path);
}

}  // namespace shadelab
