// The tile encoders against quantize() pixel by pixel, on every instruction set this CPU has.
#include "shadelab/raster/tile_encode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "shadelab/core/colour.h"

namespace shadelab {
namespace {

constexpr int kStride = 64;

void expectEncoderEqualsQuantize(TileEncodeFn encode) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-0.25f, 1.25f);
    std::vector<float> depth(kStride * kStride), colour[3];
    for (std::vector<float>& plane : colour) plane.resize(kStride * kStride);
    const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(),
                              -0.0f,
                              0.0f,
                              1.0f,
                              0.5f / 255.0f,
                              0.99f};
    for (std::size_t i = 0; i < depth.size(); ++i) {
        depth[i] = i % 3 == 0 ? 1.0f : u(rng) * 0.5f + 0.25f;  // a third background
        for (std::vector<float>& plane : colour)
            plane[i] = i % 11 == 0 ? specials[(i / 11) % 8] : u(rng);
    }
    const std::uint32_t background = 0x203040;
    // Every width, and heights that end inside and at the tile's bottom.
    for (int width = 1; width <= kStride; ++width)
        for (int height : {1, 7, kStride}) {
            constexpr int kBytesStride = kStride * 3;
            std::vector<std::uint8_t> bytes(kBytesStride * kStride + 16, 0xEE);
            encode(
                TilePlanes{
                    depth.data(), {colour[0].data(), colour[1].data(), colour[2].data()}, kStride},
                width, height, background, bytes.data(), kBytesStride);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    const int i = y * kStride + x;
                    for (int c = 0; c < 3; ++c) {
                        const std::uint8_t expected =
                            depth[i] < 1.0f ? quantize(colour[c][i])
                                            : static_cast<std::uint8_t>(background >> (8 * c));
                        ASSERT_EQ(bytes[y * kBytesStride + 3 * x + c], expected)
                            << "width " << width << ", pixel (" << x << ", " << y << ") channel "
                            << c << ", colour " << colour[c][i] << ", depth " << depth[i];
                    }
                }
        }
}

TEST(TileEncode, PortableEncoderEqualsQuantize) {
    expectEncoderEqualsQuantize(detail::encodeTileLinear8Sse2);
}

TEST(TileEncode, Avx2EncoderEqualsQuantize) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
    expectEncoderEqualsQuantize(detail::encodeTileLinear8Avx2);
}

}  // namespace
}  // namespace shadelab
