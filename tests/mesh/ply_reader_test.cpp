// Tests of the PLY reader: the three formats, every scalar type, skipped properties and
// elements, normals, counts checked against the file size, and located errors.
#include "shadelab/mesh/ply_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

const std::string kDataDir = SHADELAB_TEST_DATA_DIR;

std::string plyError(const std::string& bytes) {
    try {
        readPly(bytes, "mem.ply");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

// Appends value to out in the given byte order.
template <typename T>
void put(std::string& out, T value, bool bigEndian) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (bigEndian != (std::endian::native == std::endian::big))
        std::reverse(bytes, bytes + sizeof(T));
    out.append(bytes, sizeof(T));
}

const char* kTriangleVertices = "0 0 0\n1 0 0\n0 1 0\n";

std::string asciiTriangle(
    const std::string& vertexProperties, const std::string& vertexData,
    const std::string& faceProperty = "property list uchar int vertex_indices",
    const std::string& faceData = "3 0 1 2\n") {
    return "ply\nformat ascii 1.0\nelement vertex 3\n" + vertexProperties + "element face 1\n" +
           faceProperty + "\nend_header\n" + vertexData + faceData;
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

TEST(PlyReader, ReadsAsciiQuadsWithIntegerCoordinates) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_ascii.ply");
    ASSERT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions[5], Vec3(1, -1, 1));
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 4, 6}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{0, 6, 2}));
    EXPECT_FALSE(mesh.hasFileNormals());
}

TEST(PlyReader, ReadsBinaryLittleEndianSkippingOtherElementsAndLists) {
    // An element before the vertices with a float list, a list and a colour on each vertex,
    // and a scalar before the index list on each face: all skipped.
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_binary_le.ply");
    ASSERT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    for (std::uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(mesh.positions[i],
                  Vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
    }
    EXPECT_EQ(mesh.triangles[2], (Triangle{5, 1, 3}));
}

TEST(PlyReader, BigAndLittleEndianGiveTheSameMesh) {
    TriangleMesh little = loadMesh(kDataDir + "/good/cube_binary_le.ply");
    TriangleMesh big = loadMesh(kDataDir + "/good/cube_binary_be.ply");
    EXPECT_EQ(little.positions, big.positions);
    EXPECT_EQ(little.triangles, big.triangles);
    EXPECT_EQ(little.normals, big.normals);
}

TEST(PlyReader, VertexNormalsBecomeFileNormals) {
    TriangleMesh mesh = loadMesh(kDataDir + "/good/cube_binary_be.ply");
    ASSERT_TRUE(mesh.hasFileNormals());
    ASSERT_EQ(mesh.normals.size(), 8u);
    EXPECT_EQ(mesh.normalTriangles, mesh.triangles);
    float k = 1.0f / std::sqrt(3.0f);
    EXPECT_NEAR(mesh.normals[7].x, k, 1e-6f);
    EXPECT_NEAR(mesh.normals[0].z, -k, 1e-6f);
    // Only two of the three components: no file normals.
    TriangleMesh partial = readPly(asciiTriangle(kXyz + "property float nx\nproperty float ny\n",
                                                 "0 0 0 0 0\n1 0 0 0 0\n0 1 0 0 0\n"),
                                   "mem.ply");
    EXPECT_FALSE(partial.hasFileNormals());
    EXPECT_TRUE(partial.normals.empty());
}

TEST(PlyReader, AcceptsEveryScalarTypeNameForCoordinates) {
    for (const char* type :
         {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
          "int16", "uint16", "int32", "uint32", "float32", "float64"}) {
        std::string t = type;
        std::string properties =
            "property " + t + " x\nproperty " + t + " y\nproperty " + t + " z\n";
        TriangleMesh mesh = readPly(asciiTriangle(properties, kTriangleVertices), "mem.ply");
        EXPECT_EQ(mesh.positions[1], Vec3(1, 0, 0)) << type;
    }
}

TEST(PlyReader, DecodesEveryBinaryScalarTypeInBothByteOrders) {
    for (bool bigEndian : {false, true}) {
        std::string ply = std::string("ply\nformat ") +
                          (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                          " 1.0\nelement vertex 3\nproperty char a\nproperty uchar b\n"
                          "property short x\nproperty ushort c\nproperty int y\n"
                          "property uint d\nproperty double z\nproperty float e\n"
                          "element face 1\nproperty list ushort short vertex_index\n"
                          "end_header\n";
        const std::int16_t xs[3] = {-300, 2, 0};
        const std::int32_t ys[3] = {-70000, 0, 1};
        const double zs[3] = {0.25, -1e10, 3};
        for (int v = 0; v < 3; ++v) {
            put<std::int8_t>(ply, -5, bigEndian);
            put<std::uint8_t>(ply, 200, bigEndian);
            put<std::int16_t>(ply, xs[v], bigEndian);
            put<std::uint16_t>(ply, 60000, bigEndian);
            put<std::int32_t>(ply, ys[v], bigEndian);
            put<std::uint32_t>(ply, 4000000000u, bigEndian);
            put<double>(ply, zs[v], bigEndian);
            put<float>(ply, 1.5f, bigEndian);
        }
        put<std::uint16_t>(ply, 3, bigEndian);
        for (std::int16_t i : {2, 1, 0}) put<std::int16_t>(ply, i, bigEndian);
        TriangleMesh mesh = readPly(ply, "mem.ply");
        ASSERT_EQ(mesh.positions.size(), 3u);
        EXPECT_EQ(mesh.positions[0], Vec3(-300, -70000, 0.25f)) << bigEndian;
        EXPECT_EQ(mesh.positions[1], Vec3(2, 0, -1e10f)) << bigEndian;
        EXPECT_EQ(mesh.triangles[0], (Triangle{2, 1, 0})) << bigEndian;
    }
}

TEST(PlyReader, ListIndexTypesMayBeAnyIntegerType) {
    for (const char* countType : {"uchar", "char", "ushort", "short", "uint", "int"}) {
        for (const char* indexType : {"uchar", "char", "ushort", "short", "uint", "int"}) {
            std::string property =
                std::string("property list ") + countType + " " + indexType + " vertex_indices";
            TriangleMesh mesh =
                readPly(asciiTriangle(kXyz, kTriangleVertices, property), "mem.ply");
            EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2})) << property;
        }
    }
}

