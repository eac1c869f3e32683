// Tests of the STL reader: ASCII and binary detection, vertex welding, ignored facet normals and
// located errors.
#include "shadelab/mesh/stl_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

const std::string kDataDir = SHADELAB_TEST_DATA_DIR;

std::string stlError(const std::string& bytes) {
    try {
        readStl(bytes, "mem.stl");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

// A binary STL with the given corners (three per facet), little-endian as the format requires.
std::string binaryStl(const std::vector<Vec3>& corners, const std::string& header = "") {
    std::string out = header;
    out.resize(80, ' ');
    auto putU32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i) & 0xff));
    };
    auto putFloat = [&](float f) {
        std::uint32_t bits;
        std::memcpy(&bits, &f, 4);
        putU32(bits);
    };
    putU32(static_cast<std::uint32_t>(corners.size() / 3));
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
        for (int k = 0; k < 3; ++k) putFloat(0.0f);  // normal
        for (int k = 0; k < 3; ++k) {
            putFloat(corners[t + k].x);
            putFloat(corners[t + k].y);
            putFloat(corners[t + k].z);
        }
        out += std::string(2, '\0');
    }
    return out;
}

const char* kAsciiTriangle =
    "solid t\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid t\n";

TEST(StlReader, ReadsAsciiAndWeldsCoincidentCorners) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_ascii.stl");
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions.size(), 8u);  // 36 corners, 8 distinct positions
}

TEST(StlReader, ReadsBinaryAndWeldsCoincidentCorners) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_binary.stl");
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions.size(), 8u);
    TriangleMesh ascii = loadMesh(kDataDir + "/good/cube_ascii.stl");
    EXPECT_EQ(mesh.positions, ascii.positions);
    EXPECT_EQ(mesh.triangles, ascii.triangles);
}

TEST(StlReader, WeldingKeepsEveryCornerAtItsPosition) {
    std::vector<Vec3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0},
                                 {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1, 0, 0}};
    TriangleMesh mesh = readStl(binaryStl(corners), "mem.stl");
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.positions.size(), 5u);
    for (std::size_t t = 0; t < 3; ++t) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(mesh.positions[mesh.triangles[t][k]], corners[3 * t + k]);
        }
    }
    EXPECT_EQ(mesh.triangles[1], (Triangle{1, 3, 2}));  // shares the first triangle's edge
}

TEST(StlReader, MinusZeroWeldsWithPlusZero) {
    TriangleMesh mesh = readStl(
        binaryStl({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0f, -0.0f, 0}, {0, 1, 0}, {-1, 0, 0}}),
        "mem.stl");
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.triangles[1][0], 0u);
}

TEST(StlReader, CornersWithNanAreNeverWelded) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/nan_coordinates.stl");
    ASSERT_EQ(mesh.triangles.size(), 2u);
    // The two facets share corners 0 and 2, but corner 2 has a NaN: it is a vertex per facet.
    EXPECT_EQ(mesh.positions.size(), 5u);
    EXPECT_TRUE(std::isnan(mesh.positions[mesh.triangles[0][2]].x));
    EXPECT_EQ(mesh.triangles[1][0], mesh.triangles[0][0]);
    float nan = std::nanf("");
    TriangleMesh twice =
        readStl(binaryStl({{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 0}, {0, 1, 0}, {1, 0, 0}}),
                "mem.stl");
    EXPECT_EQ(twice.positions.size(), 4u);
}

TEST(StlReader, FacetNormalsAreNotKept) {
    EXPECT_FALSE(readStl(kAsciiTriangle, "mem.stl").hasFileNormals());
    EXPECT_FALSE(loadMesh(kDataDir + "/good/cube_binary.stl").hasFileNormals());
}

TEST(StlReader, BinaryWithASolidHeaderIsDetectedBySize) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_binary_solid_header.stl");
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions.size(), 8u);
}

TEST(StlReader, SeveralSolidsAreReadAsOneMesh) {
    std::string two =
        std::string(kAsciiTriangle) + "solid empty\nendsolid empty\n" + kAsciiTriangle;
    TriangleMesh mesh = readStl(two, "mem.stl");
    EXPECT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions.size(), 3u);
}

TEST(StlReader, KeywordsAreCaseInsensitiveAndEndsolidIsOptional) {
    TriangleMesh mesh = readStl(
        "SOLID T\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\n"
        "ENDLOOP\nENDFACET\n",
        "mem.stl");
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(StlReader, AsciiErrorsGiveTheLine) {
    std::string text = kAsciiTriangle;
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string copy = text;
        copy.replace(copy.find(from), from.size(), to);
        return copy;
    };
    EXPECT_EQ(stlError(replaced("vertex 1 0 0", "vertex 1 0 O")),
              "mem.stl:5: bad vertex coordinate 'O'");
    EXPECT_EQ(stlError(replaced("      vertex 0 1 0\n", "")),
              "mem.stl:6: facet has 2 vertices (3 needed)");
    EXPECT_EQ(stlError(replaced("      vertex 0 1 0\n", "vertex 0 1 0\nvertex 1 1 0\n")),
              "mem.stl:7: facet has more than 3 vertices (STL facets are triangles)");
    EXPECT_EQ(stlError(replaced("    endloop\n", "")),
              "mem.stl:7: expected 'vertex' or 'endloop', found 'endfacet'");
    EXPECT_EQ(stlError(replaced("facet normal", "facet")),
              "mem.stl:2: expected 'normal', found '0'");
    EXPECT_EQ(stlError(text.substr(0, 60)),
              "mem.stl:4: the file ends where 'coordinate' was expected");
    EXPECT_EQ(stlError(replaced("endsolid t\n", "endsolid t\ngarbage\n")),
              "mem.stl:10: expected 'solid', found 'garbage'");
}

TEST(StlReader, BinaryCountsMustMatchTheFileSize) {
    std::string stl = binaryStl({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    EXPECT_EQ(stlError(stl.substr(0, stl.size() - 1)),
              "mem.stl: byte 80: binary STL declares 1 triangles, which need 134 bytes, but the "
              "file has 133");
    std::string huge = stl;
    huge[83] = '\x7f';
    EXPECT_EQ(stlError(huge),
              "mem.stl: byte 80: binary STL declares 2130706433 triangles, which need "
              "106535321734 bytes, but the file has 134");
    // Trailing bytes after the last facet are ignored.
    EXPECT_EQ(readStl(stl + "pad", "mem.stl").triangles.size(), 1u);
    EXPECT_EQ(stlError("tiny"),
              "mem.stl: byte 0: not an STL file: no 'solid' keyword, and 4 bytes are too few for "
              "a binary STL (84 at least)");
}

}  // namespace
}  // namespace shadelab
