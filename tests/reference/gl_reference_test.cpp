// Shadelab against Mesa: each scene is rendered by Shadelab's render() and by the OpenGL
// reference (gl_reference.h), and the two images must agree to PSNR >= 40 dB with fewer than
// 0.2% of pixels off by more than 8/255 and 0.5% by more than 2/255 in any channel. The few
// pixels allowed to differ are those whose centre lies within rounding of a triangle edge or a
// spot cone, where two rasterizers' fill rules and float evaluation orders may fall on different
// sides. SHADELAB_REFERENCE_IMAGES=DIR writes every comparison there as a PNG.
#include "gl_reference/gl_reference.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/image/image_compare.h"
#include "shadelab/image/png_io.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/render/renderer.h"
#include "shadelab/shading/illumination.h"

namespace shadelab {
namespace {

constexpr double kMinPsnrDb = 40.0;
constexpr double kMaxFractionOff = 0.002;
constexpr int kOffThreshold = 8;  // of 255
// The bounds above let a model error of a few percent through (k_d 0.72 for 0.7 stays above 54
// dB), while the two renderers in fact agree to 1/255 off the edges; this tighter bound is what
// catches such an error (1.3% of the pixels of that sphere are off by more than 2).
constexpr int kTightThreshold = 2;
constexpr double kMaxFractionOffTight = 0.005;
constexpr int kSide = 256;
constexpr const char* kBunnyPath = "/usr/share/glmark2/models/bunny.obj";

std::string currentTestName() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info != nullptr ? info->name() : "unnamed";
}

// Shadelab | OpenGL | 8x difference, side by side, for looking at a disagreement.
Image sideBySide(const Image& shadelabImage, const Image& glImage) {
    Image diff = differenceImage(shadelabImage, glImage);
    Image out(shadelabImage.width * 3, shadelabImage.height);
    const Image* parts[3] = {&shadelabImage, &glImage, &diff};
    for (int p = 0; p < 3; ++p)
        for (int y = 0; y < out.height && y < parts[p]->height; ++y)
            for (int x = 0; x < shadelabImage.width && x < parts[p]->width; ++x)
                for (int ch = 0; ch < 3; ++ch)
                    out.at(p * shadelabImage.width + x, y)[ch] = parts[p]->at(x, y)[ch];
    return out;
}

// Writes the comparison to $SHADELAB_REFERENCE_IMAGES when set (every comparison, for looking
// at them) and otherwise only on failure, to the test temporary folder; says where.
void saveComparison(const Image& shadelabImage, const Image& glImage, const std::string& label,
                    bool failed) {
    const char* requested = std::getenv("SHADELAB_REFERENCE_IMAGES");
    if (requested == nullptr && !failed) return;
    std::filesystem::path folder =
        requested != nullptr
            ? std::filesystem::path(requested)
            : std::filesystem::path(::testing::TempDir()) / "shadelab_mesa_reference";
    std::error_code ignored;
    std::filesystem::create_directories(folder, ignored);
    std::string path = (folder / (label + ".png")).string();
    try {
        writePng(sideBySide(shadelabImage, glImage), path);
        std::printf("[ images   ] %s (Shadelab | OpenGL | 8x difference)\n", path.c_str());
    } catch (const std::exception& e) {
        std::printf("[ images   ] not written: %s\n", e.what());
    }
}

// The OpenGL image of scene, or a skipped test (with Mesa's reason) when OpenGL cannot start.
// Callers return when ::testing::Test::IsSkipped().
void renderReferenceOrSkip(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                           Image& out) {
    std::string whyNot;
    std::optional<Image> gl = renderWithOpenGL(scene, meshes, &whyNot);
    if (!gl) GTEST_SKIP() << "OpenGL reference unavailable: " << whyNot;
    out = std::move(*gl);
}

void expectSimilar(const Image& shadelabImage, const Image& glImage, const std::string& label) {
    ImageDifference d = compareImages(shadelabImage, glImage, kOffThreshold);
    ImageDifference tight = compareImages(shadelabImage, glImage, kTightThreshold);
    ASSERT_TRUE(d.sameSize);
    std::printf(
        "[ metrics  ] %s: PSNR %.2f dB, %.3f%% of pixels off by > %d, %.3f%% by > %d, "
        "max %d\n",
        label.c_str(), d.psnrDb, 100.0 * d.fractionOverThreshold, kOffThreshold,
        100.0 * tight.fractionOverThreshold, kTightThreshold, d.maxChannelDifference);
    ::testing::Test::RecordProperty(label + "_psnr_db", std::to_string(d.psnrDb));
    ::testing::Test::RecordProperty(label + "_fraction_off",
                                    std::to_string(d.fractionOverThreshold));
    bool agrees = d.psnrDb >= kMinPsnrDb && d.fractionOverThreshold < kMaxFractionOff &&
                  tight.fractionOverThreshold < kMaxFractionOffTight;
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << label;
    EXPECT_LT(d.fractionOverThreshold, kMaxFractionOff) << label;
    EXPECT_LT(tight.fractionOverThreshold, kMaxFractionOffTight) << label;
    saveComparison(shadelabImage, glImage, label, !agrees);
}

// Renders scene with Shadelab and with OpenGL and expects the two to agree; hands the images
// back for further checks.
void expectAgreement(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                     Image* shadelabOut = nullptr, Image* glOut = nullptr,
                     const std::string& label = currentTestName()) {
    Image glImage;
    renderReferenceOrSkip(scene, meshes, glImage);
    if (::testing::Test::IsSkipped()) return;
    Image shadelabImage = render(scene, meshes);
    expectSimilar(shadelabImage, glImage, label);
    if (shadelabOut != nullptr) *shadelabOut = std::move(shadelabImage);
    if (glOut != nullptr) *glOut = std::move(glImage);
}

// Mean of all channel values, 0..255: enough to tell a lit image from a dark one.
double meanValue(const Image& image) {
    double sum = 0;
    for (std::uint8_t v : image.pixels) sum += v;
    return image.pixels.empty() ? 0.0 : sum / static_cast<double>(image.pixels.size());
}

Light pointLight(Vec3 position, Vec3 colour, Vec3 attenuation = {1, 0, 0}) {
    Light light;
    light.kind = LightKind::Point;
    light.position = position;
    light.diffuse = colour;
    light.specular = colour;
    light.attenuation = attenuation;
    return light;
}

Light directionalLight(Vec3 direction, Vec3 colour) {
    Light light;
    light.kind = LightKind::Directional;
    light.direction = direction;
    light.diffuse = colour;
    light.specular = colour;
    return light;
}

Material material(Vec3 colour, float ka = 0.1f, float kd = 0.7f, float ks = 0.5f,
                  float shininess = 32.0f) {
    Material m;
    m.color = colour;
    m.ka = ka;
    m.kd = kd;
    m.ks = ks;
    m.shininess = shininess;
    return m;
}

SceneObject object(const std::string& mesh, const Material& m, const Mat4& worldFromObject = {}) {
    SceneObject o;
    o.mesh = mesh;
    o.material = m;
    o.worldFromObject = worldFromObject;
    return o;
}

Camera camera(Vec3 eye, Vec3 target, float fovYDeg = 45.0f) {
    Camera c;
    c.eye = eye;
    c.target = target;
    c.fovYDeg = fovYDeg;
    c.nearPlane = 0.1f;
    c.farPlane = 100.0f;
    return c;
}

Scene baseScene(ShadingMode shading, int width = kSide, int height = kSide) {
    Scene scene;
    scene.options.width = width;
    scene.options.height = height;
    scene.options.shading = shading;
    scene.options.background = {0.05f, 0.08f, 0.12f};
    scene.ambient = {0.3f, 0.3f, 0.3f};
    scene.camera = camera({0, 0, 3.2f}, {0, 0, 0});
    return scene;
}

std::vector<TriangleMesh> loadMeshes(const Scene& scene) {
    std::vector<TriangleMesh> meshes;
    for (const SceneObject& o : scene.objects) meshes.push_back(loadMesh(o.mesh));
    return meshes;
}

// The sphere with every triangle whose centroid has z > maxZ removed: an open bowl whose inside
// (the back faces) shows through the opening toward +z.
TriangleMesh cutOpen(TriangleMesh mesh, float maxZ) {
    HugeVector<Triangle> kept;
    for (const Triangle& t : mesh.triangles) {
        float z = (mesh.positions[t[0]].z + mesh.positions[t[1]].z + mesh.positions[t[2]].z) / 3;
        if (z <= maxZ) kept.push_back(t);
    }
    mesh.triangles = std::move(kept);
    mesh.normals.clear();
    mesh.normalTriangles.clear();
    return mesh;
}

// plane:N faces +Z; turned by -90 degrees about X it becomes a floor facing +Y.
const Mat4 kFloorFromPlane = rotation({1, 0, 0}, -90);

// Turns the bowl (below) so that both its outside and, through the opening, its inside show.
const Mat4 kBowlTurn = rotation({0, 1, 0}, 40) * rotation({1, 0, 0}, -35);

// A square of side 2 in the z = 0 plane, centred on the origin, counter-clockwise seen from +z,
// built here so that the harness tests depend on no mesh reader.
TriangleMesh facingQuad() {
    TriangleMesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    return quad;
}

// ---- The harness itself: OpenGL against values computed by hand, so that a broken reference
// cannot make the comparisons below pass vacuously.

// A plane facing the camera under a directional light along the view axis: N = L, so
// I = k_d O_d I_d = (1 * 0.5 * 0.8, 1 * 1 * 0.6, 1 * 0.5 * 0.4) = (0.4, 0.6, 0.2) everywhere on
// the plane, i.e. (102, 153, 51); outside it the background (0.2, 0.4, 0.6) = (51, 102, 153).
TEST(MesaReference, HarnessLightsAFacingPlaneUnderADirectionalLightAsComputedByHand) {
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        SCOPED_TRACE(static_cast<int>(mode));
        Scene scene = baseScene(mode, 65, 65);
        scene.ambient = {0, 0, 0};
        scene.options.background = {0.2f, 0.4f, 0.6f};
        Light light = directionalLight({0, 0, -1}, {0.8f, 0.6f, 0.4f});
        light.specular = {0, 0, 0};
        scene.lights = {light};
        scene.objects = {object("quad", material({0.5f, 1, 0.5f}, 0, 1, 0))};
        Image gl;
        renderReferenceOrSkip(scene, {facingQuad()}, gl);
        if (::testing::Test::IsSkipped()) return;
        const std::uint8_t* centre = gl.at(32, 32);
        EXPECT_EQ(centre[0], 102);
        EXPECT_EQ(centre[1], 153);
        EXPECT_EQ(centre[2], 51);
        const std::uint8_t* corner = gl.at(0, 0);
        EXPECT_EQ(corner[0], 51);
        EXPECT_EQ(corner[1], 102);
        EXPECT_EQ(corner[2], 153);
    }
}