TEST(PlyReader, FacesMayComeBeforeVertices) {
    TriangleMesh mesh = readPly(
        "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
        "element vertex 3\n" +
            kXyz + "end_header\n3 0 1 2\n" + kTriangleVertices,
        "mem.ply");
    EXPECT_EQ(mesh.positions[2], Vec3(0, 1, 0));
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(PlyReader, IgnoresCommentsAndFreeTextInTheHeader) {
    // Blender 2.4x wrote a bare "Created by ..." line into the header.
    TriangleMesh mesh = readPly(
        "ply\r\nformat ascii 1.0\r\ncomment hello\r\nCreated by Blender3D 247\r\n"
        "obj_info x\r\nelement vertex 3\r\n" +
            kXyz + "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n" +
            kTriangleVertices + "3 0 1 2\r\n",
        "mem.ply");
    EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(PlyReader, WithoutAFaceElementTheMeshHasNoTriangles) {
    TriangleMesh mesh = readPly(
        "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz + "end_header\n" + kTriangleVertices,
        "mem.ply");
    EXPECT_EQ(mesh.positions.size(), 3u);
    EXPECT_TRUE(mesh.triangles.empty());
    try {
        loadMesh(kDataDir + "/bad/no_faces.ply");
        FAIL() << "a point cloud loaded";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), kDataDir + "/bad/no_faces.ply: no triangles");
    }
}

TEST(PlyReader, HeaderAndAsciiErrorsGiveTheLine) {
    EXPECT_EQ(plyError("plyx\n"), "mem.ply:1: not a PLY file (the first line must be 'ply')");
    EXPECT_EQ(plyError(""), "mem.ply:1: not a PLY file (the first line must be 'ply')");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 3\n"),
              "mem.ply:4: the header has no end_header line");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 1\nproperty flt x\nend_header\n"),
              "mem.ply:4: unknown property type 'flt'");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, "0 0 0\n1 0 0\n0 1 0\n",
                                     "property list uchar int "
                                     "vertex_indices",
                                     "3 0 1 3\n")),
              "mem.ply:13: vertex index 3 is out of range (3 vertices)");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, "0 0 0\n1 x 0\n0 1 0\n")),
              "mem.ply:11: bad y value 'x'");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, "0 0 0\n1 0 0\n0 1 0\n",
                                     "property list uchar int vertex_indices", "2 0 1\n")),
              "mem.ply:13: face has 2 vertices (at least 3 needed)");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, "0 0 0\n1 0 0\n0 1" + std::string(20, ' '),
                                     "property "
                                     "list uchar int vertex_indices",
                                     "")),
              "mem.ply:12: the file ends inside element vertex (record 3 of 3)");
    EXPECT_EQ(plyError(asciiTriangle("property float x\nproperty float y\n", "0 0\n1 0\n0 1\n")),
              "mem.ply:3: the vertex element has no z property");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, kTriangleVertices,
                                     "property list uchar float vertex_indices")),
              "mem.ply:7: vertex_indices has a non-integer item type");
    EXPECT_EQ(plyError(asciiTriangle(kXyz, kTriangleVertices, "property list uchar int corners")),
              "mem.ply:7: the face element has no vertex_indices list property");
}

