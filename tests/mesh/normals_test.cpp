// Face and vertex normals on meshes whose normals are known.
#include "shadelab/mesh/normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shadelab/core/error.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

using testing::cube;

void expectVec(Vec3 a, Vec3 b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Normals, FaceNormalIsBMinusACrossCMinusANormalised) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
    m.triangles = {{0, 1, 2}};
    expectVec(computeFaceNormals(m)[0], {0, 0, 1});
    m.triangles = {{0, 2, 1}};  // clockwise: the normal flips
    expectVec(computeFaceNormals(m)[0], {0, 0, -1});
}

TEST(Normals, CubeFaceNormalsPointOutward) {
    TriangleMesh m = cube();
    std::vector<Vec3> faces = computeFaceNormals(m);
    for (std::size_t f = 0; f < faces.size(); ++f) {
        Vec3 centroid = (m.positions[m.triangles[f][0]] + m.positions[m.triangles[f][1]] +
                         m.positions[m.triangles[f][2]]) /
                        3.0f;
        EXPECT_GT(dot(faces[f], centroid), 0.5f) << "face " << f;
    }
}

TEST(Normals, CubeCornerNormalsPointAlongTheDiagonalWithAngleWeighting) {
    // Every corner has three right angles, one from each face: angle weighting is symmetric.
    TriangleMesh m = cube();
    std::vector<Vec3> n = computeVertexNormals(m, NormalMethod::Angle);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        expectVec(n[v], m.positions[v] / std::sqrt(3.0f));
}

TEST(Normals, MeanWeightingCountsTrianglesNotFaces) {
    // A cube corner touched by two triangles of one face and one of another is pulled toward
    // the face with more triangles: the lecture's plain average of incident triangle normals.
    TriangleMesh m = cube();
    std::vector<Vec3> n = computeVertexNormals(m, NormalMethod::Mean);
    // Corner 0 (-1,-1,-1): faces -Z {0,2,3},{0,3,1}; -Y {0,1,5},{0,5,4}; -X {0,4,6},{0,6,2}:
    // two triangles of each face, so the mean is still the diagonal.
    expectVec(n[0], Vec3{-1, -1, -1} / std::sqrt(3.0f));
    // Corner 3 (1,1,-1): -Z {0,2,3} and {0,3,1}; +Y {2,7,3}; +X {1,3,7}: 2 : 1 : 1.
    expectVec(n[3], normalizeOrZero(Vec3{1, 1, -2}));
}

TEST(Normals, AreaWeightingFavoursLargerFaces) {
    // Two faces meeting at vertex 0: a large one in the XY plane and a small one in XZ.
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, -1}};
    m.triangles = {{0, 1, 2}, {0, 3, 1}};
    Vec3 area = computeVertexNormals(m, NormalMethod::Area)[0];
    Vec3 mean = computeVertexNormals(m, NormalMethod::Mean)[0];
    expectVec(mean, normalizeOrZero(Vec3{0, -1, 1}));
    // Areas 8 and 2: normal proportional to (0, -2, 8).
    expectVec(area, normalizeOrZero(Vec3{0, -2, 8}));
}

TEST(Normals, DegenerateFacesNeverProduceNaN) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};  // repeated point; collinear points
    for (NormalMethod method : {NormalMethod::Mean, NormalMethod::Area, NormalMethod::Angle}) {
        for (Vec3 n : computeVertexNormals(m, method)) {
            EXPECT_TRUE(isFinite(n));
            EXPECT_EQ(n, Vec3{});
        }
        ShadingMesh s = buildShadingMesh(m, method, 30.0f);
        for (Vec3 n : s.normals) EXPECT_TRUE(isFinite(n));
    }
}

TEST(Normals, CreaseAngleSplitsTheCubeIntoFlatFaces) {
    ShadingMesh s = buildShadingMesh(cube(), NormalMethod::Mean, 45.0f);
    EXPECT_EQ(s.positions.size(), 24u);  // 8 corners x 3 faces
    for (std::size_t f = 0; f < s.triangles.size(); ++f)
        for (std::uint32_t v : s.triangles[f]) expectVec(s.normals[v], s.faceNormals[f]);
}

TEST(Normals, NoCreaseKeepsTheFilesSharedVertices) {
    const TriangleMesh mesh = cube();
    ShadingMesh s = buildShadingMesh(mesh, NormalMethod::Mean, 180.0f);
    EXPECT_EQ(s.positions.size(), 8u);
    EXPECT_TRUE(std::equal(s.triangles.begin(), s.triangles.end(), mesh.triangles.begin(),
                           mesh.triangles.end()));
}

TEST(Normals, CreaseKeepsSmoothRegionsShared) {
    // A gently folded strip (10 degrees) stays one smooth surface under a 30 degree crease.
    TriangleMesh m;
    float z = std::tan(radians(10.0f));
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, z}, {2, 1, z}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    ShadingMesh s = buildShadingMesh(m, NormalMethod::Mean, 30.0f);
    EXPECT_EQ(s.positions.size(), 6u);
}

