// Tests of the OBJ reader: statements, index forms, normals, numbers and located errors.
#include "shadelab/mesh/obj_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {
namespace {

const std::string kDataDir = SHADELAB_TEST_DATA_DIR;

// The message of the Error that parsing text throws; fails the test if it does not throw one.
std::string objError(const std::string& text) {
    try {
        readObj(text, "mem.obj");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
}

TEST(ObjReader, ReadsPositionsAndTriangles) {
    TriangleMesh mesh = readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mem.obj");
    ASSERT_EQ(mesh.positions.size(), 3u);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    EXPECT_EQ(mesh.positions[1], Vec3(1, 0, 0));
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_FALSE(mesh.hasFileNormals());
}

TEST(ObjReader, NegativeIndicesCountFromTheEnd) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/quad.obj");
    ASSERT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 3}));
    // Relative indices count from the vertices read so far, not from the end of the file.
    TriangleMesh later =
        readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n", "mem.obj");
    ASSERT_EQ(later.triangles.size(), 2u);
    EXPECT_EQ(later.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(later.triangles[1], (Triangle{0, 1, 3}));
}

TEST(ObjReader, PolygonsAreSplitAsAFanFromTheFirstCorner) {
    TriangleMesh mesh =
        readObj("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", "mem.obj");
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 3}));
    EXPECT_EQ(mesh.triangles[2], (Triangle{0, 3, 4}));
}

TEST(ObjReader, NormalsAreKeptWhenEveryFaceHasThem) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/quad.obj");
    ASSERT_TRUE(mesh.hasFileNormals());
    ASSERT_EQ(mesh.normals.size(), 1u);
    EXPECT_EQ(mesh.normals[0], Vec3(0, 0, 1));
    ASSERT_EQ(mesh.normalTriangles.size(), mesh.triangles.size());
    for (const Triangle& t : mesh.normalTriangles) EXPECT_EQ(t, (Triangle{0, 0, 0}));
}

TEST(ObjReader, NormalsAreDroppedWhenAnyFaceLacksThem) {
    TriangleMesh mesh = readObj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2 4 3\n", "mem.obj");
    EXPECT_EQ(mesh.triangles.size(), 2u);
    EXPECT_FALSE(mesh.hasFileNormals());
    EXPECT_TRUE(mesh.normals.empty());
    // A face that gives normals for only some corners counts as a face without normals.
    TriangleMesh partial =
        readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3\n", "mem.obj");
    EXPECT_FALSE(partial.hasFileNormals());
}

TEST(ObjReader, AllFourCornerFormsIndexPositionsByTheVertexIndex) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_mixed_forms.obj");
    EXPECT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions[1], Vec3(1, -1, -1));      // the w after it is ignored
    EXPECT_EQ(mesh.triangles[2], (Triangle{5, 1, 3}));  // "f 6/1 2/2 4/3 8/1"
    EXPECT_EQ(mesh.triangles[4], (Triangle{0, 1, 5}));  // "f 1//1 2//1 6//1 5//1"
    EXPECT_EQ(mesh.triangles[6], (Triangle{2, 6, 7}));  // "f 3/1/1 7/2/1 8/3/1 4/1/1"
    EXPECT_EQ(mesh.triangles[8], (Triangle{0, 2, 3}));  // continued over two lines
    EXPECT_FALSE(mesh.hasFileNormals());                // the first face has none
}

TEST(ObjReader, SharedVerticesStaySharedWhateverTheTextureAndNormalIndices) {
    // Two faces share vertices 2 and 3 but give them different texture coordinates and
    // normals: there are still 4 positions, and the triangles share indices 1 and 2.
    TriangleMesh mesh = readObj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\nvn 0 0 -1\n"
        "f 1/1/1 2/1/1 3/1/1\nf 2/2/2 4/2/2 3/2/2\n",
        "mem.obj");
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{1, 3, 2}));
    ASSERT_TRUE(mesh.hasFileNormals());
    EXPECT_EQ(mesh.normalTriangles[0], (Triangle{0, 0, 0}));
    EXPECT_EQ(mesh.normalTriangles[1], (Triangle{1, 1, 1}));
}