TEST(PlyReader, BinaryErrorsGiveTheByteOffset) {
    std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyz +
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    std::string vertices(36, '\0');
    const std::size_t faceOffset = header.size() + vertices.size();
    auto face = [](std::uint8_t count, std::int32_t second) {
        std::string bytes;
        put<std::uint8_t>(bytes, count, false);
        for (std::int32_t i : {0, second, 2}) put<std::int32_t>(bytes, i, false);
        return bytes;
    };
    EXPECT_EQ(plyError(header + vertices + face(3, 7)),
              "mem.ply: byte " + std::to_string(faceOffset + 5) +
                  ": vertex index 7 is out of range (3 vertices)");
    EXPECT_EQ(plyError(header + vertices + face(3, -1)),
              "mem.ply: byte " + std::to_string(faceOffset + 5) +
                  ": vertex index -1 is out of range (3 vertices)");
    EXPECT_EQ(plyError(header + vertices + face(200, 1)),
              "mem.ply: byte " + std::to_string(faceOffset) +
                  ": a list of 200 items runs past the end of the file");
    EXPECT_EQ(
        plyError(header + vertices + face(1, 1)),
        "mem.ply: byte " + std::to_string(faceOffset) + ": face has 1 vertex (at least 3 needed)");
    // A truncated vertex block is caught by the size check before anything is read.
    EXPECT_EQ(plyError(header + vertices.substr(0, 20)),
              "mem.ply:3: element vertex declares 3 records, more than the 20 bytes of data can "
              "hold");
}

TEST(PlyReader, RejectsCountsTheFileCannotHoldBeforeAllocating) {
    EXPECT_EQ(plyError("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n" + kXyz +
                       "end_header\n" + std::string(1000, '\0')),
              "mem.ply:3: element vertex has 4000000000 vertices (the limit is 50000000)");
    EXPECT_EQ(plyError("ply\nformat binary_little_endian 1.0\nelement vertex 40000000\n" + kXyz +
                       "end_header\n" + std::string(1000, '\0')),
              "mem.ply:3: element vertex declares 40000000 records, more than the 1000 bytes of "
              "data can hold");
    EXPECT_EQ(
        plyError("ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz +
                 "element junk 99999999999\nproperty int a\nend_header\n" + kTriangleVertices),
        "mem.ply:7: element junk declares 99999999999 records, more than the 18 bytes of "
        "data can hold");
    // An element without properties takes no bytes, whatever its count: nothing to loop over.
    TriangleMesh mesh = readPly(
        "ply\nformat binary_little_endian 1.0\nelement nothing "
        "9000000000000000000\nelement vertex 0\n" +
            kXyz + "end_header\n",
        "mem.ply");
    EXPECT_TRUE(mesh.positions.empty());
}

