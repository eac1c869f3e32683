// Shared by the gallery tests: the gallery options for the source tree's scene files, golden
// figure comparison, and pixel measurements.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "shadelab/batch/gallery_figures.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/gallery/figure.h"
#include "shadelab/gallery/figures.h"
#include "shadelab/image/image_compare.h"
#include "shadelab/image/png_io.h"

namespace shadelab::testing {

inline GalleryOptions galleryOptions() {
    GalleryOptions o;
    o.scenesDir = std::string(SHADELAB_SOURCE_DIR) + "/scenes/gallery";
    return o;
}

// Compares the composed figure with tests/data/golden/gallery/NAME.png: PSNR at least 40 dB and
// at most 0.5% of pixels off by more than 8/255 (looser than the render goldens, since a figure
// holds many renders). SHADELAB_UPDATE_GOLDEN=1 rewrites the golden image instead.
inline void expectFigureMatchesGolden(const Figure& figure) {
    Image image = composeFigure(figure);
    std::string path =
        std::string(SHADELAB_TEST_DATA_DIR) + "/golden/gallery/" + figure.name + ".png";
    if (std::getenv("SHADELAB_UPDATE_GOLDEN")) {
        writePng(image, path);
        std::cout << "wrote " << path << "\n";
        return;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing golden image " << path;
    ImageDifference d = compareImages(image, readPng(path), 8);
    ASSERT_TRUE(d.sameSize) << figure.name;
    if (d.psnrDb < 40.0 || d.fractionOverThreshold > 0.005) {
        std::string actual = ::testing::TempDir() + figure.name + ".actual.png";
        writePng(image, actual);
        ADD_FAILURE() << figure.name << ": PSNR " << d.psnrDb << " dB, "
                      << d.fractionOverThreshold * 100 << "% of pixels off by more than 8; the "
                      << "figure is in " << actual;
    }
}

// Largest value of one channel (0, 1, 2) or of the grey mean (-1) over a window of the image.
inline float peak(const Image& image, int channel = -1, int x0 = 0, int y0 = 0, int x1 = -1,
                  int y1 = -1) {
    if (x1 < 0) x1 = image.width - 1;
    if (y1 < 0) y1 = image.height - 1;
    float best = 0;
    for (int y = std::max(y0, 0); y <= std::min(y1, image.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, image.width - 1); ++x)
            best = std::max(best, channel < 0 ? pixelGrey(image, x, y)
                                              : static_cast<float>(image.at(x, y)[channel]));
    return best;
}

// Pixels whose channel (0, 1, 2) exceeds threshold.
inline int countAbove(const Image& image, int channel, int threshold) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += image.at(x, y)[channel] > threshold;
    return n;
}

inline double meanGrey(const Image& image) {
    double sum = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) sum += static_cast<double>(pixelGrey(image, x, y));
    return sum / (static_cast<double>(image.width) * image.height);
}

}  // namespace shadelab::testing