// The same scene with 2x2 supersampling and sRGB output: the samples of a pixel inside the
// plane (or inside the background) are equal, so the box filter keeps them, and the sRGB curve
// 1.055 v^(1/2.4) - 0.055 maps 0.2, 0.4, 0.6 to 0.4845, 0.6652, 0.7977, i.e. 124, 170, 203.
TEST(MesaReference, HarnessEncodesSupersampledPixelsAsSrgbAsComputedByHand) {
    Scene scene = baseScene(ShadingMode::Phong, 65, 65);
    scene.options.ssaa = 2;
    scene.options.srgb = true;
    scene.ambient = {0, 0, 0};
    scene.options.background = {0.2f, 0.4f, 0.6f};
    Light light = directionalLight({0, 0, -1}, {0.8f, 0.6f, 0.4f});
    light.specular = {0, 0, 0};
    scene.lights = {light};
    scene.objects = {object("quad", material({0.5f, 1, 0.5f}, 0, 1, 0))};
    Image gl;
    renderReferenceOrSkip(scene, {facingQuad()}, gl);
    if (::testing::Test::IsSkipped()) return;
    const std::uint8_t* centre = gl.at(32, 32);
    EXPECT_EQ(centre[0], 170);
    EXPECT_EQ(centre[1], 203);
    EXPECT_EQ(centre[2], 124);
    const std::uint8_t* corner = gl.at(0, 0);
    EXPECT_EQ(corner[0], 124);
    EXPECT_EQ(corner[1], 170);
    EXPECT_EQ(corner[2], 203);
}

