// Every pixel explained: for many pixels of several meshes, in every shading mode, specular
// model and light type, the explanation's terms add up (in float, in the renderer's order) to its
// total, and encoding the total gives exactly the pixel that render() writes.
#include "shadelab/explain/pixel_explain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

using MeshEdit = std::function<void(std::vector<TriangleMesh>&)>;

Vec3 clamp01(Vec3 c) {
    return {std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f), std::clamp(c.z, 0.0f, 1.0f)};
}

bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

std::string str(Vec3 v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) +
           ")";
}

// The point's terms summed as the renderer sums them: E + ambient, then each light's diffuse
// and specular in turn.
Vec3 sumOfTerms(const ExplainedPoint& p) {
    Vec3 c{p.emission.x + p.ambient.x, p.emission.y + p.ambient.y, p.emission.z + p.ambient.z};
    for (const LightTerm& t : p.lights) {
        c.x = c.x + t.diffuse.x + t.specular.x;
        c.y = c.y + t.diffuse.y + t.specular.y;
        c.z = c.z + t.diffuse.z + t.specular.z;
    }
    return c;
}

// One sample's explanation is consistent: its terms make its total.
void checkSample(const PixelExplanation& e, const ExplainedSample& s, const std::string& where) {
    if (!s.hit) {
        EXPECT_TRUE(same(s.colour, e.background)) << where;
        return;
    }
    if (e.shading == ShadingMode::Gouraud) {
        ASSERT_EQ(s.points.size(), 3u) << where;
        Vec3 interpolated;
        const float w[3] = {s.points[0].weight, s.points[1].weight, s.points[2].weight};
        for (int k = 0; k < 3; ++k) {
            const ExplainedPoint& p = s.points[k];
            // A clipped piece's corners carry interpolated colours only.
            EXPECT_EQ(p.where.rfind("clipped vertex", 0) == 0, s.clipped) << where;
            if (s.clipped) continue;
            EXPECT_TRUE(same(sumOfTerms(p), p.sum)) << where << " vertex " << k;
            EXPECT_TRUE(same(clamp01(p.sum), p.colour)) << where << " vertex " << k;
        }
        // The rasterizer's interpolation: w0 c0 + w1 c1 + w2 c2 per channel.
        const Vec3 c0 = s.points[0].colour, c1 = s.points[1].colour, c2 = s.points[2].colour;
        interpolated = {w[0] * c0.x + w[1] * c1.x + w[2] * c2.x,
                        w[0] * c0.y + w[1] * c1.y + w[2] * c2.y,
                        w[0] * c0.z + w[1] * c1.z + w[2] * c2.z};
        EXPECT_TRUE(same(interpolated, s.total))
            << where << " " << str(interpolated) << " vs " << str(s.total);
        EXPECT_TRUE(same(s.total, s.colour)) << where;
        EXPECT_NEAR(w[0] + w[1] + w[2], 1.0f, 1e-5f) << where;
        return;
    }
    ASSERT_EQ(s.points.size(), 1u) << where;
    const ExplainedPoint& p = s.points[0];
    EXPECT_EQ(p.where, e.shading == ShadingMode::Flat ? "centroid" : "pixel") << where;
    EXPECT_TRUE(same(sumOfTerms(p), p.sum)) << where;
    EXPECT_TRUE(same(p.sum, s.total)) << where;
    EXPECT_TRUE(same(clamp01(s.total), s.colour)) << where;
    // The top level's terms are the point's.
    EXPECT_TRUE(same(s.ambient, p.ambient)) << where;
    ASSERT_EQ(s.lights.size(), p.lights.size()) << where;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        EXPECT_TRUE(same(s.lights[i].diffuse, p.lights[i].diffuse)) << where;
        EXPECT_TRUE(same(s.lights[i].specular, p.lights[i].specular)) << where;
        // A light that does not reach the point adds nothing.
        if (!p.lights[i].reached) {
            EXPECT_TRUE(same(p.lights[i].diffuse, Vec3{})) << where;
            EXPECT_TRUE(same(p.lights[i].specular, Vec3{})) << where;
        }
    }
}

