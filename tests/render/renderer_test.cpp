// The whole reference pipeline on scenes whose images can be reasoned about exactly.
#include "shadelab/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shadelab/core/error.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

using testing::cube;
using testing::gridQuad;
using testing::uvSphere;

Scene sceneWith(int width, int height, Camera camera) {
    Scene s;
    s.objects.emplace_back();
    s.objects.back().worldFromObject = Mat4::identity();
    s.options.width = width;
    s.options.height = height;
    s.camera = camera;
    return s;
}

Camera lookingDownZ(float distance, float fov = 90.0f) {
    Camera c;
    c.eye = {0, 0, distance};
    c.target = {0, 0, 0};
    c.fovYDeg = fov;
    c.nearPlane = 0.1f;
    c.farPlane = 100.0f;
    return c;
}

Light directionalAlong(Vec3 direction) {
    Light l;
    l.kind = LightKind::Directional;
    l.direction = direction;
    return l;
}

TEST(Renderer, PlaneFacingTheCameraHasTheHandComputedColourInEveryMode) {
    // I = I_a k_a + I_d k_d (N.L) = 0.1 + 0.7 * 1 = 0.8 -> round(0.8 * 255) = 204.
    Scene s = sceneWith(32, 24, lookingDownZ(2));
    s.lights = {directionalAlong({0, 0, -1})};
    s.objects[0].material.ks = 0;
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        s.options.shading = mode;
        Image image = render(s, {gridQuad(10)});
        for (std::uint8_t v : image.pixels) ASSERT_EQ(v, 204);
    }
}

TEST(Renderer, SrgbEncodingAppliesTheTransferFunction) {
    Scene s = sceneWith(8, 8, lookingDownZ(2));
    s.lights = {directionalAlong({0, 0, -1})};
    s.objects[0].material.ks = 0;
    s.options.srgb = true;
    // sRGB(0.8) = 1.055 * 0.8^(1/2.4) - 0.055 = 0.9063 -> 231.
    EXPECT_EQ(render(s, {gridQuad(10)}).pixels[0], 231);
}

TEST(Renderer, BackgroundShowsWhereNothingIsDrawn) {
    Scene s = sceneWith(16, 16, lookingDownZ(2));
    s.options.background = {1, 0, 0.5f};
    Image image = render(s, {gridQuad(0.01f)});
    EXPECT_EQ(image.at(0, 0)[0], 255);
    EXPECT_EQ(image.at(0, 0)[1], 0);
    EXPECT_EQ(image.at(0, 0)[2], 128);
}

TEST(Renderer, OutputRowZeroIsTheTopOfTheImage) {
    // A plane covering only the upper half of the view (y > 0 in world space).
    TriangleMesh upper = gridQuad(1);
    for (Vec3& p : upper.positions) p = {p.x * 10, p.y * 5 + 5, 0};
    Scene s = sceneWith(16, 16, lookingDownZ(2));
    s.lights = {directionalAlong({0, 0, -1})};
    Image image = render(s, {upper});
    EXPECT_GT(image.at(8, 2)[0], 0);
    EXPECT_EQ(image.at(8, 13)[0], 0);
}

TEST(Renderer, ImageIsIdenticalWhateverTheThreadCount) {
    // Four by three of the tiled rasterizer's 128-pixel tiles, the last column and row partial.
    Scene s = sceneWith(420, 300, lookingDownZ(3, 45));
    Light a, b;
    a.position = {2, 2, 3};
    b.position = {-3, 0, 1};
    b.diffuse = {0.2f, 0.3f, 0.9f};
    b.attenuation = {1, 0.1f, 0.02f};
    s.lights = {a, b};
    std::vector<TriangleMesh> meshes = {uvSphere(24, 48)};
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

TEST(Renderer, CameraInsideAClosedMeshSeesNoHoles) {
    // Every triangle of the cube crosses a clip plane or surrounds the camera.
    Camera c;
    c.eye = {0.2f, -0.1f, 0.3f};
    c.target = {1, 0.5f, -1};
    c.fovYDeg = 100;
    c.nearPlane = 0.05f;
    c.farPlane = 10;
    Scene s = sceneWith(120, 90, c);
    s.options.background = {1, 0, 1};
    s.ambient = {1, 1, 1};
    s.objects[0].material.ka = 0.5f;  // grey everywhere, never magenta
    RenderStats stats;
    Image image = render(s, {cube()}, &stats);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            ASSERT_FALSE(p[0] == 255 && p[1] == 0 && p[2] == 255) << "hole at " << x << "," << y;
        }
    EXPECT_GT(stats.trianglesClipped, 0u);
    EXPECT_EQ(stats.pixelsShaded, 120u * 90u);  // closed mesh seen from inside: one layer
}

