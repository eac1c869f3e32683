// The exercise score and difference image (see image_score.h).
#include "shadelab/image/image_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shadelab {

namespace {

// stride is the bytes per pixel of each buffer (3 for Image, 4 for RGBA); the first three are
// compared.
ImageScore score(const std::uint8_t* target, int targetStride, const std::uint8_t* attempt,
                 int attemptStride, int width, int height) {
    ImageScore result;
    result.sameSize = true;
    std::size_t count = static_cast<std::size_t>(width) * height;
    result.difference.assign(count * 4, 0);
    std::size_t matching = 0;
    std::uint64_t absoluteSum = 0;
    int worst = 0;
    for (std::size_t p = 0; p < count; ++p) {
        const std::uint8_t* a = target + p * targetStride;
        const std::uint8_t* b = attempt + p * attemptStride;
        int pixelWorst = 0;
        for (int c = 0; c < 3; ++c) {
            int d = std::abs(int{a[c]} - int{b[c]});
            absoluteSum += static_cast<std::uint64_t>(d);
            pixelWorst = std::max(pixelWorst, d);
            result.difference[p * 4 + c] =
                static_cast<std::uint8_t>(std::min(255, d * kDifferenceGain));
        }
        result.difference[p * 4 + 3] = 255;
        if (pixelWorst <= kScoreTolerance) ++matching;
        worst = std::max(worst, pixelWorst);
    }
    result.maxDifference = worst;
    result.exact = worst == 0;
    result.matching = count ? static_cast<double>(matching) / static_cast<double>(count) : 1.0;
    result.meanAbsolute =
        count ? static_cast<double>(absoluteSum) / static_cast<double>(count * 3) : 0.0;
    return result;
}

}  // namespace

ImageScore scoreImages(const Image& target, const Image& attempt) {
    std::size_t bytes = static_cast<std::size_t>(target.width) * target.height * 3;
    if (target.width != attempt.width || target.height != attempt.height ||
        target.pixels.size() != bytes || attempt.pixels.size() != bytes)
        return {};
    return score(target.pixels.data(), 3, attempt.pixels.data(), 3, target.width, target.height);
}

ImageScore scoreRgba(const std::uint8_t* target, std::size_t targetBytes,
                     const std::uint8_t* attempt, std::size_t attemptBytes, int width, int height) {
    if (width < 0 || height < 0) return {};
    std::size_t bytes = static_cast<std::size_t>(width) * height * 4;
    if (targetBytes != bytes || attemptBytes != bytes) return {};
    return score(target, 4, attempt, 4, width, height);
}

std::string imageScoreJson(const ImageScore& score) {
    // Floored to one decimal, so a student sees 100.0 only when every pixel matches.
    double percent = std::floor(score.matching * 1000.0) / 10.0;
    char buffer[160];
    std::snprintf(buffer, sizeof buffer,
                  "{\"same_size\":%s,\"matching\":%.1f,\"mean_absolute\":%.2f,\"max\":%d,"
                  "\"exact\":%s}",
                  score.sameSize ? "true" : "false", percent, score.meanAbsolute,
                  score.maxDifference, score.exact ? "true" : "false");
    return buffer;
}

}  // namespace shadelab
