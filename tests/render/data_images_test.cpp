// Data images: depth, normals and object ids of scenes whose values are known, aligned
// with the colour image, and the same from both rasterizers.
#include "shadelab/render/data_images.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shadelab/render/renderer.h"
#include "support/test_meshes.h"
#include "support/test_scenes.h"

namespace shadelab {
namespace {

using testing::gridQuad;
using testing::uvSphere;

Mat4 translation(Vec3 t) {
    Mat4 m;
    m.at(0, 3) = t.x, m.at(1, 3) = t.y, m.at(2, 3) = t.z;
    return m;
}

TEST(DataImages, APlaneFacingTheCameraHasItsDistanceAsDepthAndFacesTheViewer) {
    for (int ssaa : {1, 2, 3}) {
        SCOPED_TRACE(ssaa);
        Scene s = testing::frontViewScene(32, 24, 2.5f);
        s.objects[0].worldFromObject = translation({0.3f, 0, -1.25f});
        s.options.ssaa = ssaa;
        DataImages data;
        render(s, {gridQuad(20, 4)}, nullptr, &data);
        // Every pixel, the corners too (whose distance from the eye is some 40% more): the depth
        // is planar, -z_eye.
        ASSERT_EQ(data.width, 32);
        ASSERT_EQ(data.height, 24);
        for (std::size_t i = 0; i < data.depth.size(); ++i) {
            ASSERT_NEAR(data.depth[i], 3.75f, 1e-5f) << i;
            ASSERT_EQ(data.objectId[i], 0);
            ASSERT_NEAR(data.normal[i].z, 1.0f, 1e-6f);
        }
        EXPECT_EQ(data.nearPlane, 0.1f);
        EXPECT_EQ(data.farPlane, 100.0f);
    }
}

TEST(DataImages, TheBackgroundIsInfiniteDepthZeroNormalAndNoObject) {
    Scene s = testing::frontViewScene(40, 30, 5);
    DataImages data;
    render(s, {uvSphere(12, 24)}, nullptr, &data);
    EXPECT_TRUE(std::isinf(data.depth[0]) && data.depth[0] > 0);
    EXPECT_EQ(data.normal[0], Vec3{});
    EXPECT_EQ(data.objectId[0], -1);
    EXPECT_EQ(data.objectId[15 * 40 + 20], 0);
}

TEST(DataImages, TheNormalAtASpheresCentrePixelPointsAtTheViewer) {
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        Scene s = testing::frontViewScene(41, 41, 4);
        s.options.shading = mode;
        DataImages data;
        render(s, {uvSphere(32, 64)}, nullptr, &data);
        Vec3 n = data.normal[20 * 41 + 20];
        EXPECT_NEAR(n.x, 0.0f, 0.02f);
        EXPECT_NEAR(n.y, 0.0f, 0.02f);
        EXPECT_NEAR(n.z, 1.0f, 1e-3f);
        EXPECT_NEAR(length(n), 1.0f, 1e-5f);
        // The sphere's surface is 3 from the eye there (radius 1, centre at 4), to the
        // tessellation's chord error.
        EXPECT_NEAR(data.depth[20 * 41 + 20], 3.0f, 0.01f);
    }
}

TEST(DataImages, EachPixelNamesTheObjectItShows) {
    Scene s = testing::frontViewScene(60, 30, 6);
    s.objects[0].worldFromObject = translation({-1.5f, 0, 0});
    s.objects.push_back({"", translation({1.5f, 0, 0}), Material{}});
    DataImages data;
    const TriangleMesh sphere = uvSphere(12, 24);
    render(s, {sphere, sphere}, nullptr, &data);
    const int row = 15 * 60;
    EXPECT_EQ(data.objectId[row + 0], -1);
    EXPECT_EQ(data.objectId[row + 30], -1);  // between the two
    int left = 0, right = 0;
    for (int x = 0; x < 60; ++x) {
        left += data.objectId[row + x] == 0;
        right += data.objectId[row + x] == 1;
        if (data.objectId[row + x] == 0) {
            EXPECT_LT(x, 30);
        }
        if (data.objectId[row + x] == 1) {
            EXPECT_GT(x, 30);
        }
    }
    EXPECT_GT(left, 5);
    EXPECT_GT(right, 5);
}

TEST(DataImages, CoveredPixelsAreExactlyThoseTheColourImageDraws) {
    const TriangleMesh sphere = uvSphere(16, 32);
    for (RasterizerKind rasterizer : {RasterizerKind::Tiled, RasterizerKind::Reference})
        for (int ssaa : {1, 4}) {
            SCOPED_TRACE(ssaa);
            Scene s = testing::frontViewScene(45, 37, 3.2f);
            s.options.rasterizer = rasterizer;
            s.options.ssaa = ssaa;
            s.options.background = {1, 0, 1};
            DataImages data;
            Image opaque = render(s, {sphere}, nullptr, &data);
            s.options.backgroundAlpha = 0.0f;
            Image transparent = render(s, {sphere});
            const std::uint8_t magenta[3] = {255, 0, 255};
            for (int i = 0; i < 45 * 37; ++i) {
                const bool covered = data.objectId[i] >= 0;
                ASSERT_EQ(covered, transparent.alpha[i] > 0) << i;
                ASSERT_EQ(covered, std::isfinite(data.depth[i])) << i;
                // Without SSAA a pixel is drawn or background, nothing between.
                if (ssaa == 1) {
                    ASSERT_EQ(covered, !std::equal(magenta, magenta + 3, &opaque.pixels[3 * i]))
                        << i;
                }
            }
        }
}

TEST(DataImages, TiledAndReferenceGiveTheSameDataImages) {
    const TriangleMesh sphere = uvSphere(16, 32);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        for (int ssaa : {1, 3}) {
            SCOPED_TRACE(static_cast<int>(mode) * 10 + ssaa);
            Scene s = testing::frontViewScene(37, 29, 2.5f);
            s.objects.push_back({"", translation({0.8f, 0.3f, -1}), Material{}});
            s.options.shading = mode;
            s.options.ssaa = ssaa;
            s.options.cull = CullMode::Back;
            DataImages tiled, reference;
            s.options.rasterizer = RasterizerKind::Tiled;
            render(s, {sphere, sphere}, nullptr, &tiled);
            s.options.rasterizer = RasterizerKind::Reference;
            render(s, {sphere, sphere}, nullptr, &reference);
            EXPECT_EQ(tiled.depth, reference.depth);
            EXPECT_EQ(tiled.normal, reference.normal);
            EXPECT_EQ(tiled.objectId, reference.objectId);
        }
}

TEST(DataImages, AskingForThemLeavesTheColourImageAsItIs) {
    Scene s = testing::frontViewScene(40, 30, 4);
    s.options.ssaa = 2;
    const TriangleMesh sphere = uvSphere(12, 24);
    Image plain = render(s, {sphere});
    DataImages data;
    Image withData = render(s, {sphere}, nullptr, &data);
    EXPECT_EQ(plain.pixels, withData.pixels);
    EXPECT_TRUE(withData.alpha.empty());
}

}  // namespace
}  // namespace shadelab