struct Coverage {
    int hits = 0, misses = 0, backFaces = 0, unreached = 0, clamped = 0, clipped = 0;
};

// Explains pixels of the image args render, in a fixed pseudo-random order, until `wanted`
// covered ones (and checks the uncovered met on the way), each against render()'s image.
Coverage checkPixels(const std::vector<std::string>& args, const MeshEdit& edit = {},
                     int wanted = 200) {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    if (edit) edit(meshes);
    const Image image = render(command.scene, meshes);
    const int width = image.width, height = image.height;
    std::string label;
    for (const std::string& a : args) label += a + " ";
    Coverage coverage;
    std::uint32_t state = 12345;
    for (int attempt = 0; attempt < 8 * wanted && coverage.hits < wanted; ++attempt) {
        state = state * 1664525u + 1013904223u;
        const int x = static_cast<int>((state >> 8) % static_cast<std::uint32_t>(width));
        const int y = static_cast<int>((state >> 20) % static_cast<std::uint32_t>(height));
        const PixelExplanation e = explainPixel(command.scene, meshes, x, y);
        const std::string where = label + "pixel " + std::to_string(x) + "," + std::to_string(y);
        const std::uint8_t* rendered = image.at(x, y);
        EXPECT_EQ(e.pixel[0], rendered[0]) << where;
        EXPECT_EQ(e.pixel[1], rendered[1]) << where;
        EXPECT_EQ(e.pixel[2], rendered[2]) << where;
        if (!image.alpha.empty()) {
            EXPECT_EQ(e.pixel[3], image.alpha[static_cast<std::size_t>(y) * width + x]) << where;
        }
        // round(clamp(encode(total))) is the pixel.
        std::uint8_t encoded[3];
        encodePixel(e.total.x, e.total.y, e.total.z, e.srgb, encoded);
        EXPECT_EQ(encoded[0], e.pixel[0]) << where;
        EXPECT_EQ(encoded[1], e.pixel[1]) << where;
        EXPECT_EQ(encoded[2], e.pixel[2]) << where;
        EXPECT_TRUE(same(clamp01(e.total), e.clamped)) << where;
        for (std::size_t i = 0; i < e.samples.size(); ++i)
            checkSample(e, e.samples[i], where + " sample " + std::to_string(i));
        const ExplainedSample& main = e.samples.at(static_cast<std::size_t>(e.mainSample));
        if (e.samples.size() == 1 && main.hit && e.shading != ShadingMode::Gouraud && !e.hasAlpha) {
            EXPECT_TRUE(same(e.total, main.total)) << where;
        }
        if (e.hit) {
            ++coverage.hits;
            coverage.backFaces += main.backFace ? 1 : 0;
            coverage.clipped += main.clipped ? 1 : 0;
            for (const LightTerm& t : main.lights) coverage.unreached += t.reached ? 0 : 1;
            // Clamped: the pixel, or (Gouraud) a vertex's sum.
            bool clamped = !same(e.clamped, e.total);
            for (const ExplainedPoint& p : main.points) clamped = clamped || !same(p.sum, p.colour);
            coverage.clamped += clamped ? 1 : 0;
            // The arrows start at the point, which projects into the pixel (with screen-space
            // weights the interpolated point is off the pixel's ray: the lecture's artifact).
            EXPECT_FALSE(e.arrows.empty()) << where;
            if (e.interpolation == Interpolation::Perspective)
                for (const ExplainArrow& a : e.arrows) {
                    EXPECT_NEAR(a.from.x, main.at.x, 0.51f) << where;
                    EXPECT_NEAR(a.from.y, main.at.y, 0.51f) << where;
                }
        } else {
            ++coverage.misses;
            EXPECT_TRUE(e.arrows.empty()) << where;
        }
    }
    EXPECT_EQ(coverage.hits, wanted) << label << ": too few covered pixels found";
    return coverage;
}