// The same plane under an attenuated point light 2 units in front of it, with every term on.
// At the image centre (pixel 32 of 65 has its centre there) P = 0, N = L = V = R = (0, 0, 1),
// d = 2, f_att = 1 / (1 + 0.5 * 2) = 0.5 and S = 1:
//   I = E + I_a k_a O_d + f_att (k_d O_d + k_s O_s)
//   R: 0.05 + 0.5 * 0.2 * 1    + 0.5 * (0.6 * 1    + 0.3 * 0.2) = 0.48  -> 122
//   G: 0    + 0.5 * 0.2 * 0.5  + 0.5 * (0.6 * 0.5  + 0.3 * 0.4) = 0.26  -> 66
//   B: 0    + 0.5 * 0.2 * 0.25 + 0.5 * (0.6 * 0.25 + 0.3 * 1)   = 0.25  -> 64
TEST(MesaReference, HarnessLightsThePlaneUnderAnAttenuatedPointLightAsComputedByHand) {
    Scene scene = baseScene(ShadingMode::Phong, 65, 65);
    scene.ambient = {0.5f, 0.5f, 0.5f};
    scene.lights = {pointLight({0, 0, 2}, {1, 1, 1}, {1, 0.5f, 0})};
    Material m = material({1, 0.5f, 0.25f}, 0.2f, 0.6f, 0.3f, 20);
    m.specularColor = {0.2f, 0.4f, 1};
    m.emission = {0.05f, 0, 0};
    scene.objects = {object("quad", m)};
    Image gl;
    renderReferenceOrSkip(scene, {facingQuad()}, gl);
    if (::testing::Test::IsSkipped()) return;
    const std::uint8_t* centre = gl.at(32, 32);
    EXPECT_EQ(centre[0], 122);
    EXPECT_EQ(centre[1], 66);
    EXPECT_EQ(centre[2], 64);
}

