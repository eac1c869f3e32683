// PSNR and thresholded pixel differences (see image_compare.h).
#include "shadelab/image/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace shadelab {

ImageDifference compareImages(const Image& a, const Image& b, int threshold) {
    ImageDifference d;
    d.sameSize = a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size();
    if (!d.sameSize || a.pixels.empty()) return d;
    double squared = 0;
    std::size_t over = 0, pixelCount = a.pixels.size() / 3;
    for (std::size_t p = 0; p < pixelCount; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            int diff = std::abs(int{a.pixels[p * 3 + c]} - int{b.pixels[p * 3 + c]});
            squared += double(diff) * diff;
            worst = std::max(worst, diff);
        }
        if (worst > threshold) ++over;
        d.maxChannelDifference = std::max(d.maxChannelDifference, worst);
    }
    double mse = squared / double(a.pixels.size());
    d.psnrDb =
        mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    d.fractionOverThreshold = double(over) / double(pixelCount);
    return d;
}

Image differenceImage(const Image& a, const Image& b, float gain) {
    Image out(std::min(a.width, b.width), std::min(a.height, b.height));
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 3; ++c) {
                float diff = std::fabs(float(a.at(x, y)[c]) - float(b.at(x, y)[c])) * gain;
                out.at(x, y)[c] = static_cast<std::uint8_t>(std::min(diff, 255.0f));
            }
    return out;
}

}  // namespace shadelab
