// Tests of what the readers take from files besides geometry: OBJ .mtl materials and usemtl,
// OBJ vertex colours, PLY vertex and face colours.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mtl_reader.h"
#include "shadelab/mesh/obj_reader.h"
#include "shadelab/mesh/ply_reader.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

void expectVec(Vec3 actual, Vec3 expected) {
    EXPECT_FLOAT_EQ(actual.x, expected.x);
    EXPECT_FLOAT_EQ(actual.y, expected.y);
    EXPECT_FLOAT_EQ(actual.z, expected.z);
}

std::string errorOf(auto&& parse) {
    try {
        parse();
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

// A folder of its own for files that name each other (an OBJ and its .mtl).
class ColourFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_colours_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_ / "mat");
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream((dir_ / name).string(), std::ios::binary) << text;
        return (dir_ / name).string();
    }
    fs::path dir_;
};

TEST(MtlReader, ReadsTheModelsValues) {
    auto m = readMtl(
        "# comment\nnewmtl red\nKa 0.1 0.2 0.3\nKd 0.8 0.1 0.05\nKs 0.5\nNs 64\nKe 0 0 0.25\n"
        "illum 2\nd 0.5\nmap_Kd red.png\n\nnewmtl blue\nKd 0 0 1\n",
        "m.mtl");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].name, "red");
    expectVec(m[0].ambient, {0.1f, 0.2f, 0.3f});
    expectVec(m[0].diffuse, {0.8f, 0.1f, 0.05f});
    expectVec(m[0].specular, {0.5f, 0.5f, 0.5f});  // one number is a grey
    expectVec(m[0].emission, {0, 0, 0.25f});
    EXPECT_FLOAT_EQ(m[0].shininess, 64);
    EXPECT_TRUE(m[0].hasAmbient && m[0].hasDiffuse && m[0].hasSpecular && m[0].hasShininess &&
                m[0].hasEmission);
    EXPECT_EQ(m[1].name, "blue");
    EXPECT_TRUE(m[1].hasDiffuse);
    EXPECT_FALSE(m[1].hasSpecular || m[1].hasShininess || m[1].hasEmission || m[1].hasAmbient);
}

TEST(MtlReader, ErrorsNameFileAndLine) {
    EXPECT_EQ(errorOf([] { readMtl("newmtl a\nKd 1 0\n", "m.mtl"); }),
              "m.mtl:2: Kd needs 1 or 3 numbers (r g b)");
    EXPECT_EQ(errorOf([] { readMtl("newmtl a\n\nKs spectral x.rfl\n", "m.mtl"); }),
              "m.mtl:3: Ks needs 1 or 3 numbers (r g b), got 'spectral'");
    EXPECT_EQ(errorOf([] { readMtl("Kd 1 1 1\n", "m.mtl"); }),
              "m.mtl:1: Kd before the first newmtl");
    EXPECT_EQ(errorOf([] { readMtl("newmtl a\nNs\n", "m.mtl"); }),
              "m.mtl:2: Ns needs one number (the exponent)");
}

