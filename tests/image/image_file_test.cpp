// The output formats (issue 20): PNG, PPM and JPEG by the path's extension or --format, each
// decoded back by an independent reader (libpng, a P6 parser here, libjpeg); an unknown
// extension is a usage error that writes nothing.
#include "shadelab/image/image_file.h"

#include <gtest/gtest.h>

// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "robustness/cli_process.h"
#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::readWholeFile;
using testing::runCli;
using testing::ScratchDir;

// A P6 file with maxval 255, parsed as the Netpbm specification says (whitespace after the
// magic number, the width, the height and the maxval; no comments, which the writer never
// writes).
Image parsePpm(const std::string& bytes) {
    std::istringstream in(bytes);
    std::string magic;
    int width = 0, height = 0, maxval = 0;
    in >> magic >> width >> height >> maxval;
    EXPECT_EQ(magic, "P6");
    EXPECT_EQ(maxval, 255);
    in.get();  // the one whitespace byte before the pixels
    Image image(width, height);
    in.read(reinterpret_cast<char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
    EXPECT_EQ(in.gcount(), static_cast<std::streamsize>(image.pixels.size()));
    EXPECT_EQ(in.peek(), std::char_traits<char>::eof()) << "bytes after the pixels";
    return image;
}

Image decodeJpeg(const std::string& bytes) {
    jpeg_decompress_struct info{};
    jpeg_error_mgr errors{};
    info.err = jpeg_std_error(&errors);  // a corrupt file exits the test binary: it fails
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
                 static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    info.out_color_space = JCS_RGB;
    jpeg_start_decompress(&info);
    Image image(static_cast<int>(info.output_width), static_cast<int>(info.output_height));
    while (info.output_scanline < info.output_height) {
        JSAMPROW row = image.at(0, static_cast<int>(info.output_scanline));
        jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    return image;
}

bool startsWith(const std::string& bytes, const std::string& prefix) {
    return bytes.rfind(prefix, 0) == 0;
}
const std::string kPngSignature = "\x89PNG\r\n\x1a\n";
const std::string kJpegStart = "\xff\xd8\xff";

TEST(ImageFile, TheFormatComesFromTheExtensionInAnyCase) {
    for (const char* path : {"a.png", "dir.d/A.PNG", "x.Png"})
        EXPECT_EQ(imageFormatForPath(path, ImageFormat::Auto), ImageFormat::Png) << path;
    for (const char* path : {"a.ppm", "A.PPM"})
        EXPECT_EQ(imageFormatForPath(path, ImageFormat::Auto), ImageFormat::Ppm) << path;
    for (const char* path : {"a.jpg", "a.JPG", "a.jpeg", "a.JPEG"})
        EXPECT_EQ(imageFormatForPath(path, ImageFormat::Auto), ImageFormat::Jpeg) << path;
    EXPECT_EQ(imageFormatForPath("-", ImageFormat::Auto), ImageFormat::Png);
    EXPECT_EQ(imageFormatForPath("/dev/null", ImageFormat::Auto), ImageFormat::Png);
    EXPECT_EQ(imageFormatForPath("-", ImageFormat::Jpeg), ImageFormat::Jpeg);
    EXPECT_EQ(imageFormatForPath("a.png", ImageFormat::Ppm), ImageFormat::Ppm);
    EXPECT_EQ(imageFormatForPath("x.exr", ImageFormat::Png), ImageFormat::Png);
}

TEST(ImageFile, AnUnknownOrMissingExtensionIsAUsageErrorNamingThePath) {
    for (const std::string path : {"x.exr", "x", "out.png.bak", "dir.png/x"}) {
        try {
            imageFormatForPath(path, ImageFormat::Auto);
            ADD_FAILURE() << path << ": no error";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Usage);
            EXPECT_TRUE(startsWith(e.what(), path + ": ")) << e.what();
        }
    }
}

class ImageFileCli : public ::testing::Test {
protected:
    ScratchDir scratch_{::testing::UnitTest::GetInstance()->current_test_info()->name()};

    CliRun render(std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "sphere:16:32", "--size", "61x47"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runCli(args, scratch_.path());
    }
    // The files the child wrote, besides its captured output.
    std::vector<std::string> writtenFiles() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(scratch_.path())) {
            std::string name = entry.path().filename().string();
            if (name != "child.stdout" && name != "child.stderr") names.push_back(name);
        }
        return names;
    }
};

