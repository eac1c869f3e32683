// Rendering the files' vertex and face colours (O_d per vertex): pixel values against the
// illumination model in each shading method, the switches that turn them off, and the tiled
// pipeline equal to the reference.
#include "shadelab/render/vertex_colours.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/parameter_table.h"
#include "support/test_meshes.h"
#include "support/test_scenes.h"

namespace shadelab {
namespace {

using testing::gridQuad;
using testing::uvSphere;

// The quad of side 2 facing the camera, as gridQuad(1, 1): vertices (-1,-1) (1,-1) (-1,1)
// (1,1); triangles {0, 1, 3} (lower right) and {0, 3, 2} (upper left).
TriangleMesh colouredQuad(Vec3 c0, Vec3 c1, Vec3 c2, Vec3 c3) {
    TriangleMesh m = gridQuad(1, 1);
    m.colors = {c0, c1, c2, c3};
    m.colorTriangles = m.triangles;
    return m;
}

// 40x20 pixels; the quad covers columns 15..24 and rows 5..14. One white directional light
// along the view: N.L = 1, no highlight (k_s 0), so I = (I_a k_a + I_d k_d) O_d = 0.8 O_d.
using testing::facingScene;

void expectPixel(const Image& image, int x, int y, int r, int g, int b, const char* what) {
    const std::uint8_t* p = image.at(x, y);
    EXPECT_EQ(int(p[0]), r) << what << " at " << x << "," << y;
    EXPECT_EQ(int(p[1]), g) << what << " at " << x << "," << y;
    EXPECT_EQ(int(p[2]), b) << what << " at " << x << "," << y;
}

constexpr ShadingMode kModes[] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
constexpr RasterizerKind kKinds[] = {RasterizerKind::Reference, RasterizerKind::Tiled};

TEST(VertexColours, OneColourEverywhereIsTheModelWithThatObjectColour) {
    // 0.8 * (1, 0.5, 0.25) = (0.8, 0.4, 0.2) -> (204, 102, 51).
    const Vec3 c{1, 0.5f, 0.25f};
    Scene s = facingScene();
    for (RasterizerKind kind : kKinds)
        for (ShadingMode mode : kModes) {
            s.options.rasterizer = kind;
            s.options.shading = mode;
            Image image = render(s, {colouredQuad(c, c, c, c)});
            expectPixel(image, 20, 10, 204, 102, 51, "uniform");
            expectPixel(image, 16, 6, 204, 102, 51, "uniform");
        }
}

TEST(VertexColours, FlatLightsEachFaceWithTheMeanOfItsCorners) {
    // Red, green, blue, white corners. Lower right {0, 1, 3}: mean (2/3, 2/3, 1/3) times 0.8
    // -> (136, 136, 68); upper left {0, 3, 2}: (2/3, 1/3, 2/3) -> (136, 68, 136).
    Scene s = facingScene();
    s.options.shading = ShadingMode::Flat;
    TriangleMesh quad = colouredQuad({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1});
    for (RasterizerKind kind : kKinds) {
        s.options.rasterizer = kind;
        Image image = render(s, {quad});
        expectPixel(image, 22, 12, 136, 136, 68, "lower right");
        expectPixel(image, 17, 7, 136, 68, 136, "upper left");
    }
}

TEST(VertexColours, GouraudAndPhongInterpolateTheColourAcrossTheFace) {
    // Left corners red, right corners blue: the left column of the quad is red, the right one
    // blue, and in between the mix by the distance across.
    Scene s = facingScene();
    TriangleMesh quad = colouredQuad({1, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1});
    for (RasterizerKind kind : kKinds)
        for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
            s.options.rasterizer = kind;
            s.options.shading = mode;
            Image image = render(s, {quad});
            const std::uint8_t* left = image.at(15, 10);
            const std::uint8_t* right = image.at(24, 10);
            EXPECT_GT(left[0], 190) << int(mode);
            EXPECT_LT(left[2], 15) << int(mode);
            EXPECT_LT(right[0], 15) << int(mode);
            EXPECT_GT(right[2], 190) << int(mode);
            // Pixel centres x = 19.5 and 20.5 are 0.45 and 0.55 of the way across the quad
            // (columns 15 to 25): red 0.8 * 0.55 = 0.44 -> 112 and 0.8 * 0.45 = 0.36 -> 92.
            const std::uint8_t* a = image.at(19, 10);
            const std::uint8_t* b = image.at(20, 10);
            EXPECT_NEAR(a[0], 112, 1) << int(mode);
            EXPECT_NEAR(a[2], 92, 1) << int(mode);
            EXPECT_NEAR(b[0], 92, 1) << int(mode);
            EXPECT_EQ(a[1], 0);
        }
}

TEST(VertexColours, FaceColoursColourWholeFacesInEveryMethod) {
    TriangleMesh quad = gridQuad(1, 1);
    quad.colors = {{0.5f, 1, 0}, {0, 0.25f, 1}};
    quad.colorTriangles = {{0, 0, 0}, {1, 1, 1}};
    quad.faceColors = true;
    Scene s = facingScene();
    for (RasterizerKind kind : kKinds)
        for (ShadingMode mode : kModes) {
            s.options.rasterizer = kind;
            s.options.shading = mode;
            Image image = render(s, {quad});
            expectPixel(image, 22, 12, 102, 204, 0, "first face");
            expectPixel(image, 17, 7, 0, 51, 204, "second face");
        }
}

TEST(VertexColours, FileColoursOffOrASetColourGiveThePlainImage) {
    TriangleMesh quad = colouredQuad({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1});
    for (ShadingMode mode : kModes) {
        Scene s = facingScene();
        s.options.shading = mode;
        Image plain = render(s, {gridQuad(1, 1)});
        s.options.fileColors = false;
        EXPECT_EQ(render(s, {quad}).pixels, plain.pixels);
        s.options.fileColors = true;
        EXPECT_NE(render(s, {quad}).pixels, plain.pixels);
        // --color as the command line sets it wins over the file's colours.
        setParam(*findParameter("material", "color"), s.objects[0].material, Vec3{1, 1, 1});
        EXPECT_EQ(render(s, {quad}).pixels, plain.pixels);
    }
}

TEST(VertexColours, SplitsVerticesWhoseCornersDisagree) {
    TriangleMesh quad = gridQuad(1, 1);
    quad.colors = {{1, 0, 0}, {0, 1, 0}};
    quad.colorTriangles = {{0, 0, 0}, {1, 1, 1}};
    ShadingMesh whole = buildShadingMesh(quad, NormalMethod::Mean, 180);
    ColouredShadingMesh c = withFileColours(whole, quad);
    // Vertices 0 and 3 are shared by both faces: each gets a copy for the second colour.
    EXPECT_EQ(c.mesh.positions.size(), 6u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(c.vertexColours[c.mesh.triangles[0][k]], (Vec3{1, 0, 0}));
        EXPECT_EQ(c.vertexColours[c.mesh.triangles[1][k]], (Vec3{0, 1, 0}));
        EXPECT_EQ(c.mesh.positions[c.mesh.triangles[1][k]], quad.positions[quad.triangles[1][k]]);
    }
}

// A sphere with a random colour per vertex (and materials on some runs), seen from close
// enough that triangles are clipped, lit two-sided and one-sided: the two pipelines agree to
// the bit.
TEST(VertexColours, TiledEqualsReferenceOnAColouredSphere) {
    TriangleMesh sphere = uvSphere(24, 48);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0, 1);
    for (std::size_t i = 0; i < sphere.positions.size(); ++i)
        sphere.colors.push_back({unit(random), unit(random), unit(random)});
    sphere.colorTriangles = sphere.triangles;
    TriangleMesh withMaterials = sphere;
    MeshMaterial shiny;
    shiny.specular = {0.9f, 0.8f, 0.2f};
    shiny.hasSpecular = true;
    shiny.shininess = 40;
    shiny.hasShininess = true;
    withMaterials.materials = {shiny};
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
        withMaterials.materialIds.push_back(t % 3 == 0 ? 0u : TriangleMesh::kNoMaterial);
    Scene s = facingScene();
    s.objects[0].material.ks = 0.5f;
    s.objects[0].material.emission = {0.05f, 0, 0.02f};
    s.camera->eye = {0.3f, 0.4f, 1.3f};
    s.camera->nearPlane = 0.5f;  // inside the sphere: the nearest triangles are cut
    s.options.width = 160;
    s.options.height = 120;
    Light point;
    point.position = {2, 3, 4};
    s.lights.push_back(point);
    // A second, plain object beside it: drawn with one colour in the same frame.
    s.objects.push_back({"", translation({1.5f, 0, -1}), s.objects[0].material});
    for (const TriangleMesh* mesh : {&sphere, &withMaterials})
        for (bool twoSided : {true, false})
            for (ShadingMode mode : kModes)
                for (Interpolation interp : {Interpolation::Perspective, Interpolation::Screen}) {
                    s.options.twoSided = twoSided;
                    s.options.shading = mode;
                    s.options.interpolation = interp;
                    s.options.rasterizer = RasterizerKind::Reference;
                    RenderStats refStats, tiledStats;
                    Image reference = render(s, {*mesh, uvSphere(10, 20)}, &refStats);
                    s.options.rasterizer = RasterizerKind::Tiled;
                    Image tiled = render(s, {*mesh, uvSphere(10, 20)}, &tiledStats);
                    ASSERT_EQ(tiled.pixels, reference.pixels)
                        << "shading " << int(mode) << " interpolation " << int(interp)
                        << " two-sided " << twoSided;
                    EXPECT_GT(refStats.trianglesClipped, 0u);
                    EXPECT_EQ(tiledStats.pixelsCovered, refStats.pixelsCovered);
                }
}