// A light to the upper right of the camera must brighten the top-right quadrant of the image:
// the readback flip (GL's row 0 is the bottom) and the axes are the right way round.
TEST(MesaReference, HarnessPutsRowZeroAtTheTopAndPlusXOnTheRight) {
    Scene scene = baseScene(ShadingMode::Phong, 64, 64);
    scene.ambient = {0, 0, 0};
    scene.lights = {pointLight({1.5f, 1.5f, 0.5f}, {1, 1, 1})};
    scene.objects = {object("quad", material({1, 1, 1}, 0, 1, 0))};
    Image gl;
    renderReferenceOrSkip(scene, {facingQuad()}, gl);
    if (::testing::Test::IsSkipped()) return;
    EXPECT_GT(gl.at(48, 16)[0], gl.at(16, 16)[0] + 20);  // right brighter than left
    EXPECT_GT(gl.at(48, 16)[0], gl.at(48, 48)[0] + 20);  // top brighter than bottom
}

// ---- Shadelab against OpenGL.

TEST(MesaReference, FlatShadedSphereAgrees) {
    Scene scene = baseScene(ShadingMode::Flat);
    scene.lights = {pointLight({2, 2, 3}, {1, 1, 1})};
    scene.objects = {object("sphere:12:24", material({0.9f, 0.45f, 0.2f}))};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, GouraudShadedTorusAgrees) {
    Scene scene = baseScene(ShadingMode::Gouraud);
    scene.lights = {pointLight({2, 3, 3}, {0.9f, 0.9f, 0.8f}),
                    pointLight({-3, -1, 2}, {0.2f, 0.3f, 0.7f})};
    scene.objects = {object("torus", material({0.3f, 0.8f, 0.4f}, 0.1f, 0.7f, 0.6f, 24),
                            rotation({1, 0, 0}, 60))};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, PhongSphereWithTwoAttenuatedColouredLightsAgrees) {
    Scene scene = baseScene(ShadingMode::Phong);
    scene.ambient = {0.2f, 0.2f, 0.25f};
    Light warm = pointLight({1.5f, 1.5f, 1.5f}, {1.0f, 0.7f, 0.4f}, {0.5f, 0.3f, 0.2f});
    warm.specular = {1.0f, 0.9f, 0.6f};
    Light cold = pointLight({-2, -0.5f, 1}, {0.3f, 0.5f, 1.0f}, {1, 0.1f, 0.4f});
    cold.specular = {0.6f, 0.8f, 1.0f};
    scene.lights = {warm, cold};
    Material m = material({0.8f, 0.3f, 0.3f}, 0.15f, 0.7f, 0.6f, 40);
    m.specularColor = {0.9f, 0.8f, 0.3f};
    m.emission = {0.02f, 0.0f, 0.04f};
    scene.objects = {object("sphere:24:48", m)};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, BlinnHighlightOnAPhongShadedSphereAgrees) {
    Scene scene = baseScene(ShadingMode::Phong);
    scene.options.specular = SpecularModel::Blinn;
    scene.lights = {pointLight({-2, 2, 2}, {1, 1, 1}), pointLight({2, -1, 3}, {0.5f, 0.4f, 0.3f})};
    Material m = material({0.2f, 0.4f, 0.9f}, 0.1f, 0.6f, 0.8f, 64);
    m.specularColor = {1.0f, 0.85f, 0.7f};
    scene.objects = {object("sphere:24:48", m)};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, BlinnHighlightOnAGouraudShadedTorusAgrees) {
    Scene scene = baseScene(ShadingMode::Gouraud);
    scene.options.specular = SpecularModel::Blinn;
    scene.lights = {pointLight({1, 2, 3}, {1, 1, 1})};
    scene.objects = {object("torus", material({0.9f, 0.8f, 0.2f}, 0.1f, 0.6f, 0.7f, 16),
                            rotation({1, 1, 0}, 50))};
    expectAgreement(scene, loadMeshes(scene));
}

// A floor under a directional light and a spot light whose cone ends on it: the cone's edge and
// its exponent falloff must land on the same pixels.
TEST(MesaReference, DirectionalAndSpotLightsOnAFloorAgree) {
    for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Gouraud}) {
        SCOPED_TRACE(static_cast<int>(mode));
        Scene scene = baseScene(mode);
        scene.camera = camera({0, 2.2f, 2.6f}, {0, 0, 0});
        Light sun = directionalLight({0.3f, -1, -0.4f}, {0.25f, 0.25f, 0.3f});
        Light spot;
        spot.kind = LightKind::Spot;
        spot.position = {0.3f, 1.5f, 0.2f};
        spot.direction = {-0.2f, -1, -0.1f};
        spot.diffuse = {1.0f, 0.85f, 0.6f};
        spot.specular = {1, 1, 1};
        spot.spotCutoffDeg = 28;
        spot.spotExponent = 6;
        spot.attenuation = {1, 0.1f, 0.05f};
        scene.lights = {sun, spot};
        scene.objects = {object("plane:8", material({0.8f, 0.8f, 0.8f}, 0.1f, 0.8f, 0.3f, 16),
                                kFloorFromPlane * scaling({1.5f, 1.5f, 1.5f}))};
        expectAgreement(scene, loadMeshes(scene), nullptr, nullptr,
                        currentTestName() + (mode == ShadingMode::Phong ? "_phong" : "_gouraud"));
    }
}

