// A transparent background: an RGBA image whose alpha is the coverage of each pixel's samples
// over the background's opacity, with straight (not premultiplied) colour.
#include <gtest/gtest.h>

#include <cstdint>

#include "shadelab/core/colour.h"
#include "shadelab/render/renderer.h"
#include "support/test_meshes.h"
#include "support/test_scenes.h"

namespace shadelab {
namespace {

using testing::gridQuad;
using testing::uvSphere;

Scene sceneOf(int size, float distance) { return testing::frontViewScene(size, size, distance); }

int alphaAt(const Image& image, int x, int y) {
    return image.alpha[static_cast<std::size_t>(y) * image.width + x];
}

TEST(Alpha, ASphereOnATransparentBackgroundIsClearAtTheCornersOpaqueInsideAndPartialAtItsEdge) {
    Scene s = sceneOf(48, 4);
    s.options.background = {0.2f, 0.3f, 0.4f};
    s.options.backgroundAlpha = 0.0f;
    s.options.ssaa = 4;
    Image image = render(s, {uvSphere(24, 48)});
    ASSERT_EQ(image.alpha.size(), 48u * 48u);
    for (auto [x, y] : {std::pair{0, 0}, {47, 0}, {0, 47}, {47, 47}}) {
        EXPECT_EQ(alphaAt(image, x, y), 0) << x << "," << y;
        // Where nothing covers a pixel its colour is the background's.
        EXPECT_EQ(image.at(x, y)[0], quantize(0.2f));
        EXPECT_EQ(image.at(x, y)[2], quantize(0.4f));
    }
    EXPECT_EQ(alphaAt(image, 24, 24), 255);
    // Along the middle row the sphere's outline passes through a pixel of partial cover on each
    // side, whose alpha is its covered share of the 16 samples.
    int partial = 0;
    for (int x = 0; x < 48; ++x) {
        int a = alphaAt(image, x, 24);
        partial += a > 0 && a < 255;
    }
    EXPECT_GE(partial, 2);
    int partialOverall = 0;
    for (std::uint8_t a : image.alpha) partialOverall += a > 0 && a < 255;
    EXPECT_GT(partialOverall, 40);  // the whole outline, some 2 pi r pixels
}

TEST(Alpha, AnEdgePixelKeepsTheSurfaceColourNotDarkenedByTheBackground) {
    // An unlit plane of one colour: straight alpha means each partly covered pixel has exactly
    // that colour, only its alpha partial (premultiplied colour would be darker).
    Scene s = sceneOf(33, 3);
    s.ambient = {1, 1, 1};
    s.objects[0].material.ka = 0.5f;
    s.objects[0].material.kd = 0;
    s.objects[0].material.ks = 0;
    s.options.background = {1, 0, 0};
    s.options.backgroundAlpha = 0.0f;
    s.options.ssaa = 3;
    s.options.shading = ShadingMode::Flat;
    Image image = render(s, {gridQuad(0.7f)});
    const std::uint8_t surface = quantize(0.5f);
    int partial = 0;
    for (int y = 0; y < 33; ++y)
        for (int x = 0; x < 33; ++x) {
            int a = alphaAt(image, x, y);
            if (a == 0) continue;
            partial += a < 255;
            for (int c = 0; c < 3; ++c) ASSERT_EQ(image.at(x, y)[c], surface) << x << "," << y;
        }
    EXPECT_GT(partial, 8);
}

TEST(Alpha, AHalfTransparentBackgroundHasHalfAlphaAndItsOwnColour) {
    Scene s = sceneOf(16, 4);
    s.options.background = {0, 1, 0};
    s.options.backgroundAlpha = 0.5f;
    Image image = render(s, {uvSphere(8, 16)});
    EXPECT_EQ(alphaAt(image, 0, 0), quantize(0.5f));
    EXPECT_EQ(image.at(0, 0)[1], 255);
    EXPECT_EQ(alphaAt(image, 8, 8), 255);
}

TEST(Alpha, AnOpaqueBackgroundHasNoAlphaPlaneAndTheSamePixels) {
    Scene s = sceneOf(40, 4);
    s.options.background = {0.2f, 0.3f, 0.4f};
    s.options.ssaa = 2;
    Image opaque = render(s, {uvSphere(12, 24)});
    EXPECT_TRUE(opaque.alpha.empty());
    // A renderer reused after a transparent frame drops its alpha plane again.
    Renderer renderer;
    Image image;
    s.options.backgroundAlpha = 0.0f;
    renderer.render(s, {uvSphere(12, 24)}, image);
    EXPECT_FALSE(image.alpha.empty());
    s.options.backgroundAlpha = 1.0f;
    renderer.render(s, {uvSphere(12, 24)}, image);
    EXPECT_TRUE(image.alpha.empty());
    EXPECT_EQ(image.pixels, opaque.pixels);
}

TEST(Alpha, TiledAndReferenceGiveTheSameColourAndAlpha) {
    const TriangleMesh sphere = uvSphere(16, 32);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        for (int ssaa : {1, 3}) {
            SCOPED_TRACE(static_cast<int>(mode) * 10 + ssaa);
            Scene s = sceneOf(37, 3.5f);
            s.options.shading = mode;
            s.options.ssaa = ssaa;
            s.options.backgroundAlpha = 0.25f;
            s.options.background = {0.1f, 0.1f, 0.3f};
            s.options.rasterizer = RasterizerKind::Tiled;
            Image tiled = render(s, {sphere});
            s.options.rasterizer = RasterizerKind::Reference;
            Image reference = render(s, {sphere});
            EXPECT_EQ(tiled.pixels, reference.pixels);
            EXPECT_EQ(tiled.alpha, reference.alpha);
        }
}

}  // namespace
}  // namespace shadelab
