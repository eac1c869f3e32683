// Tests of the OFF reader: header variants, comments, polygons, and counts checked before
// anything is allocated.
#include "shadelab/mesh/off_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

const std::string kDataDir = SHADELAB_TEST_DATA_DIR;

std::string offError(const std::string& text) {
    try {
        readOff(text, "mem.off");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
}

const std::string kTriangleBody = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(OffReader, ReadsATetrahedronIgnoringFaceColours) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/tetrahedron.off");
    ASSERT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 4u);
    EXPECT_EQ(mesh.positions[3], Vec3(1, -1, -1));
    EXPECT_EQ(mesh.triangles[3], (Triangle{1, 2, 3}));
    // Counter-clockwise seen from outside: every face normal points away from the centre.
    for (const Triangle& t : mesh.triangles) {
        Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
        EXPECT_GT(dot(faceNormalScaled(mesh, t), centroid), 0.0f);
    }
}

TEST(OffReader, AcceptsCountsOnTheHeaderLineAndFanTriangulatesQuads) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_inline_header.off");
    EXPECT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 4, 6}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, 6, 2}));
}

TEST(OffReader, HeaderVariantsWithExtraVertexValuesAreAccepted) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/noff_square.off");
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.positions[2], Vec3(1, 1, 0));
    EXPECT_EQ(mesh.triangles.size(), 2u);
    EXPECT_FALSE(mesh.hasFileNormals());
    for (const char* header : {"COFF", "STOFF", "CNOFF", "STCNOFF"}) {
        EXPECT_EQ(readOff(std::string(header) + "\n3 1 0\n0 0 0 9 9 9 9\n1 0 0 9 9 9 9\n"
                                                "0 1 0 9 9 9 9\n3 0 1 2\n",
                          "mem.off")
                      .triangles.size(),
                  1u)
            << header;
    }
}

TEST(OffReader, TheHeaderKeywordIsOptionalAndTheEdgeCountToo) {
    EXPECT_EQ(readOff("3 1 0\n" + kTriangleBody, "mem.off").triangles.size(), 1u);
    EXPECT_EQ(readOff("OFF\n3 1\n" + kTriangleBody, "mem.off").triangles.size(), 1u);
}

TEST(OffReader, CommentsAndBlankLinesAreSkipped) {
    TriangleMesh mesh = readOff(
        "# header next\nOFF # the keyword\n\n# counts\n3 1 0\n0 0 0 # first\n\n1 0 0\n"
        "   # indented comment\n0 1 0\n3 0 1 2 # face\n# trailer\n",
        "mem.off");
    EXPECT_EQ(mesh.positions[2], Vec3(0, 1, 0));
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(OffReader, DegenerateFacesAreKept) {
    TriangleMesh mesh = readOff("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", "mem.off");
    ASSERT_EQ(mesh.triangles.size(), 1u);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 1}));
}

TEST(OffReader, RejectsAbsurdCountsBeforeAllocating) {
    EXPECT_EQ(offError("OFF\n353535235358 6 0\n" + kTriangleBody),
              "mem.off:2: 353535235358 vertices (the limit is 50000000)");
    EXPECT_EQ(offError("OFF\n3 4000000000 0\n" + kTriangleBody),
              "mem.off:2: 4000000000 faces (the limit is 50000000)");
    EXPECT_EQ(offError("OFF\n1000 1000 0\n" + kTriangleBody),
              "mem.off:2: 1000 vertices and 1000 faces cannot fit in the 27 bytes left in the "
              "file");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483648 0 1 2\n"),
              "mem.off:6: face lists 3 of its 2147483648 vertex indices");
}

TEST(OffReader, ErrorsGiveTheLine) {
    EXPECT_EQ(offError(""), "mem.off:1: empty OFF file");
    EXPECT_EQ(offError("OFF\nthree 1 0\n"), "mem.off:2: bad vertex count 'three'");
    EXPECT_EQ(offError("OFF\n-3 1 0\n"), "mem.off:2: bad vertex count '-3'");
    EXPECT_EQ(offError("OFF\n3 1 0 7\n" + kTriangleBody),
              "mem.off:2: unexpected '7' after the counts");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 nope\n0 1 0\n3 0 1 2\n"),
              "mem.off:4: bad vertex coordinate 'nope'");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
              "mem.off:4: vertex has 2 coordinates (3 needed)");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
              "mem.off:6: vertex index 3 is out of range (3 vertices)");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
              "mem.off:6: vertex index -1 is out of range (3 vertices)");
    EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n        \n"),
              "mem.off:6: face has 2 vertices (at least 3 needed)");
    EXPECT_EQ(offError("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(8, ' ')),
              "mem.off:7: the file ends after 1 of 2 faces");
    EXPECT_EQ(offError("4OFF\n3 1 0\n" + kTriangleBody),
              "mem.off:1: '4OFF' (4D or n-dimensional OFF) is not supported");
    EXPECT_EQ(offError("OFF BINARY\n" + kTriangleBody), "mem.off:1: binary OFF is not supported");
    EXPECT_EQ(offError("OFFICE\n" + kTriangleBody),
              "mem.off:1: not an OFF file: expected 'OFF' or the counts, found 'OFFICE'");
}

}  // namespace
}  // namespace shadelab
