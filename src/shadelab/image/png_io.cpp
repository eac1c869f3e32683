// libpng encoder and decoder behind png_io.h, with atomic file replacement.
#include "shadelab/image/png_io.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "shadelab/core/error.h"

namespace shadelab {
namespace {

[[noreturn]] void failOutput(const std::string& path, const std::string& why) {
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
}

void appendToVector(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp) {}

void throwingPngError(png_structp png, png_const_charp message) {
    // libpng requires that an error handler does not return; longjmp back to the caller.
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    if (text) *text = message;
    png_longjmp(png, 1);
}

void ignorePngWarning(png_structp, png_const_charp) {}

std::vector<unsigned char> encodePng(const Image& image, const std::string& path) {
    std::vector<unsigned char> bytes;
    std::string why;
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &why, throwingPngError, ignorePngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) failOutput(path, "out of memory in the PNG encoder");
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        failOutput(path, why);
    }
    png_set_write_fn(png, &bytes, appendToVector, flushNothing);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Fast settings: rendered images compress well with the Sub filter, and encoding must not
    // dominate a headless render.
    png_set_compression_level(png, 2);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
        png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
}

}  // namespace

void writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
    std::string temp = path + ".tmp.XXXXXX";
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    int fd = mkstemp(name.data());
    if (fd < 0) failOutput(path, std::strerror(errno));
    const char* p = static_cast<const char*>(data);
    std::size_t left = size;
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            int err = errno;
            ::close(fd);
            std::remove(name.data());
            failOutput(path, std::strerror(err));
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    // mkstemp creates the file 0600; give it the usual permissions of a new file.
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    if (::close(fd) != 0) {
        int err = errno;
        std::remove(name.data());
        failOutput(path, std::strerror(err));
    }
    if (std::rename(name.data(), path.c_str()) != 0) {
        int err = errno;
        std::remove(name.data());
        failOutput(path, std::strerror(err));
    }
}

void writePng(const Image& image, const std::string& path) {
    std::vector<unsigned char> bytes = encodePng(image, path);
    writeFileAtomically(path, bytes.data(), bytes.size());
}

Image readPng(const std::string& path) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw Error(ErrorKind::Input, path + ": cannot read PNG: " + png.message);
    png.format = PNG_FORMAT_RGB;
    Image image(static_cast<int>(png.width), static_cast<int>(png.height));
    if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
        std::string why = png.message;
        png_image_free(&png);
        throw Error(ErrorKind::Input, path + ": cannot read PNG: " + why);
    }
    return image;
}

}  // namespace shadelab