TEST(Normals, FileNormalsAreUsedUnlessAMethodIsAsked) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    m.normals = {{1, 0, 0}, {0, 2, 0}};  // deliberately not the face normal; one not unit
    m.normalTriangles = {{0, 1, 0}};
    ShadingMesh fromFile = buildShadingMesh(m, NormalMethod::Auto, 180.0f);
    expectVec(fromFile.normals[fromFile.triangles[0][0]], {1, 0, 0});
    expectVec(fromFile.normals[fromFile.triangles[0][1]], {0, 1, 0});
    ShadingMesh computed = buildShadingMesh(m, NormalMethod::Mean, 180.0f);
    for (Vec3 n : computed.normals) expectVec(n, {0, 0, 1});
}

TEST(Normals, ZeroLengthFileNormalsFallBackToComputedOnes) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    m.normals = {{0, 0, 0}};
    m.normalTriangles = {{0, 0, 0}};
    ShadingMesh s = buildShadingMesh(m, NormalMethod::Auto, 180.0f);
    for (Vec3 n : s.normals) expectVec(n, {0, 0, 1});
}

// Found by fuzz_stl: edges of about 1e-20 square to denormals, and the normal came out longer
// than one; coordinates beyond 1e19 overflowed the cross product, and the normal came out zero.
TEST(Normals, TinyAndHugeTrianglesStillGetUnitNormals) {
    for (float scale : {1e-20f, 1e-30f, 1e-40f, 1e20f, 1e30f}) {
        TriangleMesh m;
        m.positions = {{0, 0, 0}, {2 * scale, 0, 0}, {0, 3 * scale, 0}};
        m.triangles = {{0, 1, 2}};
        expectVec(computeFaceNormals(m)[0], {0, 0, 1});
        for (NormalMethod method : {NormalMethod::Mean, NormalMethod::Area, NormalMethod::Angle})
            for (Vec3 n : computeVertexNormals(m, method)) EXPECT_LE(length(n), 1.0f + 1e-6f);
    }
}

// Found by fuzz_ply: a file normal of denormal components (1e-39) was scaled by 2^129, which
// overflows, and came out NaN.
TEST(Normals, DenormalFileNormalsBecomeUnit) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    m.normals = {{1e-39f, 0, 0}, {0, -1e-44f, 0}, {3e-39f, 4e-39f, 0}};
    m.normalTriangles = {{0, 1, 2}};
    ShadingMesh s = buildShadingMesh(m, NormalMethod::Auto, 180.0f);
    expectVec(s.normals[s.triangles[0][0]], {1, 0, 0});
    expectVec(s.normals[s.triangles[0][1]], {0, -1, 0});
    expectVec(s.normals[s.triangles[0][2]], {0.6f, 0.8f, 0});
}

// Found by fuzz_obj: a polygon of thousands of corners is split into a fan whose triangles all
// share the first corner, and crease normals compared each of them with all the others.
// Their time is bench/'s (shadelab_mesh_bench); here, that the fan gets its normals at all.
TEST(Normals, CreaseNormalsOfAHugeFanAreTheFansNormal) {
    TriangleMesh m;
    constexpr int kCorners = 100000;
    m.positions.push_back({0, 0, 0});
    for (int i = 0; i < kCorners; ++i) {
        float a = 6.2831853f * static_cast<float>(i) / kCorners;
        m.positions.push_back({std::cos(a), std::sin(a), 0});
    }
    for (std::uint32_t i = 1; i < kCorners; ++i) m.triangles.push_back({0, i, i + 1});
    ShadingMesh s = buildShadingMesh(m, NormalMethod::Mean, 30.0f);
    ASSERT_EQ(s.triangles.size(), m.triangles.size());
    for (Vec3 n : s.normals) expectVec(n, {0, 0, 1});
}

TEST(Normals, CreaseNormalsBeyondTheWorkLimitAreRefusedWithAMessage) {
    // A cone of 20000 facets: every facet has its own normal, all around the apex.
    TriangleMesh m;
    constexpr int kFacets = 20000;
    m.positions.push_back({0, 0, 1});
    for (int i = 0; i < kFacets; ++i) {
        float a = 6.2831853f * static_cast<float>(i) / kFacets;
        m.positions.push_back({std::cos(a), std::sin(a), 0});
    }
    for (std::uint32_t i = 1; i < kFacets; ++i) m.triangles.push_back({0, i, i + 1});
    try {
        buildShadingMesh(m, NormalMethod::Mean, 30.0f);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Limit);
        EXPECT_NE(std::string(e.what()).find("shared by 19999 triangles"), std::string::npos)
            << e.what();
    }
    // Without a crease the same cone is smooth-shaded as usual.
    EXPECT_EQ(buildShadingMesh(m, NormalMethod::Mean, 180.0f).triangles.size(), m.triangles.size());
}

TEST(Normals, AFileNormalPerCornerAroundOneVertexGivesAShadingVertexPerNormal) {
    // 100000 triangles around one position, each corner with a normal of its own: the shading
    // vertices are found by hashing, not by walking the position's list of normals (timed by
    // bench/'s shadelab_mesh_bench).
    constexpr std::uint32_t kTriangles = 100000;
    TriangleMesh m = testing::normalPerCornerAroundOneVertex(kTriangles);
    ShadingMesh s = buildShadingMesh(m, NormalMethod::Auto, 180.0f);
    EXPECT_GT(s.positions.size(), 2 * std::size_t(kTriangles) + kTriangles / 2);
}

}  // namespace
}  // namespace shadelab