// A long, narrow floor receding from the camera, lit by a point light close to its near end:
// the vertex colours (Gouraud) and positions (Phong) vary strongly along each deep triangle,
// where interpolating in screen space and perspective-correctly differ plainly. The whole floor
// stays inside the view (its corners project to x in [10, 246], y in [95, 224]) because Mesa's
// clipper does not keep noperspective varyings linear in screen space on the triangles it cuts
// at the viewport's sides (see ScreenInterpolationOfTrianglesCutByTheViewportSides below).
Scene recedingFloorScene(ShadingMode mode, Interpolation interpolation) {
    Scene scene = baseScene(mode);
    scene.options.interpolation = interpolation;
    scene.camera = camera({0, 1.6f, 4.5f}, {0, 0, -2.5f}, 40);
    scene.ambient = {0.1f, 0.1f, 0.1f};
    // Each light hangs just above a vertex, so that vertex is far brighter than its neighbours.
    scene.lights = {pointLight({0, 0.35f, -0.75f}, {1, 0.9f, 0.7f}, {0.2f, 0, 1}),
                    pointLight({0.55f, 0.35f, -5.25f}, {0.4f, 0.6f, 1.0f}, {0.2f, 0, 1})};
    // plane:4 has cells 0.55 wide and 2.25 deep here: deep enough for the interpolations to part.
    scene.objects = {object("plane:4", material({0.9f, 0.9f, 0.9f}, 0.1f, 0.8f, 0.6f, 12),
                            translation({0, 0, -3}) * kFloorFromPlane * scaling({1.1f, 4.5f, 1}))};
    return scene;
}

TEST(MesaReference, PerspectiveCorrectInterpolationOnARecedingFloorAgrees) {
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        Scene scene = recedingFloorScene(mode, Interpolation::Perspective);
        expectAgreement(scene, loadMeshes(scene), nullptr, nullptr,
                        currentTestName() + (mode == ShadingMode::Phong ? "_phong" : "_gouraud"));
        if (::testing::Test::IsSkipped()) return;
    }
}

// Screen-space interpolation must match GL's noperspective varyings, and must really differ
// from the perspective-correct image (else the test would prove nothing).
TEST(MesaReference, ScreenInterpolationMatchesNoperspectiveAndDiffersFromPerspective) {
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        std::string label =
            currentTestName() + (mode == ShadingMode::Phong ? "_phong" : "_gouraud");
        Scene screen = recedingFloorScene(mode, Interpolation::Screen);
        std::vector<TriangleMesh> meshes = loadMeshes(screen);
        Image shadelabScreen, glScreen;
        expectAgreement(screen, meshes, &shadelabScreen, &glScreen, label);
        if (::testing::Test::IsSkipped()) return;

        Scene perspective = recedingFloorScene(mode, Interpolation::Perspective);
        Image shadelabPerspective = render(perspective, meshes);
        Image glPerspective;
        renderReferenceOrSkip(perspective, meshes, glPerspective);
        ImageDifference shadelabChange =
            compareImages(shadelabScreen, shadelabPerspective, kOffThreshold);
        ImageDifference glChange = compareImages(glScreen, glPerspective, kOffThreshold);
        std::printf(
            "[ metrics  ] %s: screen vs perspective: Shadelab %.2f dB, %.2f%% off; "
            "OpenGL %.2f dB, %.2f%% off\n",
            label.c_str(), shadelabChange.psnrDb, 100.0 * shadelabChange.fractionOverThreshold,
            glChange.psnrDb, 100.0 * glChange.fractionOverThreshold);
        EXPECT_GT(shadelabChange.fractionOverThreshold, 0.05) << label;
        EXPECT_GT(glChange.fractionOverThreshold, 0.05) << label;
    }
}