TEST(ObjReader, IgnoresStatementsThatAreNotGeometry) {
    TriangleMesh mesh = readObj(
        "# comment\nmtllib a.mtl\no thing\ng group\ns 1\nusemtl red\nvt 0.5 0.5\nvp 1 2\n"
        "cstype bezier\nl 1 2\np 1\n\n   \nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # trailing\n",
        "mem.obj");
    EXPECT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(ObjReader, AcceptsAnOptionalWAndTrailingVertexColours) {
    TriangleMesh mesh = readObj("v 0 0 0 1\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nf 1 2 3\n", "mem.obj");
    EXPECT_EQ(mesh.positions[0], Vec3(0, 0, 0));
    EXPECT_EQ(mesh.positions[1], Vec3(1, 0, 0));
}

TEST(ObjReader, AcceptsCrlfLineEndingsTabsAndNoFinalNewline) {
    TriangleMesh mesh = readObj("v 0 0 0\r\nv\t1 0 0\r\nv 0 1 0\r\nf 1 2 3", "mem.obj");
    EXPECT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(ObjReader, ForwardReferencesResolveAtTheEndOfTheFile) {
    TriangleMesh mesh = readObj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "mem.obj");
    EXPECT_EQ(mesh.triangles.size(), 1u);
    // ... and are reported at the face's line when the vertices never come.
    EXPECT_EQ(objError("v 0 0 0\nf 1 2 3\nv 1 0 0\n"),
              "mem.obj:2: vertex index 3 is out of range (the file has 2)");
}

TEST(ObjReader, ErrorsNameThePathAndLine) {
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\n\nf 1 2 -3\n"),
              "mem.obj:4: vertex index -3 reaches before the first vertex (2 so far)");
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
              "mem.obj:4: vertex index 0 (OBJ indices start at 1)");
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"),
              "mem.obj:4: face has 2 vertices (at least 3 needed)");
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\nv 0 1\n"),
              "mem.obj:3: vertex has 2 coordinates (3 needed)");
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 zero\n"), "mem.obj:2: bad vertex coordinate 'zero'");
    EXPECT_EQ(objError("v 0 0 0 x\n"), "mem.obj:1: unexpected 'x' after the vertex coordinates");
    EXPECT_EQ(objError("v 0 0 0\nf 1/1/1/1 1 1\n"),
              "mem.obj:2: bad face corner '1/1/1/1' (expected v, v/vt, v//vn or v/vt/vn)");
    EXPECT_EQ(objError("v 0 0 0\nf 1 1 1x\n"),
              "mem.obj:2: bad face corner '1x' (expected v, v/vt, v//vn or v/vt/vn)");
    EXPECT_EQ(objError("v 0 0 0\nvt 0 0\nf 1/1 1/2 1/1\n"),
              "mem.obj:3: texture coordinate index 2 is out of range (the file has 1)");
    EXPECT_EQ(objError("v 0 0 0\nf 1//1 1//1 1//1\n"),
              "mem.obj:2: normal index 1 is out of range (the file has 0)");
    EXPECT_EQ(objError("v 0 0 0\nf 1 1 99999999999999999999\n"),
              "mem.obj:2: bad face corner '99999999999999999999' (expected v, v/vt, v//vn or "
              "v/vt/vn)");
    EXPECT_EQ(objError("v 0 0 0\nf 1 1 -9223372036854775808\n"),
              "mem.obj:2: vertex index -9223372036854775808 reaches before the first vertex (1 "
              "so far)");
    EXPECT_EQ(objError("v 0 0 0\nf 1 1 4000000000\n"),
              "mem.obj:2: vertex index 4000000000 is beyond the limit of 50000000");
}

TEST(ObjReader, BinaryGarbageInAMessageStaysOnOneLine) {
    std::string message = objError(std::string("v 0 0 \x01\n\x7f\xff\n", 11));
    EXPECT_EQ(message, "mem.obj:1: bad vertex coordinate '\\x01'");
    EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(ObjReader, KeepsNonFiniteCoordinates) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/nan_coordinates.obj");
    ASSERT_EQ(mesh.positions.size(), 5u);
    EXPECT_EQ(mesh.triangles.size(), 3u);
    EXPECT_TRUE(std::isnan(mesh.positions[3].x));
    EXPECT_TRUE(std::isinf(mesh.positions[4].y));
    Bounds bounds = computeBounds(mesh);
    EXPECT_FALSE(bounds.empty);
    EXPECT_EQ(bounds.min, Vec3(0, 0, 0));
    EXPECT_EQ(bounds.max, Vec3(1, 1, 0));
}

TEST(ObjReader, NumbersAreReadAsStrtodReadsThem) {
    TriangleMesh mesh = readObj(
        "v +1 -2. .5\nv 1e2 2.E-1 -3.5e+1\nv 1e-50 1e40 -1e40\nv -0 0.000001 123456789012\n"
        "f 1 2 3\n",
        "mem.obj");
    EXPECT_EQ(mesh.positions[0], Vec3(1, -2, 0.5f));
    EXPECT_EQ(mesh.positions[1], Vec3(100, 0.2f, -35));
    // Beyond float range: zero and infinities, as strtof gives, not an error.
    EXPECT_EQ(mesh.positions[2].x, 0.0f);
    EXPECT_EQ(mesh.positions[2].y, INFINITY);
    EXPECT_EQ(mesh.positions[2].z, -INFINITY);
    EXPECT_TRUE(std::signbit(mesh.positions[3].x));
    EXPECT_EQ(mesh.positions[3].y, 0.000001f);
    EXPECT_EQ(mesh.positions[3].z, 123456789012.0f);
}

