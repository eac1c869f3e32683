// The tiled pipeline against the reference pipeline: the same bytes on every scene, for every
// shading mode, interpolation, culling and thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "shadelab/render/renderer.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

using testing::cube;
using testing::gridQuad;
using testing::uvSphere;

// Random triangles of every size: slivers, tiny ones, ones far larger than the screen, ones
// crossing the near plane and ones behind the camera.
TriangleMesh triangleSoup(unsigned seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> near(-2.0f, 2.0f), far(-60.0f, 60.0f), unit(0, 1);
    TriangleMesh m;
    for (int i = 0; i < count; ++i) {
        Vec3 a{near(rng), near(rng), near(rng) - 1.0f};
        int kind = i % 5;
        Vec3 b, c;
        if (kind == 0) {  // sliver: c almost on the segment a-b
            b = a + Vec3{near(rng), near(rng), near(rng)};
            c = a + (b - a) * unit(rng) + Vec3{1e-3f, -1e-3f, 0};
        } else if (kind == 1) {  // huge, leaving the screen and crossing the near plane
            b = Vec3{far(rng), far(rng), far(rng)};
            c = Vec3{far(rng), far(rng), far(rng)};
        } else {  // ordinary and small
            float s = kind == 2 ? 0.02f : 0.6f;
            b = a + Vec3{near(rng), near(rng), near(rng)} * s;
            c = a + Vec3{near(rng), near(rng), near(rng)} * s;
        }
        auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, c});
        m.triangles.push_back({base, base + 1, base + 2});
    }
    return m;
}

Scene baseScene(int width, int height) {
    Scene s;
    Material m;
    m.color = {0.8f, 0.6f, 0.4f};
    m.specularColor = {0.9f, 0.9f, 1.0f};
    s.objects.emplace_back();
    s.objects.back().worldFromObject = Mat4::identity();
    s.objects.back().material = m;
    s.options.width = width;
    s.options.height = height;
    Camera c;
    c.eye = {0.3f, 0.4f, 3.0f};
    c.target = {0, 0, -1};
    c.nearPlane = 0.3f;
    c.farPlane = 50;
    s.camera = c;
    Light a, b;
    a.position = {2, 3, 3};
    b.position = {-3, -1, 1};
    b.diffuse = b.specular = {0.3f, 0.4f, 0.9f};
    b.attenuation = {1, 0.1f, 0.02f};
    s.lights = {a, b};
    return s;
}

void expectSameAsReference(Scene s, const std::vector<TriangleMesh>& meshes, const char* what) {
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        for (Interpolation interp : {Interpolation::Perspective, Interpolation::Screen}) {
            s.options.shading = mode;
            s.options.interpolation = interp;
            s.options.rasterizer = RasterizerKind::Reference;
            RenderStats refStats, tiledStats;
            Image reference = render(s, meshes, &refStats);
            s.options.rasterizer = RasterizerKind::Tiled;
            Image tiled = render(s, meshes, &tiledStats);
            ASSERT_EQ(tiled.pixels, reference.pixels)
                << what << ", shading " << int(mode) << ", interpolation " << int(interp);
            EXPECT_EQ(tiledStats.pixelsCovered, refStats.pixelsCovered) << what;
            EXPECT_EQ(tiledStats.trianglesCulled, refStats.trianglesCulled) << what;
            EXPECT_EQ(tiledStats.trianglesClipped, refStats.trianglesClipped) << what;
        }
}

TEST(TiledPipeline, EqualsTheReferenceOnATriangleSoupOfSliversAndHugeTriangles) {
    // Four by three tiles of 128 pixels, the last column and row partial.
    expectSameAsReference(baseScene(403, 317), {triangleSoup(1, 600)}, "soup");
}

TEST(TiledPipeline, EqualsTheReferenceWithNonFiniteAndFarAwayVertices) {
    // The vertex stage runs four vertices at a time and falls back to one at a time from a group
    // with a vertex that is not finite: every group position and kind of bad value.
    TriangleMesh soup = triangleSoup(5, 400);
    const float inf = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < soup.positions.size(); i += 37)
        soup.positions[i].x = (i / 37) % 3 == 0 ? inf : (i / 37) % 3 == 1 ? -inf : std::nanf("");
    for (std::size_t i = 11; i < soup.positions.size(); i += 53) soup.positions[i] *= 1e20f;
    expectSameAsReference(baseScene(203, 157), {soup}, "non-finite soup");
}

TEST(TiledPipeline, EqualsTheReferenceWithTheSrgbCurve) {
    // The sRGB output goes through encodePixel per pixel; linear output is quantised in batches.
    Scene s = baseScene(160, 120);
    s.options.srgb = true;
    s.objects[0].worldFromObject = translation({0, 0, -1});
    expectSameAsReference(s, {uvSphere(40, 80)}, "sRGB sphere");
}

TEST(TiledPipeline, EqualsTheReferenceOnADenseSphere) {
    Scene s = baseScene(320, 240);
    s.objects[0].worldFromObject = translation({0, 0, -1});
    expectSameAsReference(s, {uvSphere(120, 240)}, "dense sphere");
}

TEST(TiledPipeline, EqualsTheReferenceWithCullingAndOneSidedLighting) {
    Scene s = baseScene(150, 100);
    s.options.twoSided = false;
    for (CullMode cull : {CullMode::Back, CullMode::Front}) {
        s.options.cull = cull;
        expectSameAsReference(s, {triangleSoup(2, 300)}, "culling");
    }
}

TEST(TiledPipeline, EqualsTheReferenceFromInsideAClosedMesh) {
    Scene s = baseScene(128, 96);
    Camera c;
    c.eye = {0.2f, -0.1f, 0.3f};
    c.target = {1, 0.5f, -1};
    c.fovYDeg = 100;
    c.nearPlane = 0.05f;
    s.camera = c;
    expectSameAsReference(s, {cube()}, "inside cube");
}

TEST(TiledPipeline, EqualsTheReferenceWithSeveralObjectsAndSupersampling) {
    Scene s = baseScene(97, 61);
    s.options.ssaa = 3;
    s.objects.push_back(s.objects[0]);
    s.objects[1].worldFromObject = translation({0.5f, 0, -1}) * rotation({1, 0, 0}, -60);
    expectSameAsReference(s, {uvSphere(12, 24), gridQuad(2, 5)}, "two objects, ssaa");
}

TEST(TiledPipeline, GivesIdenticalBytesForOneTwoThreeAndEightThreads) {
    // Six by four tiles of 128 pixels, the last column and row partial: more tiles than threads.
    Scene s = baseScene(700, 500);
    std::vector<TriangleMesh> meshes = {triangleSoup(3, 2000)};
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        s.options.shading = mode;
        s.options.threads = 1;
        Image one = render(s, meshes);
        for (int threads : {2, 3, 8}) {
            s.options.threads = threads;
            EXPECT_EQ(render(s, meshes).pixels, one.pixels) << threads << " threads";
        }
    }
}

}  // namespace
}  // namespace shadelab
