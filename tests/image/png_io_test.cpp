// Tests of the PNG writer: what it writes reads back to the same pixels, whatever the size, and
// the file does not depend on the number of threads.
#include "shadelab/image/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "shadelab/core/error.h"

namespace shadelab {
namespace {

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("shadelab_png_test_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

std::vector<char> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Noise, flat runs and smooth gradients: what filters and run lengths see in renders.
Image testImage(int width, int height, unsigned seed) {
    Image image(width, height);
    std::mt19937 random(seed);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) {
                if (y % 5 == 0) {
                    p[c] = static_cast<std::uint8_t>(random());
                } else if (x < width / 3) {
                    p[c] = 0;
                } else {
                    p[c] = static_cast<std::uint8_t>(x + 2 * y + 50 * c);
                }
            }
        }
    }
    return image;
}

TEST(PngIo, WhatIsWrittenReadsBackToTheSamePixels) {
    const std::string path = tempPath("roundtrip.png");
    // One pixel, odd widths, and images of one strip, of many strips and of a last short strip.
    for (auto [width, height] :
         {std::pair{1, 1}, std::pair{3, 1}, std::pair{1, 7}, std::pair{17, 13},
          std::pair{1920, 1080}, std::pair{4001, 90}, std::pair{5, 3000}}) {
        Image image = testImage(width, height, static_cast<unsigned>(width * 31 + height));
        writePng(image, path);
        Image back = readPng(path);
        ASSERT_EQ(back.width, width);
        ASSERT_EQ(back.height, height);
        EXPECT_TRUE(back.pixels == image.pixels) << width << "x" << height;
    }
    std::filesystem::remove(path);
}

// Rows of two filtered bytes: the first batch of rows is no more than the 17 bytes the encoder
// deflates alone at a strip's start (see png_io.cpp).
TEST(PngIo, AnImageOneGreyPixelWideReadsBackToTheSamePixels) {
    const std::string path = tempPath("column.png");
    for (int height : {1, 8, 9, 100}) {
        std::vector<std::uint8_t> samples(static_cast<std::size_t>(height));
        for (int y = 0; y < height; ++y)
            samples[static_cast<std::size_t>(y)] = std::uint8_t(y * 37);
        writePng(PngRaster{1, height, samples.data(), 1, 8, {}}, path);
        Image back = readPng(path);
        ASSERT_EQ(back.height, height);
        for (int y = 0; y < height; ++y)
            EXPECT_EQ(back.at(0, y)[1], samples[static_cast<std::size_t>(y)]) << height << " rows";
    }
    std::filesystem::remove(path);
}

// Noise alone does not compress: the deflate data is then larger than the filtered rows, and must
// still fit the room each strip has.
TEST(PngIo, AnImageWithAlphaIsWrittenAsRgbaAndReadsBackWithIt) {
    const std::string path = tempPath("rgba.png");
    for (auto [width, height] : {std::pair{1, 1}, std::pair{17, 13}, std::pair{700, 500}}) {
        Image image = testImage(width, height, static_cast<unsigned>(width + height));
        image.alpha.resize(static_cast<std::size_t>(width) * height);
        for (std::size_t i = 0; i < image.alpha.size(); ++i)
            image.alpha[i] = static_cast<std::uint8_t>(i * 7);
        writePng(image, path);
        EXPECT_EQ(fileBytes(path)[25], 6);  // IHDR colour type: RGBA
        Image back = readPng(path);
        EXPECT_TRUE(back.pixels == image.pixels) << width << "x" << height;
        EXPECT_TRUE(back.alpha == image.alpha) << width << "x" << height;
    }
    std::filesystem::remove(path);
}

TEST(PngIo, SixteenBitGreyWithTextChunksIsAValidPng) {
    const std::string path = tempPath("grey16.png");
    const std::uint8_t samples[] = {0x12, 0x34, 0xff, 0xfe, 0x00, 0x01, 0xab, 0xcd};
    writePng(PngRaster{2, 2, samples, 1, 16, {{"Comment", "near=1 far=2"}}}, path);
    const std::vector<char> bytes = fileBytes(path);
    EXPECT_EQ(bytes[24], 16);  // bit depth
    EXPECT_EQ(bytes[25], 0);   // grey
    const std::string text(bytes.begin(), bytes.end());
    EXPECT_NE(text.find(std::string("tEXtComment\0near=1 far=2", 24)), std::string::npos);
    // libpng, with its CRC and Adler-32 checks, reads it (converting to 8-bit RGB).
    Image back = readPng(path);
    EXPECT_EQ(back.width, 2);
    EXPECT_EQ(back.height, 2);
    std::filesystem::remove(path);
}

TEST(PngIo, AnIncompressibleImageReadsBackToTheSamePixels) {
    const std::string path = tempPath("noise.png");
    for (auto [width, height] : {std::pair{7, 5}, std::pair{1920, 1080}}) {
        Image image(width, height);
        std::mt19937 random(static_cast<unsigned>(width));
        for (std::uint8_t& byte : image.pixels) byte = static_cast<std::uint8_t>(random());
        writePng(image, path);
        Image back = readPng(path);
        EXPECT_TRUE(back.pixels == image.pixels) << width << "x" << height;
        EXPECT_GT(std::filesystem::file_size(path), image.pixels.size()) << width << "x" << height;
    }
    std::filesystem::remove(path);
}

TEST(PngIo, TheFileIsTheSameOnAnyNumberOfThreads) {
    Image image = testImage(1280, 720, 7);
    std::vector<std::vector<char>> files;
    for (int threads : {1, 2, 3, 0}) {
        const std::string path = tempPath("threads" + std::to_string(threads) + ".png");
        writePng(image, path, threads);
        files.push_back(fileBytes(path));
        std::filesystem::remove(path);
    }
    ASSERT_FALSE(files[0].empty());
    for (const std::vector<char>& file : files) EXPECT_EQ(file, files[0]);
}

TEST(PngIo, AnUnwritablePathIsAnOutputErrorNamingIt) {
    const std::string path = "/nonexistent-folder/out.png";
    try {
        writePng(testImage(4, 4, 1), path);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Output);
        EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write: ", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace shadelab
