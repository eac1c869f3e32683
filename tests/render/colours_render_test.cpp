// Rendering the mesh files' materials and colours: pixel values against the illumination model,
// --file-colors off, material settings over the file's, and the tiled pipeline equal to the
// reference.
#include <gtest/gtest.h>

#include <cmath>

#include "shadelab/render/material_groups.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/parameter_table.h"
#include "support/test_meshes.h"
#include "support/test_scenes.h"

namespace shadelab {
namespace {

using testing::gridQuad;
using testing::uvSphere;

// A quad of side 2 facing the camera, left half (x < 0) material 0, right half material 1.
TriangleMesh twoMaterialQuad() {
    TriangleMesh m = gridQuad(1, 4);
    MeshMaterial red, blue;
    red.name = "red";
    red.diffuse = {0.5f, 0, 0};
    red.hasDiffuse = true;
    blue.name = "blue";
    blue.diffuse = {0, 0.15f, 0.3f};
    blue.hasDiffuse = true;
    m.materials = {red, blue};
    for (const Triangle& t : m.triangles) {
        float x = m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x;
        m.materialIds.push_back(x < 0 ? 0u : 1u);
    }
    return m;
}

using testing::facingScene;

const std::uint8_t* pixelAt(const Image& image, int x, int y) { return image.at(x, y); }

void expectPixel(const Image& image, int x, int y, int r, int g, int b) {
    const std::uint8_t* p = pixelAt(image, x, y);
    EXPECT_EQ(int(p[0]), r) << x << "," << y;
    EXPECT_EQ(int(p[1]), g) << x << "," << y;
    EXPECT_EQ(int(p[2]), b) << x << "," << y;
}

TEST(FileMaterials, TwoMaterialQuadHasEachMaterialsModelColour) {
    // Kd (0.5, 0, 0): k_d 0.5, O_d (1, 0, 0): I = I_a k_a O_d + I_d k_d O_d N.L = 0.1 + 0.5 = 0.6
    // -> 153. Kd (0, 0.15, 0.3): k_d 0.3, O_d (0, 0.5, 1): B = 0.1 + 0.3 = 0.4 -> 102, G = 51.
    Scene s = facingScene();
    for (RasterizerKind kind : {RasterizerKind::Reference, RasterizerKind::Tiled})
        for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
            s.options.rasterizer = kind;
            s.options.shading = mode;
            Image image = render(s, {twoMaterialQuad()});
            expectPixel(image, 15, 10, 153, 0, 0);
            expectPixel(image, 24, 10, 0, 51, 102);
            expectPixel(image, 2, 10, 0, 0, 0);  // beside the quad: the background
        }
}

TEST(FileMaterials, FileColoursOffGivesThePlainImage) {
    Scene s = facingScene();
    Image plain = render(s, {gridQuad(1, 4)});
    s.options.fileColors = false;
    Image off = render(s, {twoMaterialQuad()});
    EXPECT_EQ(off.pixels, plain.pixels);
    s.options.fileColors = true;
    Image on = render(s, {twoMaterialQuad()});
    EXPECT_NE(on.pixels, plain.pixels);
}

TEST(FileMaterials, MaterialSettingsWinOverTheFiles) {
    Scene s = facingScene();
    // --color 0,1,0 as the command line sets it: the file's O_d gives way, its k_d stays.
    setParam(*findParameter("material", "color"), s.objects[0].material, Vec3{0, 1, 0});
    Image image = render(s, {twoMaterialQuad()});
    expectPixel(image, 15, 10, 0, 153, 0);  // 0.1 + 0.5
    expectPixel(image, 24, 10, 0, 102, 0);  // 0.1 + 0.3
    // --kd as well: nothing of the file's diffuse is left, the plain image.
    setParam(*findParameter("material", "kd"), s.objects[0].material, 0.7f);
    Image both = render(s, {twoMaterialQuad()});
    Scene plainScene = facingScene();
    plainScene.objects[0].material.color = {0, 1, 0};
    EXPECT_EQ(both.pixels, render(plainScene, {gridQuad(1, 4)}).pixels);
}

TEST(FileMaterials, KsNsAndKeMapOntoTheModel) {
    MeshMaterial f;
    f.specular = {0.2f, 0.4f, 0.8f};
    f.hasSpecular = true;
    f.shininess = 77;
    f.hasShininess = true;
    f.emission = {0.1f, 0.2f, 0.3f};
    f.hasEmission = true;
    f.ambient = {1, 1, 1};
    f.hasAmbient = true;
    Material object;
    Material m = withFileMaterial(object, &f);
    EXPECT_FLOAT_EQ(m.ks, 0.8f);
    EXPECT_FLOAT_EQ(m.specularColor.x, 0.25f);
    EXPECT_FLOAT_EQ(m.specularColor.y, 0.5f);
    EXPECT_FLOAT_EQ(m.specularColor.z, 1.0f);
    EXPECT_FLOAT_EQ(m.shininess, 77);
    EXPECT_FLOAT_EQ(m.emission.z, 0.3f);
    EXPECT_FLOAT_EQ(m.ka, object.ka);  // Ka is not used
    EXPECT_FLOAT_EQ(m.kd, object.kd);  // no Kd: the object's
    // A black Kd: no diffuse, and a white O_d for the ambient term to keep nothing either.
    MeshMaterial black;
    black.hasDiffuse = true;
    Material b = withFileMaterial(object, &black);
    EXPECT_FLOAT_EQ(b.kd, 0);
}

TEST(FileMaterials, TiledEqualsReferenceOnAManyMaterialSphere) {
    TriangleMesh sphere = uvSphere(30, 60);
    for (int k = 0; k < 5; ++k) {
        MeshMaterial m;
        m.name = "m" + std::to_string(k);
        m.diffuse = {0.2f * k, 0.9f - 0.15f * k, 0.5f};
        m.hasDiffuse = true;
        m.specular = {0.3f, 0.3f, 0.1f * k};
        m.hasSpecular = k % 2 == 0;
        m.shininess = 8.0f + 20 * k;
        m.hasShininess = true;
        sphere.materials.push_back(m);
    }
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
        sphere.materialIds.push_back(t % 7 == 6 ? TriangleMesh::kNoMaterial
                                                : static_cast<std::uint32_t>((t / 13) % 5));
    Scene s = facingScene();
    s.objects[0].material.ks = 0.5f;
    s.camera->eye = {0.3f, 0.4f, 3.0f};
    s.options.width = 160;
    s.options.height = 120;
    Light point;
    point.position = {2, 3, 4};
    s.lights.push_back(point);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        s.options.shading = mode;
        s.options.rasterizer = RasterizerKind::Reference;
        Image reference = render(s, {sphere});
        s.options.rasterizer = RasterizerKind::Tiled;
        Image tiled = render(s, {sphere});
        ASSERT_EQ(tiled.pixels, reference.pixels) << "shading " << int(mode);
    }
}

TEST(FileMaterials, GroupsShareTheWholeMeshsSmoothNormals) {
    TriangleMesh sphere = uvSphere(8, 16);
    sphere.materials.resize(2);
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
        sphere.materialIds.push_back(static_cast<std::uint32_t>(t % 2));
    ShadingMesh whole = buildShadingMesh(sphere, NormalMethod::Mean, 180);
    std::vector<MaterialGroup> groups = splitByMaterial(whole, sphere);
    ASSERT_EQ(groups.size(), 2u);
    std::size_t triangles = 0;
    for (const MaterialGroup& g : groups) {
        triangles += g.mesh.triangles.size();
        for (std::size_t t = 0; t < g.mesh.triangles.size(); ++t) {
            const std::size_t source = 2 * t + g.materialId;  // every other triangle
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = g.mesh.triangles[t][k], w = whole.triangles[source][k];
                EXPECT_EQ(g.mesh.positions[v], whole.positions[w]);
                EXPECT_EQ(g.mesh.normals[v], whole.normals[w]);
            }
        }
    }
    EXPECT_EQ(triangles, sphere.triangles.size());
}

}  // namespace
}  // namespace shadelab