// Debian's assimp-testmodels with colours or coloured materials show them: pixels whose channels
// differ (a grey mesh under a white light has none), and none without the file's colours.
TEST(VertexColours, DebianColouredFilesShowTheirColours) {
    const std::filesystem::path dir = "/usr/share/assimp/models";
    if (!std::filesystem::exists(dir / "OBJ/cube_with_vertexcolors.obj"))
        GTEST_SKIP() << "assimp-testmodels not installed";
    auto colouredPixels = [](const Image& image) {
        int n = 0;
        for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3)
            n += image.pixels[i] != image.pixels[i + 1] ||
                 image.pixels[i + 1] != image.pixels[i + 2];
        return n;
    };
    for (const char* name :
         {"OBJ/cube_with_vertexcolors.obj", "OBJ/regr01.obj", "PLY/float-color.ply"}) {
        std::vector<TriangleMesh> meshes = {loadMesh((dir / name).string())};
        Scene s;
        s.objects.push_back({(dir / name).string(), Mat4::identity(), Material{}});
        s.options.width = 64;
        s.options.height = 48;
        Light dim;  // regr01's pale site plane would be white under the default light
        dim.kind = LightKind::Directional;
        dim.direction = {-0.3f, -0.5f, -1};
        dim.diffuse = dim.specular = {0.5f, 0.5f, 0.5f};
        s.lights = {dim};
        for (ShadingMode mode : kModes) {
            s.options.shading = mode;
            s.options.fileColors = true;
            EXPECT_GT(colouredPixels(render(s, meshes)), 20) << name << " shading " << int(mode);
            s.options.fileColors = false;
            EXPECT_EQ(colouredPixels(render(s, meshes)), 0) << name << " shading " << int(mode);
        }
    }
}

}  // namespace
}  // namespace shadelab
