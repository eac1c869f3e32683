// The image writers of image_file.h: the format by extension, PPM, and JPEG through libjpeg.
#include "shadelab/image/image_file.h"

// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

[[noreturn]] void unknownFormat(const std::string& path, const std::string& what) {
    throw Error(
        ErrorKind::Usage,
        path + ": " + what + " (write .png, .ppm, .jpg or .jpeg, or give --format png|ppm|jpeg)");
}

// libjpeg reports an error by calling error_exit, which must not return: it jumps back to the
// encoder, which throws once libjpeg's state is released.
struct JpegErrorManager {
    jpeg_error_mgr base;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void onJpegError(j_common_ptr info) {
    auto* manager = reinterpret_cast<JpegErrorManager*>(info->err);
    (*info->err->format_message)(info, manager->message);
    std::longjmp(manager->jump, 1);
}

// Binary PPM (P6, maxval 255): the header, then the image's rows as they are.
void writePpm(const Image& image, const std::string& path) {
    const std::string header =
        "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    writeOutputFile(path,
                    {{header.data(), header.size()}, {image.pixels.data(), image.pixels.size()}});
}

// A baseline JPEG, encoded into libjpeg's own buffer and written from there.
void writeJpeg(const Image& image, const std::string& path, int quality) {
    jpeg_compress_struct info{};
    JpegErrorManager errors{};
    info.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = onJpegError;
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    // Nothing with a destructor lives between setjmp and a jump back to it.
    if (setjmp(errors.jump)) {
        jpeg_destroy_compress(&info);
        std::free(buffer);
        throw Error(ErrorKind::Output,
                    path + ": cannot write: the JPEG encoder failed: " + errors.message);
    }
    jpeg_create_compress(&info);
    jpeg_mem_dest(&info, &buffer, &size);
    info.image_width = static_cast<JDIMENSION>(image.width);
    info.image_height = static_cast<JDIMENSION>(image.height);
    info.input_components = 3;
    info.in_color_space = JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, std::clamp(quality, 1, 100), TRUE);
    jpeg_start_compress(&info, TRUE);
    while (info.next_scanline < info.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(image.at(0, static_cast<int>(info.next_scanline)));
        jpeg_write_scanlines(&info, &row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    // The buffer is libjpeg's (malloc), freed whether or not the file could be written.
    struct Free {
        void operator()(unsigned char* p) const { std::free(p); }
    };
    const std::unique_ptr<unsigned char, Free> owned(buffer);
    writeOutputFile(path, buffer, size);
}

}  // namespace

ImageFormat imageFormatForPath(const std::string& path, ImageFormat requested) {
    if (requested != ImageFormat::Auto) return requested;
    if (path == kStandardOutputPath) return ImageFormat::Png;
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".ppm") return ImageFormat::Ppm;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    // `-o /dev/stdout`, `-o /dev/null` or a FIFO: a stream, like "-", which PNG suits.
    if (ext.empty() && isStreamOutput(path)) return ImageFormat::Png;
    if (ext.empty()) unknownFormat(path, "no extension to tell the image format by");
    unknownFormat(path, "cannot write '" + ext + "' images");
}

void refuseAlphaUnlessPng(const std::string& path, ImageFormat format) {
    if (format == ImageFormat::Png || format == ImageFormat::Auto) return;
    throw Error(ErrorKind::Usage,
                path + ": --background with an opacity below 1 needs PNG; " +
                    (format == ImageFormat::Jpeg ? "JPEG" : "PPM") +
                    " has no alpha channel (use a .png name, or an opaque background)");
}

void writeImage(const Image& image, const std::string& path, ImageFormat format, int jpegQuality,
                int threads) {
    if (!image.alpha.empty()) refuseAlphaUnlessPng(path, format);
    switch (format) {
        case ImageFormat::Auto:
        case ImageFormat::Png:
            writePng(image, path, threads);
            return;
        case ImageFormat::Ppm:
            writePpm(image, path);
            return;
        case ImageFormat::Jpeg:
            writeJpeg(image, path, jpegQuality);
            return;
    }
}

}  // namespace shadelab