// The reader's own float conversion has a fast path; it must round exactly as strtof does.
TEST(ObjReader, CoordinatesRoundExactlyLikeStrtof) {
    std::mt19937_64 random(12345);
    char text[64];
    for (int i = 0; i < 200000; ++i) {
        std::uint64_t digits = random() % 10'000'000'000ull;
        int exponent = static_cast<int>(random() % 60) - 30;
        int decimals = static_cast<int>(random() % 12);
        const char* sign = random() % 2 ? "-" : "";
        switch (i % 3) {
            case 0:
                std::snprintf(text, sizeof text, "%s%llue%d", sign,
                              static_cast<unsigned long long>(digits), exponent);
                break;
            case 1:
                std::snprintf(text, sizeof text, "%s%.*f", sign, decimals,
                              static_cast<double>(digits) * 1e-6);
                break;
            default:
                std::snprintf(text, sizeof text, "%s%.9g", sign,
                              std::ldexp(static_cast<double>(digits), exponent));
                break;
        }
        float parsed = 0;
        ASSERT_TRUE(detail::parseFloat(text, parsed)) << text;
        float expected = std::strtof(text, nullptr);
        ASSERT_EQ(std::memcmp(&parsed, &expected, sizeof parsed), 0)
            << text << ": " << parsed << " vs " << expected;
    }
}

// Numbers where a hand-written conversion goes wrong: the extremes of the float range, values
// halfway between two floats, more digits than a 64-bit mantissa holds, leading zeros, the
// short forms, and inf / nan. Each must give strtof's bits, through the reader as a whole too.
TEST(ObjReader, TrickyNumbersReadExactlyAsStrtofReadsThem) {
    const char* const kNumbers[] = {"0",
                                    "-0",
                                    "0.0",
                                    "-0.0",
                                    ".5",
                                    "-.5",
                                    "5.",
                                    "+5",
                                    "+.5e1",
                                    "00000.5",
                                    "0.000001",
                                    "1e-45",
                                    "-1e-45",
                                    "1.4e-45",
                                    "7e-46",
                                    "8e-46",
                                    "1e-46",
                                    "1.17549435e-38",
                                    "1.1754942e-38",
                                    "3.4028235e38",
                                    "3.40282356e38",
                                    "3.4028236e38",
                                    "1e38",
                                    "1e39",
                                    "-1e39",
                                    "1e-50",
                                    "1e22",
                                    "1e23",
                                    "1e-22",
                                    "1e-23",
                                    "16777216",
                                    "16777217",
                                    "16777218",
                                    "33554435",
                                    "1.00000005960464477539",
                                    "1.0000000596046448",
                                    "1.0000000596046449",
                                    "0.1",
                                    "0.2",
                                    "0.3",
                                    "0.30000001192092896",
                                    "9007199254740993",
                                    "9007199254740992.5",
                                    "1234567890123456789",
                                    "12345678901234567890",
                                    "123456789012345678901234567890",
                                    "0.000000000000000000000000000000000000000000001234",
                                    "4.9406564584124654e-324",
                                    "1E5",
                                    "1e+5",
                                    "1e05",
                                    "-2.5E-3",
                                    "0.296502",
                                    "-0.907931",
                                    "340282346638528859811704183"
                                    "484516925440.0",
                                    "inf",
                                    "-inf",
                                    "INF",
                                    "Infinity",
                                    "-infinity",
                                    "nan",
                                    "NaN",
                                    "-nan"};
    for (const char* text : kNumbers) {
        float parsed = 0;
        ASSERT_TRUE(detail::parseFloat(text, parsed)) << text;
        float expected = std::strtof(text, nullptr);
        if (std::isnan(expected)) {
            EXPECT_TRUE(std::isnan(parsed)) << text;
            continue;
        }
        EXPECT_EQ(std::memcmp(&parsed, &expected, sizeof parsed), 0)
            << text << ": " << parsed << " vs " << expected;
        TriangleMesh mesh = readObj(
            std::string("v ") + text + " 0 " + text + "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mem.obj");
        EXPECT_EQ(std::memcmp(&mesh.positions[0].x, &expected, sizeof expected), 0) << text;
        EXPECT_EQ(std::memcmp(&mesh.positions[0].z, &expected, sizeof expected), 0) << text;
    }
    // Not numbers as a whole: refused, as before the fast path.
    for (const char* text : {"", "+", "-", ".", "e5", "1e", "1e+", "1.5x", "0x10", "--1", "+-1",
                             "1..2", "1e5.5", " 1"}) {
        float parsed = 0;
        EXPECT_FALSE(detail::parseFloat(text, parsed)) << "'" << text << "'";
    }
}