TEST(Renderer, MeshCrossingTheNearPlaneIsCutCleanly) {
    // A long plane running from behind the camera far ahead of it, seen from just above.
    TriangleMesh floor = gridQuad(1, 4);
    for (Vec3& p : floor.positions) p = {p.x * 5, 0, p.y * 50};
    Camera c;
    c.eye = {0, 1, 0};
    c.target = {0, 0.5f, -5};
    c.nearPlane = 0.5f;
    Scene s = sceneWith(64, 48, c);
    s.options.background = {1, 0, 1};
    RenderStats stats;
    Image image = render(s, {floor}, &stats);
    EXPECT_GT(stats.trianglesClipped, 0u);
    // The bottom row looks at the floor just beyond the near plane: covered, not background.
    for (int x = 0; x < image.width; ++x) EXPECT_NE(image.at(x, image.height - 1)[1], 0) << x;
}

TEST(Renderer, ScreenInterpolationMatchesPerspectiveOnAFacingPlaneButNotOnARecedingOne) {
    Scene s = sceneWith(96, 64, lookingDownZ(2, 60));
    Light near;
    near.position = {0.3f, 0.2f, 0.4f};
    s.lights = {near};
    s.options.shading = ShadingMode::Phong;
    std::vector<TriangleMesh> facing = {gridQuad(2)};
    s.options.interpolation = Interpolation::Perspective;
    Image p = render(s, facing);
    s.options.interpolation = Interpolation::Screen;
    Image q = render(s, facing);
    int maxDiff = 0;
    for (std::size_t i = 0; i < p.pixels.size(); ++i)
        maxDiff = std::max(maxDiff, std::abs(int(p.pixels[i]) - int(q.pixels[i])));
    EXPECT_LE(maxDiff, 1);

    // The same plane tilted 75 degrees away: w varies strongly across each triangle.
    s.objects[0].worldFromObject = rotation({1, 0, 0}, -75);
    s.options.interpolation = Interpolation::Perspective;
    p = render(s, facing);
    s.options.interpolation = Interpolation::Screen;
    q = render(s, facing);
    maxDiff = 0;
    for (std::size_t i = 0; i < p.pixels.size(); ++i)
        maxDiff = std::max(maxDiff, std::abs(int(p.pixels[i]) - int(q.pixels[i])));
    EXPECT_GT(maxDiff, 20);
}

TEST(Renderer, FlatShadingGivesEachTriangleOneColour) {
    Scene s = sceneWith(64, 64, lookingDownZ(3, 45));
    Light l;
    l.position = {1, 2, 2};
    s.lights = {l};
    s.options.shading = ShadingMode::Flat;
    Image image = render(s, {uvSphere(4, 6)});
    auto distinctColours = [](const Image& img) {
        std::vector<std::uint32_t> colours;
        for (std::size_t i = 0; i < img.pixels.size(); i += 3) {
            std::uint32_t c = img.pixels[i] << 16 | img.pixels[i + 1] << 8 | img.pixels[i + 2];
            if (c != 0 && std::find(colours.begin(), colours.end(), c) == colours.end())
                colours.push_back(c);
        }
        return colours.size();
    };
    // At most one colour per triangle (the 4 x 6 sphere has 36), against Phong's gradients.
    EXPECT_LE(distinctColours(image), 36u);
    s.options.shading = ShadingMode::Phong;
    EXPECT_GT(distinctColours(render(s, {uvSphere(4, 6)})), 100u);
}

TEST(Renderer, TwoSidedLightingLightsBackFacesWithTheFlippedNormal) {
    // The quad faces +Z; the camera looks at its back from -Z, the light shines from the camera.
    Camera c = lookingDownZ(-2);
    Scene s = sceneWith(8, 8, c);
    s.lights = {directionalAlong({0, 0, 1})};
    s.objects[0].material.ks = 0;
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        s.options.shading = mode;
        s.options.twoSided = true;
        EXPECT_EQ(render(s, {gridQuad(10)}).pixels[0], 204);  // 0.1 + 0.7
        s.options.twoSided = false;
        EXPECT_EQ(render(s, {gridQuad(10)}).pixels[0], 26);  // ambient only: 0.1
    }
}

