// The portable float to_chars/from_chars (core/text_parse.h), which the web build runs, against
// the standard library's on the same inputs: the same text and the same values.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/text_parse.h"

namespace shadelab {
namespace {

template <class T>
using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <class T>
void expectSameText(T v) {
    char expected[512], actual[512];
    const auto e = std::to_chars(expected, expected + sizeof expected, v);
    const auto a = detail::portableToChars(actual, actual + sizeof actual, v);
    ASSERT_EQ(a.ec, std::errc());
    ASSERT_EQ(std::string(actual, a.ptr), std::string(expected, e.ptr))
        << "bits " << bitCast<Bits<T>>(v);
}

template <class T>
void expectSameValue(const std::string& text) {
    T expected = T(7), actual = T(7);
    const char* first = text.data();
    const char* last = first + text.size();
    const auto e = std::from_chars(first, last, expected);
    const auto a = detail::portableFromChars(first, last, actual);
    EXPECT_EQ(a.ec, e.ec) << text;
    EXPECT_EQ(a.ptr - first, e.ptr - first) << text;
    if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(actual)) << text;
    } else {
        EXPECT_EQ(bitCast<Bits<T>>(actual), bitCast<Bits<T>>(expected)) << text;
    }
}

TEST(PortableChars, ShortestFormOfSpecialValuesMatchesToChars) {
    for (double v : {0.0,
                     -0.0,
                     1.0,
                     0.1,
                     1e-5,
                     1e-4,
                     255.0,
                     1e22,
                     1e23,
                     5e-324,
                     1e300,
                     std::ldexp(1.0, 60),
                     std::ldexp(1.0, 53) + 2,
                     123456.0,
                     0.3,
                     2.5e-7,
                     std::numeric_limits<double>::max(),
                     std::numeric_limits<double>::min(),
                     std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(),
                     std::nan("")})
        expectSameText(v);
    for (float v : {0.0f, -0.0f, 1.0f, 0.1f, 255.0f, 123456792.0f, 1073741824.0f, 1e10f,
                    16777216.0f, 1e-45f, 3.4028235e38f, 1.17549435e-38f, 0.2f, 1e-5f, -7.25f})
        expectSameText(v);
}

TEST(PortableChars, ShortestFormOfRandomBitsMatchesToChars) {
    std::mt19937_64 random(23);
    for (int i = 0; i < 4000; ++i) {
        const auto bits = random();
        const auto f = bitCast<float>(static_cast<std::uint32_t>(bits));
        const auto d = bitCast<double>(bits);
        if (std::isfinite(f)) expectSameText(f);
        if (std::isfinite(d)) expectSameText(d);
        // Powers of two, where the rounding interval is lopsided, and short decimals.
        expectSameText(std::ldexp(1.0f, static_cast<int>(bits % 270) - 149));
        expectSameText(std::ldexp(1.0, static_cast<int>(bits % 2090) - 1074));
        expectSameText(static_cast<float>(static_cast<int>(bits % 200000) - 100000) / 1000.0f);
    }
}

TEST(PortableChars, ReadsWhatFromCharsReads) {
    for (const char* text : {"0",
                             "-0",
                             "1",
                             "1.5",
                             ".5",
                             "5.",
                             "1e3",
                             "1E-3",
                             "1e",
                             "1e+",
                             "1e+5x",
                             "-1.25e-2",
                             "+1",
                             " 1",
                             "",
                             "-",
                             ".",
                             "e5",
                             "inf",
                             "-INF",
                             "infinity",
                             "infin",
                             "nan",
                             "NaN(abc)",
                             "nan(",
                             "1e-50",
                             "1e40",
                             "1e-40",
                             "1e400",
                             "1e-400",
                             "4.9e-324",
                             "0x10",
                             "00012.5",
                             "123456789012345678901234567890",
                             "0.000000000000000000000000000000000001e-10",
                             "3.4028235e38",
                             "3.4028236e38",
                             "1.17549435e-38",
                             "1,5"}) {
        expectSameValue<float>(text);
        expectSameValue<double>(text);
    }
}

TEST(PortableChars, ReadsBackEveryShortestForm) {
    std::mt19937 random(7);
    for (int i = 0; i < 5000; ++i) {
        const auto f = bitCast<float>(static_cast<std::uint32_t>(random()));
        if (!std::isfinite(f)) continue;
        char text[64];
        const auto r = detail::portableToChars(text, text + sizeof text, f);
        expectSameValue<float>(std::string(text, r.ptr));
        expectSameValue<double>(std::string(text, r.ptr));
    }
}

}  // namespace
}  // namespace shadelab