// Writes a binary PLY grid of about a million triangles into a temporary file.
std::string writeMillionTrianglePly() {
    const std::uint32_t n = 708;  // n x n vertices, 2 (n - 1)^2 = 999698 triangles
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                      std::to_string(n * n) + "\n" + kXyz + "element face " +
                      std::to_string(2 * (n - 1) * (n - 1)) +
                      "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::uint32_t j = 0; j < n; ++j) {
        for (std::uint32_t i = 0; i < n; ++i) {
            for (float c : {static_cast<float>(i), static_cast<float>(j), 0.0f}) put(ply, c, false);
        }
    }
    for (std::uint32_t j = 0; j + 1 < n; ++j) {
        for (std::uint32_t i = 0; i + 1 < n; ++i) {
            std::int32_t a = static_cast<std::int32_t>(j * n + i), b = a + 1,
                         c = a + static_cast<std::int32_t>(n) + 1,
                         d = a + static_cast<std::int32_t>(n);
            for (const auto& t : {std::array{a, b, c}, std::array{a, c, d}}) {
                put<std::uint8_t>(ply, 3, false);
                for (std::int32_t index : t) put(ply, index, false);
            }
        }
    }
    std::string path = (std::filesystem::temp_directory_path() /
                        ("shadelab_million_" + std::to_string(::getpid()) + ".ply"))
                           .string();
    std::ofstream(path, std::ios::binary)
        .write(ply.data(), static_cast<std::streamsize>(ply.size()));
    return path;
}

// The usual binary layout (float coordinates, then "list uchar int" indices alone) is read by
// fast paths; any other layout, or an unusual record, by the general loop. Both must give the
// same mesh, bit for bit: here with quads among the triangles, and NaNs (a signalling one
// too) and negative zero among the coordinates.
TEST(PlyReader, TheFastPathsAndTheGeneralLoopGiveTheSameMeshBitForBit) {
    const std::uint32_t kCoordinateBits[] = {0x3f800000, 0x80000000, 0x7fa00001, 0xffc00002,
                                             0x7f800000, 0x00000001, 0xbe99999a, 0x4b000001};
    constexpr int kVertices = 64;
    auto build = [&](bool bigEndian, bool usualLayout) {
        std::string text = std::string("ply\nformat ") +
                           (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                           " 1.0\nelement vertex " + std::to_string(kVertices) + "\n" + kXyz;
        // A list on the vertices, or a scalar before the indices, leaves the fast paths out.
        if (!usualLayout) text += "property list uchar float extra\n";
        text += "element face 40\n";
        if (!usualLayout) text += "property uchar flags\n";
        text += "property list uchar uint vertex_indices\nend_header\n";
        for (int v = 0; v < kVertices; ++v) {
            for (int axis = 0; axis < 3; ++axis) {
                put<std::uint32_t>(text, kCoordinateBits[(v * 3 + axis) % 8] + v, bigEndian);
            }
            if (!usualLayout) put<std::uint8_t>(text, 0, bigEndian);
        }
        for (int f = 0; f < 40; ++f) {
            if (!usualLayout) put<std::uint8_t>(text, 7, bigEndian);
            int corners = f % 7 == 3 ? 4 : 3;
            put<std::uint8_t>(text, static_cast<std::uint8_t>(corners), bigEndian);
            for (int k = 0; k < corners; ++k) {
                put<std::uint32_t>(text, static_cast<std::uint32_t>((f * 5 + k * 11) % kVertices),
                                   bigEndian);
            }
        }
        return readPly(text, "mem.ply");
    };
    for (bool bigEndian : {false, true}) {
        TriangleMesh fast = build(bigEndian, true);
        TriangleMesh general = build(bigEndian, false);
        ASSERT_EQ(fast.positions.size(), static_cast<std::size_t>(kVertices));
        ASSERT_EQ(fast.triangles.size(), 40u + 6u);  // 6 quads of 2 triangles
        ASSERT_EQ(general.positions.size(), fast.positions.size());
        EXPECT_EQ(std::memcmp(fast.positions.data(), general.positions.data(),
                              fast.positions.size() * sizeof(Vec3)),
                  0);
        EXPECT_EQ(fast.triangles, general.triangles);
        // The file's bits, signalling NaN included.
        EXPECT_EQ(std::bit_cast<std::uint32_t>(fast.positions[0].z), 0x7fa00001u);
    }
}

TEST(PlyReader, AMillionTriangleBinaryFileLoads) {
    std::string path = writeMillionTrianglePly();
    TriangleMesh mesh = loadMesh(path);
    std::filesystem::remove(path);
    ASSERT_EQ(mesh.positions.size(), 708u * 708u);
    ASSERT_EQ(mesh.triangles.size(), 999698u);
    EXPECT_EQ(mesh.triangles.back(), (Triangle{708 * 706 + 706, 708 * 707 + 707, 708 * 707 + 706}));
    // Its speed is bench/'s (shadelab_read_bench), not asserted here.
}

}  // namespace
}  // namespace shadelab