TEST_F(ImageFileCli, EachFormatDecodesBackToTheRenderedPixels) {
    ASSERT_EQ(render({"-o", scratch_.file("a.png")}).exitCode, 0);
    ASSERT_EQ(render({"-o", scratch_.file("a.PPM")}).exitCode, 0);
    ASSERT_EQ(render({"-o", scratch_.file("a.jpg")}).exitCode, 0);
    const Image png = readPng(scratch_.file("a.png"));
    const std::string ppmBytes = readWholeFile(scratch_.path() / "a.PPM");
    ASSERT_TRUE(startsWith(ppmBytes, "P6\n61 47\n255\n"));
    const Image ppm = parsePpm(ppmBytes);
    EXPECT_TRUE(ppm.pixels == png.pixels);
    const std::string jpegBytes = readWholeFile(scratch_.path() / "a.jpg");
    ASSERT_TRUE(startsWith(jpegBytes, kJpegStart));
    const Image jpeg = decodeJpeg(jpegBytes);
    ASSERT_EQ(jpeg.width, png.width);
    ASSERT_EQ(jpeg.height, png.height);
    // Quality 90 with 4:2:0 chroma: on a shaded sphere, on black, a mean error of a few levels
    // out of 255; the largest errors are at the silhouette, where chroma is halved.
    double sum = 0;
    for (std::size_t i = 0; i < png.pixels.size(); ++i)
        sum += std::abs(int(jpeg.pixels[i]) - int(png.pixels[i]));
    const double mean = sum / static_cast<double>(png.pixels.size());
    EXPECT_LT(mean, 2.0);
    EXPECT_GT(mean, 0.0) << "a JPEG is not lossless: these were not JPEG's pixels";
}

TEST_F(ImageFileCli, QualityTradesSizeForFidelity) {
    ASSERT_EQ(render({"--quality", "10", "-o", scratch_.file("low.jpg")}).exitCode, 0);
    ASSERT_EQ(render({"--quality", "100", "-o", scratch_.file("high.jpg")}).exitCode, 0);
    EXPECT_LT(fs::file_size(scratch_.path() / "low.jpg"),
              fs::file_size(scratch_.path() / "high.jpg"));
    CliRun bad = render({"--quality", "101", "-o", scratch_.file("bad.jpg")});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--quality: must be from 1 to 100"), std::string::npos) << bad.err;
}

TEST_F(ImageFileCli, StandardOutputIsPngUnlessFormatSaysOtherwise) {
    CliRun png = render({"-o", "-"});
    EXPECT_EQ(png.exitCode, 0) << png.err;
    EXPECT_TRUE(startsWith(png.out, kPngSignature));
    CliRun ppm = render({"--format", "ppm", "-o", "-"});
    EXPECT_EQ(ppm.exitCode, 0) << ppm.err;
    EXPECT_TRUE(parsePpm(ppm.out).pixels == readPng(scratch_.write("out.png", png.out)).pixels);
    CliRun jpeg = render({"--format", "jpeg", "-o", "-"});
    EXPECT_EQ(jpeg.exitCode, 0) << jpeg.err;
    EXPECT_TRUE(startsWith(jpeg.out, kJpegStart));
}

TEST_F(ImageFileCli, FormatOverridesTheExtension) {
    ASSERT_EQ(render({"--format", "jpeg", "-o", scratch_.file("a.png")}).exitCode, 0);
    EXPECT_TRUE(startsWith(readWholeFile(scratch_.path() / "a.png"), kJpegStart));
    ASSERT_EQ(render({"--format", "png", "-o", scratch_.file("noextension")}).exitCode, 0);
    EXPECT_TRUE(startsWith(readWholeFile(scratch_.path() / "noextension"), kPngSignature));
}

TEST_F(ImageFileCli, AnUnknownExtensionExits2NamingTheFileAndWritesNothing) {
    for (const std::string name : {"x.exr", "x"}) {
        const std::string path = scratch_.file(name);
        CliRun r = render({"-o", path});
        EXPECT_EQ(r.exitCode, 2) << name;
        EXPECT_TRUE(startsWith(r.err, "shadelab: error: " + path + ": ")) << r.err;
        EXPECT_NE(r.err.find(".png, .ppm, .jpg or .jpeg"), std::string::npos) << r.err;
        EXPECT_EQ(writtenFiles(), std::vector<std::string>{}) << name;
    }
}

}  // namespace
}  // namespace shadelab