// Where Mesa cannot be the reference: a triangle that reaches past the viewport's sides is cut
// there by Mesa's clipper, which then does not keep noperspective varyings linear in screen
// space (at pixel (165, 226) below Mesa gives Phong (81, 74, 60) where the exact value is
// (85.7, 78.3, 63.5) and Shadelab's (86, 78, 63)). So Shadelab is held here to the value computed
// from the definition: barycentric weights of the pixel centre in the projected (screen)
// triangle, in double, applied to the eye-space vertex values.
TEST(MesaReference, ScreenInterpolationOfTrianglesCutByTheViewportSidesFollowsTheDefinition) {
    const int probeX = 165, probeY = 226;
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        SCOPED_TRACE(static_cast<int>(mode));
        Scene scene = recedingFloorScene(mode, Interpolation::Screen);
        scene.camera = camera({0, 1.2f, 3}, {0, 0, -3}, 50);
        scene.objects[0].worldFromObject =
            translation({0, 0, -4.5f}) * kFloorFromPlane * scaling({6, 7, 1});
        std::vector<TriangleMesh> meshes = loadMeshes(scene);
        Image shadelabImage = render(scene, meshes);

        const Camera& cam = *scene.camera;
        Mat4 viewFromObject = cam.viewFromWorld() * scene.objects[0].worldFromObject;
        Mat4 clipFromView = cam.clipFromView(1.0f);
        Mat4 normalFromObject = normalMatrix(viewFromObject);
        LightingSetup lighting;
        lighting.ambient = scene.ambient;
        for (const Light& light : scene.lights)
            lighting.lights.push_back(toEyeSpace(light, cam.viewFromWorld()));
        const Material& m = scene.objects[0].material;
        ShadingMesh mesh = buildShadingMesh(meshes[0], NormalMethod::Auto, 180);

        double px = probeX + 0.5, py = probeY + 0.5;
        bool found = false, reachesOutside = false;
        Vec3 exact;
        for (const Triangle& t : mesh.triangles) {
            double sx[3], sy[3];
            Vec3 positionView[3], normalView[3];
            for (int k = 0; k < 3; ++k) {
                positionView[k] = transformPoint(viewFromObject, mesh.positions[t[k]]);
                normalView[k] =
                    normalizeOrZero(transformDirection(normalFromObject, mesh.normals[t[k]]));
                Vec4 clip = clipFromView * Vec4(positionView[k], 1.0f);
                double invW = 1.0 / static_cast<double>(clip.w);
                sx[k] = (static_cast<double>(clip.x) * invW + 1.0) * 0.5 * kSide;
                sy[k] = (1.0 - static_cast<double>(clip.y) * invW) * 0.5 * kSide;
            }
            double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
            double b0 = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
            double b1 = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
            double b[3] = {b0, b1, 1.0 - b0 - b1};
            if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
            Vec3 position, normal, colour;
            for (int k = 0; k < 3; ++k) {
                float weight = static_cast<float>(b[k]);
                position += positionView[k] * weight;
                normal += normalView[k] * weight;
                colour +=
                    evaluateIllumination(lighting, m, positionView[k], normalView[k]) * weight;
                reachesOutside =
                    reachesOutside || sx[k] < 0 || sx[k] > kSide || sy[k] < 0 || sy[k] > kSide;
            }
            exact = mode == ShadingMode::Gouraud
                        ? colour
                        : evaluateIllumination(lighting, m, position, normalizeOrZero(normal));
            found = true;
            break;
        }
        ASSERT_TRUE(found);
        ASSERT_TRUE(reachesOutside) << "the probe must lie in a triangle cut by the viewport";
        const std::uint8_t* got = shadelabImage.at(probeX, probeY);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(got[ch], exact[ch] * 255.0f, 1.0f) << "channel " << ch;

        // For the record only: how far Mesa is from both here (not asserted, so that a Mesa
        // that clips exactly does not fail the test).
        std::string whyNot;
        if (std::optional<Image> gl = renderWithOpenGL(scene, meshes, &whyNot)) {
            const std::uint8_t* mesa = gl->at(probeX, probeY);
            ImageDifference d = compareImages(shadelabImage, *gl, kOffThreshold);
            std::printf(
                "[ metrics  ] %s mode %d at (%d, %d): exact %.1f %.1f %.1f, Shadelab %d "
                "%d %d, Mesa %d %d %d; whole image Shadelab vs Mesa %.2f dB, %.2f%% off\n",
                currentTestName().c_str(), static_cast<int>(mode), probeX, probeY,
                static_cast<double>(exact.x) * 255.0, static_cast<double>(exact.y) * 255.0,
                static_cast<double>(exact.z) * 255.0, got[0], got[1], got[2], mesa[0], mesa[1],
                mesa[2], d.psnrDb, 100.0 * d.fractionOverThreshold);
        }
    }
}