TEST(Renderer, CullingRemovesBackOrFrontFaces) {
    Scene s = sceneWith(8, 8, lookingDownZ(-2));  // seeing the back of the quad
    s.options.cull = CullMode::Back;
    RenderStats stats;
    Image image = render(s, {gridQuad(10)}, &stats);
    EXPECT_EQ(stats.pixelsShaded, 0u);
    EXPECT_EQ(stats.trianglesCulled, 2u);
    s.options.cull = CullMode::Front;
    render(s, {gridQuad(10)}, &stats);
    EXPECT_EQ(stats.pixelsShaded, 64u);
}

TEST(Renderer, SsaaAveragesSamplesAlongEdges) {
    Scene s = sceneWith(16, 16, lookingDownZ(2));
    s.lights = {directionalAlong({0, 0, -1})};
    s.objects[0].material.ks = 0;
    // A triangle whose hypotenuse runs diagonally through the image.
    TriangleMesh tri;
    tri.positions = {{-3, -3, 0}, {3, -3, 0}, {-3, 3, 0}};
    tri.triangles = {{0, 1, 2}};
    s.options.ssaa = 4;
    Image image = render(s, {tri});
    bool intermediate = false;
    for (std::uint8_t v : image.pixels) intermediate = intermediate || (v > 0 && v < 204);
    EXPECT_TRUE(intermediate);
    EXPECT_EQ(image.at(0, 15)[0], 204);  // fully inside
    EXPECT_EQ(image.at(15, 0)[0], 0);    // fully outside
}

TEST(Renderer, FacesWithNonFiniteCoordinatesAreSkippedAndCounted) {
    TriangleMesh m = gridQuad(1);
    m.positions.push_back({std::numeric_limits<float>::quiet_NaN(), 0, 0});
    m.positions.push_back({std::numeric_limits<float>::infinity(), 1, 0});
    m.triangles.push_back({0, 4, 1});
    m.triangles.push_back({5, 2, 3});
    Scene s = sceneWith(16, 16, lookingDownZ(2));
    RenderStats stats;
    Image image = render(s, {m}, &stats);
    EXPECT_EQ(stats.trianglesSkipped, 2u);
    EXPECT_GT(stats.pixelsShaded, 0u);
}

TEST(Renderer, ImageBeyondTheSizeLimitIsRefusedBeforeAllocating) {
    Scene s = sceneWith(100000, 100000, lookingDownZ(2));
    try {
        render(s, {gridQuad(1)});
        FAIL() << "expected a limit error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Limit);
    }
}

TEST(Renderer, DegenerateCameraIsRefusedWithAMessage) {
    Camera c = lookingDownZ(2);
    c.target = c.eye;
    Scene s = sceneWith(8, 8, c);
    try {
        render(s, {gridQuad(1)});
        FAIL() << "expected a usage error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Usage);
        EXPECT_NE(std::string(e.what()).find("eye and target"), std::string::npos);
    }
}

TEST(Renderer, AutomaticCameraFramesTheWholeObject) {
    Scene s;
    s.objects.emplace_back();
    s.objects.back().worldFromObject = scaling({3, 3, 3});
    s.options.width = 64;
    s.options.height = 48;
    s.options.background = {1, 0, 1};
    Image image = render(s, {uvSphere(16, 32)});
    // Border pixels show the background; the centre shows the sphere.
    for (int x = 0; x < 64; ++x) {
        EXPECT_EQ(image.at(x, 0)[1], 0);
        EXPECT_EQ(image.at(x, 47)[1], 0);
    }
    EXPECT_NE(image.at(32, 24)[1], 0);
}

TEST(Renderer, KeptRendererReframesWhenTheObjectsChange) {
    // A kept Renderer caches the automatic framing; a moved object or another mesh must be
    // framed anew, each frame equal to a fresh render().
    Scene s;
    s.objects.emplace_back();
    s.objects.back().worldFromObject = Mat4::identity();
    s.options.width = 64;
    s.options.height = 48;
    const std::vector<TriangleMesh> sphere{uvSphere(16, 32)}, cubeMesh{cube()};
    Renderer renderer;
    for (int frame = 0; frame < 4; ++frame) {
        s.objects[0].worldFromObject = frame < 2 ? Mat4::identity() : translation({2, 0, 0});
        const auto& meshes = frame == 3 ? cubeMesh : sphere;
        EXPECT_EQ(renderer.render(s, meshes).pixels, render(s, meshes).pixels) << "frame " << frame;
    }
}

}  // namespace
}  // namespace shadelab