// The reader takes the usual lines ("v X Y Z", "f A B C", "f A/B/C ...") on a fast path and
// anything else (here: a comment at the end of every line) on the general path; both must give
// the same mesh, bit for bit, and the same first error.
TEST(ObjReader, TheFastPathAndTheGeneralPathReadTheSameMesh) {
    std::mt19937_64 random(2024);
    auto number = [&] {
        char text[64];
        double v = std::ldexp(static_cast<double>(random() % 2000001) - 1000000.0,
                              static_cast<int>(random() % 40) - 30);
        switch (random() % 4) {
            case 0:
                std::snprintf(text, sizeof text, "%.6f", v);
                break;
            case 1:
                std::snprintf(text, sizeof text, "%.9g", v);
                break;
            case 2:
                std::snprintf(text, sizeof text, "%.17e", v);
                break;
            default:
                std::snprintf(text, sizeof text, "%.3E", v);
                break;
        }
        return std::string(text);
    };
    std::vector<std::string> lines;
    int vertices = 0, normals = 0, texCoords = 0;
    for (int i = 0; i < 3000; ++i) {
        unsigned kind = random() % 8;
        if (kind < 3 || vertices < 3) {
            lines.push_back("v " + number() + " " + number() + (random() % 2 ? "\t" : " ") +
                            number());
            ++vertices;
        } else if (kind == 3) {
            lines.push_back("vn " + number() + " " + number() + " " + number());
            ++normals;
        } else if (kind == 4) {
            lines.push_back("vt " + number() + " " + number());
            ++texCoords;
        } else {
            int corners = 3 + static_cast<int>(random() % 20);  // past the fast path's 16 too
            unsigned form = random() % 4;
            std::string line = "f";
            for (int k = 0; k < corners; ++k) {
                int v = 1 + static_cast<int>(random() % static_cast<unsigned>(vertices));
                std::string corner =
                    random() % 4 == 0 ? std::to_string(v - vertices - 1) : std::to_string(v);
                if ((form == 1 || form == 3) && texCoords > 0)
                    corner += "/" + std::to_string(1 + random() % texCoords);
                else if (form == 1 || form == 3)
                    corner += "/";
                if (form >= 2 && normals > 0) {
                    if (form == 2) corner += "/";
                    corner += "/" + std::to_string(1 + random() % normals);
                }
                line += " " + corner;
            }
            lines.push_back(line);
        }
    }
    std::string fast, general;
    for (const std::string& line : lines) {
        fast += line + (random() % 3 == 0 ? "\r\n" : "\n");
        general += line + " # general\n";
    }
    TriangleMesh a = readObj(fast, "mem.obj");
    TriangleMesh b = readObj(general, "mem.obj");
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    ASSERT_EQ(a.normals.size(), b.normals.size());
    EXPECT_EQ(
        std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.normalTriangles, b.normalTriangles);
    // The same errors whichever path meets them.
    for (const char* bad :
         {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "v 0 0 0\nf 1 1 -2\n",
          "v 0 0 0\nv 1 0 0\nf 1 2\n", "v 0 0 0\nf 1 1 1/1\n", "v 0 0 0\nf 1 1 1//1\n", "v 0 0\n",
          "v 0 0 0 0 0 x\n", "v 0 0 0\nf 1 1 1x\n", "v 0 0 0\nf 1 1 5\n"}) {
        std::string commented;
        for (std::string_view rest = bad; !rest.empty();) {
            std::size_t newline = rest.find('\n');
            commented += std::string(rest.substr(0, newline)) + " # c\n";
            rest.remove_prefix(newline + 1);
        }
        EXPECT_EQ(objError(bad), objError(commented)) << bad;
    }
}

TEST(ObjReader, BunnyLoadsWithTheExpectedCounts) {
    const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
    if (!std::filesystem::exists(bunny)) GTEST_SKIP() << bunny << " not installed (glmark2-data)";
    TriangleMesh mesh = loadMesh(bunny);
    EXPECT_EQ(mesh.positions.size(), 34835u);
    EXPECT_EQ(mesh.triangles.size(), 69666u);
    EXPECT_FALSE(mesh.hasFileNormals());
    // Its speed is bench/'s (shadelab_read_bench), not asserted here.
}

}  // namespace
}  // namespace shadelab
