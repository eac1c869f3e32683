// The exercise score (image_score.h): what share of pixels match within kScoreTolerance, the mean
// and largest difference, and the amplified difference image the student looks at.
#include "shadelab/image/image_score.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace shadelab {
namespace {

Image grey(int width, int height, std::uint8_t value) {
    Image image(width, height);
    std::fill(image.pixels.begin(), image.pixels.end(), value);
    return image;
}

TEST(ImageScore, EqualImagesScoreExactly) {
    Image a = grey(10, 10, 100);
    ImageScore score = scoreImages(a, a);
    EXPECT_TRUE(score.sameSize);
    EXPECT_TRUE(score.exact);
    EXPECT_EQ(score.matching, 1.0);
    EXPECT_EQ(score.meanAbsolute, 0.0);
    EXPECT_EQ(score.maxDifference, 0);
    ASSERT_EQ(score.difference.size(), 10u * 10u * 4u);
    for (std::size_t i = 0; i < score.difference.size(); ++i)
        EXPECT_EQ(score.difference[i], i % 4 == 3 ? 255 : 0);
    EXPECT_EQ(imageScoreJson(score),
              "{\"same_size\":true,\"matching\":100.0,\"mean_absolute\":0.00,\"max\":0,"
              "\"exact\":true}");
}

TEST(ImageScore, APixelOffByMoreThanTheToleranceStopsMatching) {
    Image target = grey(10, 10, 100);
    Image attempt = target;
    attempt.at(3, 2)[1] = 100 + kScoreTolerance + 1;  // green of one pixel: 3 levels
    attempt.at(5, 5)[0] = 100 - kScoreTolerance;      // red of another: within the tolerance
    ImageScore score = scoreImages(target, attempt);
    EXPECT_FALSE(score.exact);
    EXPECT_DOUBLE_EQ(score.matching, 0.99);
    EXPECT_DOUBLE_EQ(score.meanAbsolute, (3.0 + 2.0) / 300.0);
    EXPECT_EQ(score.maxDifference, 3);
    const std::uint8_t* off = &score.difference[(2 * 10 + 3) * 4];
    EXPECT_EQ(off[0], 0);
    EXPECT_EQ(off[1], 3 * kDifferenceGain);
    EXPECT_EQ(off[2], 0);
    EXPECT_EQ(score.difference[(5 * 10 + 5) * 4], 2 * kDifferenceGain);
    EXPECT_EQ(imageScoreJson(score),
              "{\"same_size\":true,\"matching\":99.0,\"mean_absolute\":0.02,\"max\":3,"
              "\"exact\":false}");
}

TEST(ImageScore, TheDifferenceSaturatesAndThePercentageIsFloored) {
    // 1 pixel in 10000 off: 99.99% is shown as 99.9, never rounded up to a perfect 100.0.
    Image target = grey(100, 100, 0);
    Image attempt = target;
    attempt.at(0, 0)[2] = 200;
    ImageScore score = scoreImages(target, attempt);
    EXPECT_EQ(score.difference[2], 255);
    EXPECT_EQ(score.maxDifference, 200);
    EXPECT_NE(imageScoreJson(score).find("\"matching\":99.9,"), std::string::npos)
        << imageScoreJson(score);
}

TEST(ImageScore, RgbaBuffersIgnoreAlphaAndCheckTheirSize) {
    std::vector<std::uint8_t> a(2 * 2 * 4, 50), b = a;
    b[3] = 0;   // alpha of the first pixel
    b[4] = 60;  // red of the second: 10 levels
    ImageScore score = scoreRgba(a.data(), a.size(), b.data(), b.size(), 2, 2);
    EXPECT_TRUE(score.sameSize);
    EXPECT_DOUBLE_EQ(score.matching, 0.75);
    EXPECT_EQ(score.maxDifference, 10);
    EXPECT_EQ(score.difference[4], 10 * kDifferenceGain);
    EXPECT_FALSE(scoreRgba(a.data(), a.size(), b.data(), b.size() - 1, 2, 2).sameSize);
    EXPECT_FALSE(scoreImages(grey(2, 2, 0), grey(2, 3, 0)).sameSize);
    EXPECT_EQ(imageScoreJson(scoreImages(grey(2, 2, 0), grey(3, 2, 0))),
              "{\"same_size\":false,\"matching\":0.0,\"mean_absolute\":0.00,\"max\":0,"
              "\"exact\":false}");
}

}  // namespace
}  // namespace shadelab