// An open bowl (a sphere cut at z = 0.3, turned so its opening faces up and to the right) seen
// partly through its opening: the inside is made of back faces. Two-sided lighting lights them with
// the flipped normal; one-sided leaves them dark.
TEST(MesaReference, TwoSidedLightingLightsTheInsideOfAnOpenMeshSeenFromBehind) {
    TriangleMesh bowl = cutOpen(loadMesh("sphere:24:48"), 0.3f);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        double mean[2] = {0, 0};
        for (bool twoSided : {true, false}) {
            Scene scene = baseScene(mode);
            scene.options.twoSided = twoSided;
            scene.camera = camera({0.4f, 0.5f, 3.2f}, {0, 0, 0});
            scene.lights = {pointLight({0.5f, 1, 4}, {1, 0.95f, 0.9f}, {1, 0.05f, 0})};
            scene.objects = {object("bowl", material({0.7f, 0.5f, 0.9f}), kBowlTurn)};
            std::string label = currentTestName() + "_mode" +
                                std::to_string(static_cast<int>(mode)) +
                                (twoSided ? "_twosided" : "_onesided");
            Image shadelabImage;
            expectAgreement(scene, {bowl}, &shadelabImage, nullptr, label);
            if (::testing::Test::IsSkipped()) return;
            mean[twoSided ? 0 : 1] = meanValue(shadelabImage);
        }
        EXPECT_GT(mean[0], mean[1] + 5) << "two-sided lighting should brighten the inside";
    }
}

// A plane (facing +Z) seen from -Z, lit from the camera's side: every triangle is a back face.
TEST(MesaReference, TwoSidedLightingLightsAPlaneSeenFromBehind) {
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        double mean[2] = {0, 0};
        for (bool twoSided : {true, false}) {
            Scene scene = baseScene(mode);
            scene.options.twoSided = twoSided;
            scene.camera = camera({0.6f, 0.8f, -2.8f}, {0, 0, 0});
            scene.lights = {pointLight({-0.5f, 1, -1.5f}, {1, 1, 1})};
            scene.objects = {object("plane:8", material({0.4f, 0.9f, 0.6f}))};
            Image shadelabImage;
            expectAgreement(scene, loadMeshes(scene), &shadelabImage, nullptr,
                            currentTestName() + "_mode" + std::to_string(static_cast<int>(mode)) +
                                (twoSided ? "_twosided" : "_onesided"));
            if (::testing::Test::IsSkipped()) return;
            mean[twoSided ? 0 : 1] = meanValue(shadelabImage);
        }
        EXPECT_GT(mean[0], mean[1] + 5) << "two-sided lighting should brighten the back";
    }
}

TEST(MesaReference, BackFaceCullingHidesTheInsideOfAnOpenMeshAndAgrees) {
    TriangleMesh bowl = cutOpen(loadMesh("sphere:24:48"), 0.3f);
    Scene scene = baseScene(ShadingMode::Phong);
    scene.options.cull = CullMode::Back;
    scene.camera = camera({0.4f, 0.5f, 3.2f}, {0, 0, 0});
    scene.lights = {pointLight({0.5f, 1, 4}, {1, 1, 1})};
    scene.objects = {object("bowl", material({0.7f, 0.5f, 0.9f}), kBowlTurn)};
    expectAgreement(scene, {bowl});
}

TEST(MesaReference, FrontFaceCullingShowsTheInsideOfACubeAndAgrees) {
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        Scene scene = baseScene(mode);
        scene.options.cull = CullMode::Front;
        scene.camera = camera({2.8f, 2.2f, 3.6f}, {0, 0, 0});
        scene.lights = {pointLight({1.5f, 2, 2.5f}, {1, 1, 1})};
        scene.objects = {object("cube", material({0.9f, 0.6f, 0.3f}), rotation({0, 1, 0}, 20))};
        expectAgreement(scene, loadMeshes(scene), nullptr, nullptr,
                        currentTestName() + "_mode" + std::to_string(static_cast<int>(mode)));
        if (::testing::Test::IsSkipped()) return;
    }
}

// Non-uniform scale: normals must go through the inverse transpose, on both sides.
TEST(MesaReference, NonUniformlyScaledSphereUsesTheNormalMatrixAndAgrees) {
    Scene scene = baseScene(ShadingMode::Phong);
    scene.lights = {pointLight({2, 2, 3}, {1, 1, 1}),
                    directionalLight({1, 0, -1}, {0.3f, 0.2f, 0.1f})};
    scene.objects = {object("sphere:24:48", material({0.5f, 0.7f, 0.9f}),
                            rotation({0, 0, 1}, 30) * scaling({1.3f, 0.5f, 0.8f}))};
    expectAgreement(scene, loadMeshes(scene));
}

// Two objects that intersect: the depth test must pick the same surface at every pixel.
TEST(MesaReference, IntersectingObjectsResolveByDepthAndAgree) {
    Scene scene = baseScene(ShadingMode::Gouraud);
    scene.camera = camera({1, 1.5f, 3.5f}, {0, 0, 0});
    scene.lights = {pointLight({2, 3, 3}, {1, 1, 1}), pointLight({-3, 0, 1}, {0.3f, 0.3f, 0.5f})};
    scene.objects = {object("torus", material({0.8f, 0.3f, 0.3f})),
                     object("cube", material({0.3f, 0.6f, 0.9f}), scaling({0.6f, 0.6f, 0.6f}))};
    expectAgreement(scene, loadMeshes(scene));
}

