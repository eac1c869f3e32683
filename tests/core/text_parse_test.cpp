// Tests of the shared text helpers: numbers, vectors, float printing and name suggestions.
#include "shadelab/core/text_parse.h"

#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>

namespace shadelab {
namespace {

TEST(TextParse, ParseFloatAcceptsOnlyAWholeFiniteNumber) {
    EXPECT_EQ(parseFloat("1.5"), 1.5f);
    EXPECT_EQ(parseFloat("+2"), 2.0f);
    EXPECT_EQ(parseFloat("-0.25"), -0.25f);
    EXPECT_EQ(parseFloat("1e-3"), 1e-3f);
    for (const char* bad :
         {"", " 1", "1 ", "1.5x", "nan", "inf", "-inf", "+-1", "++1", "1e99", "0x10", ","})
        EXPECT_FALSE(parseFloat(bad).has_value()) << bad;
}

TEST(TextParse, ParseIntegerRefusesFractionsAndOverflow) {
    EXPECT_EQ(parseInteger("42"), 42);
    EXPECT_EQ(parseInteger("-7"), -7);
    EXPECT_FALSE(parseInteger("2.5").has_value());
    EXPECT_FALSE(parseInteger("99999999999999999999999").has_value());
}

TEST(TextParse, Vec3AndGreyForms) {
    std::optional<Vec3> v = parseVec3("1, 2.5,-3");
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ(v->x, 1.0f);
    EXPECT_EQ(v->y, 2.5f);
    EXPECT_EQ(v->z, -3.0f);
    EXPECT_FALSE(parseVec3("1,2").has_value());
    EXPECT_FALSE(parseVec3("1,2,3,4").has_value());
    EXPECT_FALSE(parseVec3("1,,3").has_value());
    EXPECT_FALSE(parseVec3("0.5").has_value());
    std::optional<Vec3> grey = parseVec3OrGrey("0.5");
    ASSERT_TRUE(grey.has_value());
    EXPECT_EQ(grey->x, 0.5f);
    EXPECT_EQ(grey->z, 0.5f);
    EXPECT_TRUE(parseVec3OrGrey("1,0,0").has_value());
}

TEST(TextParse, FormatFloatIsShortAndReadsBackExactlyThroughADouble) {
    EXPECT_EQ(formatFloat(0.1f), "0.1");
    EXPECT_EQ(formatFloat(32.0f), "32");
    EXPECT_EQ(formatFloat(-0.0f), "-0.0");
    std::mt19937 random(12345);
    for (int i = 0; i < 200000; ++i) {
        std::uint32_t bits = random();
        float v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) continue;
        std::string text = formatFloat(v);
        double reread = 0.0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), reread);
        ASSERT_EQ(ec, std::errc()) << text;
        float back = static_cast<float>(reread);
        ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << text;
    }
}

TEST(TextParse, EditDistanceCountsASwapAsOneEdit) {
    EXPECT_EQ(editDistance("shininess", "shinyness"), 1);
    EXPECT_EQ(editDistance("position", "posiiton"), 1);
    EXPECT_EQ(editDistance("shading", "shadng"), 1);
    EXPECT_EQ(editDistance("Phong", "phong"), 0);
    EXPECT_EQ(editDistance("", "abc"), 3);
}

TEST(TextParse, SuggestionNamesOnlyAPlausibleTypo) {
    constexpr std::array<std::string_view, 3> names{"shading", "shininess", "size"};
    EXPECT_EQ(suggestion("shadng", names, "--"), " (did you mean '--shading'?)");
    EXPECT_EQ(suggestion("siez", names), " (did you mean 'size'?)");
    EXPECT_EQ(suggestion("background", names), "");
}

}  // namespace
}  // namespace shadelab
