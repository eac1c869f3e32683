// Golden images: whole renders compared with stored PNGs within a stated tolerance (PSNR at
// least 45 dB and at most 0.1% of pixels off by more than 8/255), so that an unintended change
// to any stage shows up. Regenerate with SHADELAB_UPDATE_GOLDEN=1 after an intended change, and
// look at the new images before committing them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "shadelab/image/image_compare.h"
#include "shadelab/image/png_io.h"
#include "shadelab/render/renderer.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

const std::string kGoldenDir = std::string(SHADELAB_TEST_DATA_DIR) + "/golden/";

void expectMatchesGolden(const Image& image, const std::string& name) {
    std::string path = kGoldenDir + name + ".png";
    if (std::getenv("SHADELAB_UPDATE_GOLDEN")) {
        writePng(image, path);
        GTEST_SKIP() << "wrote " << path;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing golden image " << path;
    Image golden = readPng(path);
    ImageDifference d = compareImages(image, golden, 8);
    ASSERT_TRUE(d.sameSize);
    if (d.psnrDb < 45.0 || d.fractionOverThreshold > 0.001) {
        std::string actualPath = ::testing::TempDir() + name + ".actual.png";
        writePng(image, actualPath);
        ADD_FAILURE() << name << ": PSNR " << d.psnrDb << " dB, " << d.fractionOverThreshold * 100
                      << "% of pixels off by more than 8; "
                      << "the render is in " << actualPath;
    }
}

// The camera that automatic framing gave these scenes when the images were made: the bounding
// sphere (centre 0, radius) fitted to the narrower half field of view with a 5% margin, from the
// direction (0.25, 0.35, 1). The framing has since changed (it fits the vertices, as users
// expect); the golden images test shading, so they keep their camera.
Camera formerFraming(float radius, float aspect) {
    float halfFovY = radians(45.0f) * 0.5f;
    float halfFov = std::min(halfFovY, std::atan(std::tan(halfFovY) * aspect));
    Camera c;
    c.eye = normalizeOrZero(Vec3{0.25f, 0.35f, 1.0f}) * (radius / std::sin(halfFov) * 1.05f);
    c.target = {0, 0, 0};
    return c;
}

Scene twoLightScene(ShadingMode mode) {
    Scene s;
    Material m;
    m.color = {0.9f, 0.55f, 0.3f};
    m.shininess = 40;
    s.objects.emplace_back();
    s.objects.back().worldFromObject = Mat4::identity();
    s.objects.back().material = m;
    s.options.width = 240;
    s.options.height = 180;
    s.options.shading = mode;
    Light key, fill;
    key.position = {3, 3, 4};
    fill.position = {-4, -1, 2};
    fill.diffuse = fill.specular = {0.2f, 0.35f, 0.9f};
    fill.attenuation = {1, 0.05f, 0.01f};
    s.lights = {key, fill};
    s.camera = formerFraming(1.0f, 240.0f / 180.0f);  // the unit sphere's
    return s;
}

TEST(Golden, CoarseSphereFlat) {
    expectMatchesGolden(render(twoLightScene(ShadingMode::Flat), {testing::uvSphere(8, 16)}),
                        "sphere_flat");
}

TEST(Golden, CoarseSphereGouraud) {
    expectMatchesGolden(render(twoLightScene(ShadingMode::Gouraud), {testing::uvSphere(8, 16)}),
                        "sphere_gouraud");
}

TEST(Golden, CoarseSpherePhong) {
    expectMatchesGolden(render(twoLightScene(ShadingMode::Phong), {testing::uvSphere(8, 16)}),
                        "sphere_phong");
}

TEST(Golden, RecedingPlaneWithScreenSpaceInterpolation) {
    // A floor of two triangles from under the camera to far away, lit by a light above its
    // near end: Gouraud colours interpolated in screen space smear the bright near vertices'
    // colour far up the image, perspective-correct ones do not.
    Scene s = twoLightScene(ShadingMode::Gouraud);
    s.objects[0].worldFromObject =
        translation({0, -1, -10}) * rotation({1, 0, 0}, -90) * scaling({3, 10, 1});
    s.objects[0].material.ks = 0;
    s.objects[0].material.kd = 1;
    Camera c;
    c.eye = {0, 0, 1};
    c.target = {0, -1, -6};
    s.camera = c;
    Light l;
    l.position = {0, 2, 0};
    l.attenuation = {0.5f, 0, 0.01f};
    s.lights = {l};
    s.options.interpolation = Interpolation::Screen;
    expectMatchesGolden(render(s, {testing::gridQuad(1)}), "plane_screen");
    s.options.interpolation = Interpolation::Perspective;
    expectMatchesGolden(render(s, {testing::gridQuad(1)}), "plane_perspective");
}

TEST(Golden, CubeWithCreaseAndSpotLightTwoSidedSsaa) {
    Scene s = twoLightScene(ShadingMode::Phong);
    s.objects[0].worldFromObject = rotation({1, 1, 0}, 30);
    s.camera = formerFraming(std::sqrt(3.0f), 240.0f / 180.0f);  // the cube's corners
    s.options.creaseDeg = 40;
    s.options.ssaa = 3;
    Light spot;
    spot.kind = LightKind::Spot;
    spot.position = {0, 0, 5};
    spot.direction = {0, 0, -1};
    spot.spotCutoffDeg = 12;
    spot.spotExponent = 4;
    s.lights.push_back(spot);
    expectMatchesGolden(render(s, {testing::cube()}), "cube_crease_spot_ssaa");
}

}  // namespace
}  // namespace shadelab