// One term at a time: each term of the model is switched off independently on both sides.
TEST(MesaReference, EachTermAloneAgrees) {
    const char* names[] = {"emission", "ambient", "diffuse", "specular"};
    for (int term = 0; term < 4; ++term) {
        Scene scene = baseScene(ShadingMode::Phong);
        scene.options.terms = {term == 0, term == 1, term == 2, term == 3};
        scene.lights = {pointLight({2, 2, 3}, {1, 0.9f, 0.8f})};
        Material m = material({0.9f, 0.5f, 0.2f}, 0.4f, 0.7f, 0.8f, 20);
        m.emission = {0.1f, 0.2f, 0.3f};
        scene.objects = {object("sphere:24:48", m)};
        expectAgreement(scene, loadMeshes(scene), nullptr, nullptr,
                        currentTestName() + "_" + names[term]);
        if (::testing::Test::IsSkipped()) return;
    }
}

TEST(MesaReference, CreasedCubeNormalsAgree) {
    Scene scene = baseScene(ShadingMode::Gouraud);
    scene.options.normals = NormalMethod::Mean;
    scene.options.creaseDeg = 30;
    scene.camera = camera({2.8f, 2.2f, 3.6f}, {0, 0, 0});
    scene.lights = {pointLight({1, 3, 2}, {1, 1, 1})};
    scene.objects = {object("cube", material({0.9f, 0.9f, 0.9f}))};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, SupersampledSrgbImageAgrees) {
    Scene scene = baseScene(ShadingMode::Phong, 128, 128);
    scene.options.ssaa = 3;
    scene.options.srgb = true;
    scene.lights = {pointLight({2, 2, 3}, {1, 1, 1}), pointLight({-2, -1, 1}, {0.2f, 0.3f, 0.6f})};
    scene.objects = {object("torus", material({0.8f, 0.5f, 0.2f}), rotation({1, 0, 0}, 70))};
    expectAgreement(scene, loadMeshes(scene));
}

// Without a camera both sides use resolveCamera's framing; the image is not square.
TEST(MesaReference, AutomaticallyFramedWideImageAgrees) {
    Scene scene = baseScene(ShadingMode::Phong, 320, 200);
    scene.camera.reset();
    scene.lights = {pointLight({3, 4, 5}, {1, 1, 1})};
    scene.objects = {object("torus", material({0.4f, 0.8f, 0.7f}), rotation({1, 0, 0}, 35))};
    expectAgreement(scene, loadMeshes(scene));
}

// Orthographic (w = 1): both sides take the same clip matrix, and perspective-correct
// interpolation is linear; the automatic framing fits the view height, near and far.
TEST(MesaReference, OrthographicFramedImageAgrees) {
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        Scene scene = baseScene(mode, 160, 120);
        scene.camera.reset();
        scene.framing.projection = Projection::Orthographic;
        scene.lights = {pointLight({3, 4, 5}, {1, 1, 1})};
        scene.objects = {object("torus", material({0.8f, 0.6f, 0.3f}), rotation({1, 0, 0}, 50))};
        expectAgreement(scene, loadMeshes(scene));
    }
}

// A headlight (space = camera) is in eye space on both sides.
TEST(MesaReference, CameraSpaceLightAgrees) {
    Scene scene = baseScene(ShadingMode::Phong);
    scene.camera = camera({2.5f, 1.5f, 2.0f}, {0, 0, 0});
    Light head = pointLight({0.5f, 0.5f, 0}, {1, 1, 1});
    head.space = LightSpace::Camera;
    scene.lights = {head};
    scene.objects = {object("torus", material({0.4f, 0.8f, 0.7f}), rotation({1, 0, 0}, 35))};
    expectAgreement(scene, loadMeshes(scene));
}

TEST(MesaReference, StanfordBunnyWithColouredLightsAgrees) {
    if (!std::filesystem::exists(kBunnyPath)) GTEST_SKIP() << kBunnyPath << " is not installed";
    Scene scene = baseScene(ShadingMode::Phong);
    scene.camera.reset();
    Light key = pointLight({3, 4, 5}, {1, 0.85f, 0.7f}, {1, 0.02f, 0.01f});
    Light fill = directionalLight({1, -0.2f, -0.5f}, {0.2f, 0.3f, 0.5f});
    scene.lights = {key, fill};
    Material m = material({0.85f, 0.8f, 0.75f}, 0.1f, 0.7f, 0.4f, 30);
    m.specularColor = {0.9f, 0.9f, 0.6f};
    scene.objects = {object(kBunnyPath, m)};
    expectAgreement(scene, loadMeshes(scene));
}

}  // namespace
}  // namespace shadelab