const char* const kShadings[] = {"flat", "gouraud", "phong"};
const char* const kSpeculars[] = {"phong", "blinn"};

std::vector<std::string> base(const std::string& mesh, const std::string& shading,
                              const std::string& specular) {
    return {mesh,         "--size", "96x72",       "--shading", shading,
            "--specular", specular, "--shininess", "20"};
}

std::vector<std::string> with(std::vector<std::string> args, std::vector<std::string> more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST(PixelExplain, DefaultLightEveryShadingAndSpecularModel) {
    for (const char* shading : kShadings)
        for (const char* specular : kSpeculars)
            checkPixels(base("sphere:12:24", shading, specular));
}

TEST(PixelExplain, PointLightsWithAttenuation) {
    for (const char* shading : kShadings)
        for (const char* specular : kSpeculars)
            checkPixels(
                with(base("torus", shading, specular),
                     {"--light", "type=point position=2,2,3 attenuation=0.5,0.2,0.1", "--light",
                      "type=point position=-3,1,1 diffuse=0.3,0.6,0.9 "
                      "specular=0.5 attenuation=1,0.1,0"}));
}

TEST(PixelExplain, DirectionalLightsAndSRgb) {
    for (const char* shading : kShadings)
        for (const char* specular : kSpeculars)
            checkPixels(with(base("sphere:12:24", shading, specular),
                             {"--srgb", "on", "--light", "type=directional direction=-1,-1,-1",
                              "--light", "type=directional direction=1,0,0.3 intensity=0.4"}));
}

TEST(PixelExplain, SpotLightInsideAndOutsideTheCone) {
    for (const char* shading : kShadings)
        for (const char* specular : kSpeculars) {
            // A narrow cone on the sphere's front: some pixels inside, the rest outside it.
            Coverage c = checkPixels(
                with(base("sphere:16:32", shading, specular),
                     {"--light", "type=spot position=0,0,4 direction=0,0,-1 cutoff=8 exponent=2",
                      "--light", "type=spot position=3,3,3 direction=-1,-1,-1 cutoff=25"}));
            EXPECT_GT(c.unreached, 0) << shading << " " << specular;
        }
}

TEST(PixelExplain, BackFacesOneAndTwoSided) {
    // The plane's back, seen from behind: lit with the flipped normal (two-sided) or not.
    for (const char* shading : kShadings)
        for (const char* sided : {"on", "off"}) {
            Coverage c = checkPixels(
                with(base("plane:3", shading, "phong"), {"--azimuth", "160", "--two-sided", sided,
                                                         "--light", "type=point position=1,1,-2"}));
            EXPECT_EQ(c.backFaces, c.hits) << shading << " " << sided;
        }
}

TEST(PixelExplain, ScreenInterpolationCulledCubeAndBrightLights) {
    for (const char* shading : kShadings) {
        Coverage c =
            checkPixels(with(base("cube", shading, "phong"),
                             {"--interpolation", "screen", "--cull", "back", "--ks", "1", "--light",
                              "type=point position=2,3,4 intensity=3", "--ambient", "0.4"}));
        EXPECT_GT(c.clamped, 0) << shading;
    }
}

TEST(PixelExplain, TrianglesCutByTheNearPlane) {
    // Looking along the plane from just above it, the near plane cuts the triangles under the
    // eye: their pieces are drawn (and explained) from the clipper's vertices.
    for (const char* shading : kShadings) {
        Coverage c =
            checkPixels(with(base("plane:8", shading, "phong"),
                             {"--eye", "0,-0.9,0.25", "--target", "0,1,0", "--near", "0.45"}));
        EXPECT_GT(c.clipped, 0) << shading;
    }
}

TEST(PixelExplain, TermsShownAndEmission) {
    for (const char* shading : kShadings)
        for (const char* terms : {"ambient,specular", "diffuse", "emission,ambient"})
            checkPixels(
                with(base("torus", shading, "blinn"),
                     {"--terms", terms, "--emission", "0.1,0.2,0", "--color", "0.8,0.5,0.2"}),
                {}, 60);
}

TEST(PixelExplain, SsaaSamplesAreBoxFiltered) {
    for (const char* shading : kShadings) {
        RenderCommand command = parseRenderArgs(
            with(base("sphere:12:24", shading, "phong"), {"--ssaa", "3", "--srgb", "on"}),
            RenderCommandKind::Library);
        std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
        // An edge pixel: some samples on the sphere, some on the background.
        const PixelExplanation e = explainPixel(command.scene, meshes, 48, 11);
        ASSERT_EQ(e.samples.size(), 9u);
        EXPECT_EQ(e.mainSample, 4);
        checkPixels(with(base("sphere:12:24", shading, "phong"), {"--ssaa", "3", "--srgb", "on"}),
                    {}, 60);
    }
}

TEST(PixelExplain, BackgroundAlphaAndEdges) {
    for (const char* shading : kShadings)
        checkPixels(with(base("sphere:10:20", shading, "phong"),
                         {"--ssaa", "2", "--background", "0.2,0.3,0.4,0.5"}),
                    {}, 60);
}

TEST(PixelExplain, VertexColoursAndMaterialGroups) {
    // The file's colours per vertex, and two materials on one mesh.
    auto colours = [](std::vector<TriangleMesh>& meshes) {
        TriangleMesh& m = meshes[0];
        m.colors.clear();
        for (const Vec3& p : m.positions)
            m.colors.push_back({0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f - 0.5f * p.z});
        m.colorTriangles = m.triangles;
    };
    auto materials = [](std::vector<TriangleMesh>& meshes) {
        TriangleMesh& m = meshes[0];
        MeshMaterial red, blue;
        red.name = "red";
        red.diffuse = {0.5f, 0, 0};
        red.hasDiffuse = true;
        blue.name = "blue";
        blue.diffuse = {0, 0.15f, 0.3f};
        blue.hasDiffuse = true;
        m.materials = {red, blue};
        m.materialIds.clear();
        for (const Triangle& t : m.triangles)
            m.materialIds.push_back(m.positions[t[0]].x + m.positions[t[1]].x < 0 ? 0u : 1u);
    };
    for (const char* shading : kShadings) {
        checkPixels(base("sphere:12:24", shading, "phong"), colours);
        checkPixels(base("sphere:12:24", shading, "blinn"), materials);
    }
}

TEST(PixelExplain, MaterialGroupsNameTheObjectsTriangle) {
    RenderCommand command =
        parseRenderArgs(base("plane:2", "flat", "phong"), RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    TriangleMesh& m = meshes[0];
    m.materials = {MeshMaterial{}};
    // Every other triangle has the file's material: the groups reorder the triangles.
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        m.materialIds.push_back(t % 2 ? 0u : TriangleMesh::kNoMaterial);
    for (int x = 10; x < 90; x += 7) {
        const PixelExplanation e = explainPixel(command.scene, meshes, x, 36);
        if (!e.hit) continue;
        const ExplainedSample& s = e.samples[0];
        ASSERT_GE(s.triangle, 0);
        ASSERT_LT(s.triangle, static_cast<long>(m.triangles.size()));
        // The centroid is that triangle's.
        const Triangle& t = m.triangles[static_cast<std::size_t>(s.triangle)];
        const Vec3 centroid = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0f;
        EXPECT_NEAR(s.points[0].position.x, centroid.x, 1e-4f);
        EXPECT_NEAR(s.points[0].position.y, centroid.y, 1e-4f);
    }
}

TEST(PixelExplain, DemoSceneAndGalleryScenes) {
    // Several objects, scene lights and materials, as the lecture's figures set them.
    checkPixels({"--size", "160x120"}, {}, 100);
    for (const char* scene : {"06_coloured_lights", "09_mach_bands", "10_interpolation", "12_cap"})
        checkPixels(
            {"--scene", std::string(SHADELAB_SOURCE_DIR) + "/scenes/gallery/" + scene + ".toml"},
            {}, 60);
}

TEST(PixelExplain, NoSurfaceIsTheBackground) {
    RenderCommand command =
        parseRenderArgs(with(base("sphere:8:16", "phong", "phong"), {"--background", "0.25,0.5,1"}),
                        RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    const PixelExplanation e = explainPixel(command.scene, meshes, 0, 0);
    EXPECT_FALSE(e.hit);
    EXPECT_TRUE(same(e.total, Vec3{0.25f, 0.5f, 1.0f}));
    EXPECT_EQ(e.pixel[0], 64);
    EXPECT_EQ(e.pixel[1], 128);
    EXPECT_EQ(e.pixel[2], 255);
    const std::string json = explanationJson(e);
    EXPECT_NE(json.find("\"hit\":false"), std::string::npos) << json;
    EXPECT_NE(json.find("\"pixel\":[64,128,255,255]"), std::string::npos) << json;
    EXPECT_NE(explanationText(e).find("no surface: the background"), std::string::npos);
}

TEST(PixelExplain, PixelOutsideTheImageNamesItsSize) {
    RenderCommand command =
        parseRenderArgs(base("sphere:8:16", "phong", "phong"), RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    for (auto [x, y] : {std::pair{96, 0}, std::pair{0, 72}, std::pair{-1, 5}}) {
        try {
            explainPixel(command.scene, meshes, x, y);
            FAIL() << "no error for " << x << "," << y;
        } catch (const Error& error) {
            EXPECT_EQ(error.kind(), ErrorKind::Usage);
            EXPECT_NE(std::string(error.what()).find("96x72"), std::string::npos) << error.what();
        }
    }
}

TEST(PixelExplain, JsonHasTheContractsKeys) {
    RenderCommand command =
        parseRenderArgs(with(base("sphere:8:16", "gouraud", "blinn"),
                             {"--light", "type=spot position=0,0,4 direction=0,0,-1 cutoff=40"}),
                        RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    const PixelExplanation e = explainPixel(command.scene, meshes, 48, 36);
    ASSERT_TRUE(e.hit);
    const std::string json = explanationJson(e);
    for (const char* key : {"\"x\":48",
                            "\"y\":36",
                            "\"hit\":true",
                            "\"object\":0",
                            "\"triangle\":",
                            "\"shading\":"
                            "\"gouraud\"",
                            "\"position\":[",
                            "\"normal\":[",
                            "\"view\":[",
                            "\"evaluated_at\":\"vertices\"",
                            "\"points\":[{\"where\":\"vertex 0\"",
                            "\"weight\":",
                            "\"colour\":[",
                            "\"ambient\":[",
                            "\"lights\":[{\"index\":0,\"type\":\"spot\"",
                            "\"direction\":[",
                            "\"distance\":",
                            "\"f_att\":",
                            "\"spot\":",
                            "\"L\":[",
                            "\"R\":[",
                            "\"H\":[",
                            "\"V\":[",
                            "\"N\":[",
                            "\"NdotL\":",
                            "\"RdotV\":",
                            "\"NdotH\":",
                            "\"diffuse\":[",
                            "\"specular\":[",
                            "\"total\":[",
                            "\"pixel\":[",
                            "\"arrows\":[{\"name\":\"N\",\"from\":[",
                            "{\"name\":\"H0\""})
        EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
    EXPECT_EQ(json.find("{\"name\":\"R0\""), std::string::npos) << json;
}

}  // namespace
}  // namespace shadelab
