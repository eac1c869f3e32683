// Text encodings of mesh files as editors save them: a UTF-8 byte-order mark is skipped by every
// text reader, and UTF-16 text is named as such instead of parsing as no triangles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const std::string kBom = "\xEF\xBB\xBF";

// One triangle whose first vertex is not at the origin, so that a dropped or misread first
// vertex shows in the positions.
const std::string kObj = "v 2 3 4\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kOff = "OFF\n3 1 0\n2 3 4\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string kPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "2 3 4\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string kStl =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 2 3 4\nvertex 1 0 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n";

class TextEncoding : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_encoding_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& bytes) {
        std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }

    // The Error loading the file throws, or "" (and a failure) when it loads.
    std::string loadError(const std::string& path) {
        try {
            loadMesh(path);
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Input);
            return e.what();
        }
        ADD_FAILURE() << path << " loaded";
        return {};
    }

    fs::path dir_;
};

// UTF-16 code units of ASCII text, little or big endian.
std::string utf16(const std::string& ascii, bool bigEndian) {
    std::string out;
    for (char c : ascii) {
        if (bigEndian) out += '\0';
        out += c;
        if (!bigEndian) out += '\0';
    }
    return out;
}

TEST_F(TextEncoding, AUtf8ByteOrderMarkKeepsTheFirstVertexInEveryTextFormat) {
    const std::pair<const char*, const std::string*> cases[] = {
        {"t.obj", &kObj}, {"t.off", &kOff}, {"t.ply", &kPly}, {"t.stl", &kStl}};
    for (const auto& [name, text] : cases) {
        TriangleMesh mesh = loadMesh(write(name, kBom + *text));
        ASSERT_EQ(mesh.triangles.size(), 1u) << name;
        ASSERT_EQ(mesh.positions.size(), 3u) << name;
        EXPECT_EQ(mesh.positions[mesh.triangles[0][0]], Vec3(2, 3, 4)) << name;
    }
}

TEST_F(TextEncoding, AByteOrderMarkDoesNotShiftLineNumbers) {
    std::string message = loadError(write("bad.obj", kBom + "v 0 0 0\nv 1 0 zz\n"));
    EXPECT_NE(message.find("bad.obj:2:"), std::string::npos) << message;
}

TEST_F(TextEncoding, Utf16FilesAreNamedWithOrWithoutAByteOrderMark) {
    const std::pair<const char*, const std::string*> cases[] = {
        {"t.obj", &kObj}, {"t.off", &kOff}, {"t.ply", &kPly}, {"t.stl", &kStl}};
    for (const auto& [name, text] : cases) {
        for (bool bigEndian : {false, true}) {
            for (bool bom : {false, true}) {
                std::string bytes =
                    (bom ? (bigEndian ? "\xFE\xFF" : "\xFF\xFE") : "") + utf16(*text, bigEndian);
                std::string path = write(name, bytes);
                EXPECT_EQ(loadError(path), path + ": UTF-16 text; save it as UTF-8 or ASCII")
                    << name << (bigEndian ? " big" : " little") << " endian, bom " << bom;
            }
        }
    }
}

TEST_F(TextEncoding, AssimpsUtf16BigEndianBoxIsNamedAsUtf16) {
    const std::string box = "/usr/share/assimp/models/OBJ/box_UTF16BE.obj";
    if (!fs::exists(box)) GTEST_SKIP() << box << " not installed (assimp-testmodels)";
    EXPECT_EQ(loadError(box), box + ": UTF-16 text; save it as UTF-8 or ASCII");
}

}  // namespace
}  // namespace shadelab