TEST_F(ColourFiles, ObjMaterialsPerTriangleFromARelativeLibrary) {
    write("mat/lib.mtl", "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n");
    std::string obj = write("quad.obj",
                            "mtllib mat/lib.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                            "f 1 2 3\nusemtl red\nf 1 3 4\nusemtl green\nf 1 2 3 4\n");
    TriangleMesh mesh = loadMesh(obj);
    ASSERT_EQ(mesh.materials.size(), 2u);
    ASSERT_EQ(mesh.materialIds.size(), 4u);
    EXPECT_EQ(mesh.materialIds[0], TriangleMesh::kNoMaterial);  // before any usemtl
    EXPECT_EQ(mesh.materialIds[1], 0u);
    EXPECT_EQ(mesh.materialIds[2], 1u);  // both triangles of the quad
    EXPECT_EQ(mesh.materialIds[3], 1u);
    expectVec(mesh.materials[1].diffuse, {0, 1, 0});
    EXPECT_TRUE(mesh.warnings.empty());
}

TEST_F(ColourFiles, MaterialNamesMayHaveSpaces) {
    write("lib.mtl", "newmtl plain\nKd 1 0 0\nnewmtl name with  spaces \r\nKd 0 1 0\n");
    std::string obj = write("a.obj",
                            "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                            "usemtl name with  spaces   # the second\nf 1 2 3\n");
    TriangleMesh mesh = loadMesh(obj);
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_EQ(mesh.materials[1].name, "name with  spaces");
    ASSERT_EQ(mesh.materialIds.size(), 1u);
    EXPECT_EQ(mesh.materialIds[0], 1u);
    EXPECT_TRUE(mesh.warnings.empty());
}

TEST_F(ColourFiles, MissingLibraryIsAWarningNamingFileAndLine) {
    std::string obj =
        write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nmtllib gone.mtl\nusemtl red\nf 1 2 3\n");
    TriangleMesh mesh = loadMesh(obj);
    EXPECT_EQ(mesh.triangles.size(), 1u);
    EXPECT_FALSE(mesh.hasFileMaterials());
    // One line: the usemtl of a library that could not be read is not reported again.
    ASSERT_EQ(mesh.warnings.size(), 1u);
    EXPECT_EQ(mesh.warnings[0], obj + ":5: cannot read material library " +
                                    (dir_ / "gone.mtl").string() +
                                    " (drawn without its materials)");
}

TEST_F(ColourFiles, ALibraryThatIsNoRegularFileIsNotRead) {
    // A device would be read for ever; a folder is no library either.
    std::string obj = write("a.obj",
                            "mtllib /dev/zero\nmtllib mat\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                            "f 1 2 3\n");
    TriangleMesh mesh = loadMesh(obj);
    ASSERT_EQ(mesh.warnings.size(), 2u);
    EXPECT_EQ(mesh.warnings[0],
              obj + ":1: cannot read material library /dev/zero (drawn without its materials)");
    EXPECT_EQ(mesh.warnings[1], obj + ":2: cannot read material library " +
                                    (dir_ / "mat").string() + " (drawn without its materials)");
}

TEST_F(ColourFiles, UnknownUsemtlKeepsTheObjectsMaterialAndWarnsOnce) {
    write("lib.mtl", "newmtl red\nKd 1 0 0\n");
    std::string obj = write("a.obj",
                            "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl blue\nf 1 2 3\n"
                            "usemtl red\nf 1 2 3\nusemtl blue\nf 1 2 3\n");
    TriangleMesh mesh = loadMesh(obj);
    ASSERT_EQ(mesh.materialIds.size(), 3u);
    EXPECT_EQ(mesh.materialIds[0], TriangleMesh::kNoMaterial);
    EXPECT_EQ(mesh.materialIds[1], 0u);
    EXPECT_EQ(mesh.materialIds[2], TriangleMesh::kNoMaterial);
    ASSERT_EQ(mesh.warnings.size(), 1u);
    EXPECT_EQ(mesh.warnings[0], obj + ":5: usemtl 'blue': no material library defines it");
}

TEST_F(ColourFiles, MalformedLibraryIsAWarningNamingItsLine) {
    std::string mtl = write("bad.mtl", "newmtl a\nKd x\n");
    std::string obj = write("a.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    TriangleMesh mesh = loadMesh(obj);
    EXPECT_EQ(mesh.triangles.size(), 1u);
    EXPECT_TRUE(mesh.materials.empty());
    ASSERT_EQ(mesh.warnings.size(), 1u);
    EXPECT_EQ(mesh.warnings[0],
              mtl + ":2: Kd needs 1 or 3 numbers (r g b), got 'x' (drawn without its materials)");
}

TEST(ObjColours, UsemtlWithoutALibraryIsQuiet) {
    TriangleMesh mesh = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl none\nf 1 2 3\n", "m.obj");
    EXPECT_TRUE(mesh.warnings.empty());
    EXPECT_FALSE(mesh.hasFileMaterials());
}

TEST(ObjColours, VertexColoursAreCornerColours) {
    TriangleMesh mesh = readObj(
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 0.5 0.5 0.5\n"
        "f 1 2 3\nf 2 4 3\n",
        "mem.obj");
    ASSERT_TRUE(mesh.hasFileColors());
    ASSERT_EQ(mesh.colors.size(), 4u);
    expectVec(mesh.colors[0], {1, 0, 0});
    expectVec(mesh.colors[3], {0.5f, 0.5f, 0.5f});
    ASSERT_EQ(mesh.colorTriangles.size(), 2u);
    EXPECT_EQ(mesh.colorTriangles[1], (Triangle{1, 3, 2}));
    EXPECT_FALSE(mesh.faceColors);
    // The position is unchanged by the colour that follows it.
    expectVec(mesh.positions[3], {1, 1, 0});
}

TEST(ObjColours, ColoursAreClampedToZeroOne) {
    TriangleMesh mesh = readObj("v 0 0 0 2 -1 0.5\nv 1 0 0 0 0 0\nv 0 1 0 0 0 0\nf 1 2 3\n", "m");
    expectVec(mesh.colors[0], {1, 0, 0.5f});
}

TEST(ObjColours, SomeVerticesWithoutColourDropTheColoursWithAWarning) {
    TriangleMesh mesh = readObj("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj");
    EXPECT_FALSE(mesh.hasFileColors());
    ASSERT_EQ(mesh.warnings.size(), 1u);
    EXPECT_EQ(mesh.warnings[0], "m.obj: 1 of 3 vertices have a colour; the colours are ignored");
}

TEST(ObjColours, AWeightIsNotAColour) {
    TriangleMesh mesh = readObj("v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1 2 3\n", "m.obj");
    EXPECT_FALSE(mesh.hasFileColors());
    EXPECT_TRUE(mesh.warnings.empty());
}

const char* kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\n";

TEST(PlyColours, UcharVertexColours) {
    std::string text = std::string(kPlyHeader) +
                       "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                       "0 0 0 255 0 0\n1 0 0 0 51 0\n0 1 0 0 0 255\n3 0 1 2\n";
    TriangleMesh mesh = readPly(text, "m.ply");
    ASSERT_TRUE(mesh.hasFileColors());
    expectVec(mesh.colors[0], {1, 0, 0});
    expectVec(mesh.colors[1], {0, 0.2f, 0});
    expectVec(mesh.positions[1], {1, 0, 0});
    EXPECT_EQ(mesh.colorTriangles[0], (Triangle{0, 1, 2}));
    EXPECT_FALSE(mesh.faceColors);
}

TEST(PlyColours, FloatVertexColoursInABinaryFile) {
    std::string text =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property float red\nproperty float green\nproperty float blue\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float v[3][6] = {{0, 0, 0, 0.25f, 0.5f, 1}, {1, 0, 0, 0, 0, 0}, {0, 1, 0, 1, 1, 1}};
    text.append(reinterpret_cast<const char*>(v), sizeof v);
    const unsigned char face[13] = {3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
    text.append(reinterpret_cast<const char*>(face), sizeof face);
    TriangleMesh mesh = readPly(text, "m.ply");
    ASSERT_TRUE(mesh.hasFileColors());
    expectVec(mesh.colors[0], {0.25f, 0.5f, 1});
    expectVec(mesh.positions[2], {0, 1, 0});
}

TEST(PlyColours, FaceColoursGiveEveryTriangleOfTheFaceItsColour) {
    std::string text = std::string(kPlyHeader) +
                       "element face 2\nproperty list uchar int vertex_indices\n"
                       "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
                       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n4 0 1 2 0 0 255 0\n";
    // (The second face repeats a corner: a quad as far as the reader goes.)
    std::string fixed = text;
    fixed.replace(fixed.find("4 0 1 2 0 0 255 0"), 17, "4 0 1 2 1 0 0 255");
    TriangleMesh mesh = readPly(fixed, "m.ply");
    ASSERT_TRUE(mesh.hasFileColors());
    EXPECT_TRUE(mesh.faceColors);
    ASSERT_EQ(mesh.triangles.size(), 3u);
    ASSERT_EQ(mesh.colors.size(), 2u);
    expectVec(mesh.colors[0], {1, 0, 0});
    expectVec(mesh.colors[1], {0, 0, 1});
    EXPECT_EQ(mesh.colorTriangles[0], (Triangle{0, 0, 0}));
    EXPECT_EQ(mesh.colorTriangles[1], (Triangle{1, 1, 1}));
    EXPECT_EQ(mesh.colorTriangles[2], (Triangle{1, 1, 1}));
}

// Debian's assimp-testmodels: what its coloured files carry.
TEST(DebianColours, FilesCarryTheirColours) {
    const fs::path dir = "/usr/share/assimp/models";
    if (!fs::exists(dir / "PLY/float-color.ply")) GTEST_SKIP() << "assimp-testmodels not installed";
    TriangleMesh floatPly = loadMesh((dir / "PLY/float-color.ply").string());
    EXPECT_TRUE(floatPly.hasFileColors());
    TriangleMesh cube = loadMesh((dir / "OBJ/cube_with_vertexcolors.obj").string());
    EXPECT_TRUE(cube.hasFileColors());
    TriangleMesh usemtl = loadMesh((dir / "OBJ/cube_usemtl.obj").string());
    EXPECT_EQ(usemtl.materials.size(), 2u);
    EXPECT_TRUE(usemtl.hasFileMaterials());
    TriangleMesh spider = loadMesh((dir / "OBJ/spider.obj").string());
    EXPECT_GT(spider.materials.size(), 1u);
}

}  // namespace
}  // namespace shadelab
