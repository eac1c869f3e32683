// Tests of the built-in primitives: counts, closed and consistently oriented surfaces facing
// outwards, the documented placement, and spec parsing.
#include "shadelab/mesh/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

// Every directed edge once and its reverse once: the surface is closed (no boundary, no
// duplicated seam) and its triangles are consistently oriented.
void expectClosedAndConsistent(const TriangleMesh& mesh) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const Triangle& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    }
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u)
            << "edge " << edge.first << "-" << edge.second << " is on a boundary";
    }
}

// Volume enclosed by a closed mesh (divergence theorem); positive when faces point outwards.
double signedVolume(const TriangleMesh& mesh) {
    double volume = 0;
    for (const Triangle& t : mesh.triangles) {
        Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        volume += static_cast<double>(dot(a, cross(b, c))) / 6.0;
    }
    return volume;
}

bool hasDegenerateTriangle(const TriangleMesh& mesh) {
    for (const Triangle& t : mesh.triangles) {
        if (!(length(faceNormalScaled(mesh, t)) > 0.0f)) return true;
    }
    return false;
}

TEST(Primitive, SphereHasOneVertexPerPoleAndNoSeamDuplicates) {
    TriangleMesh mesh = makeSphere(8, 12);
    EXPECT_EQ(mesh.positions.size(), 2u + 7u * 12u);
    EXPECT_EQ(mesh.triangles.size(), 2u * 12u * 7u);
    expectClosedAndConsistent(mesh);
    EXPECT_FALSE(hasDegenerateTriangle(mesh));
    for (const Vec3& p : mesh.positions) EXPECT_NEAR(length(p), 1.0f, 1e-6f);
    EXPECT_EQ(mesh.positions.front(), Vec3(0, 1, 0));
    EXPECT_EQ(mesh.positions.back(), Vec3(0, -1, 0));
    EXPECT_FALSE(mesh.hasFileNormals());
    expectClosedAndConsistent(makeSphere(2, 3));  // the smallest: two cones back to back
}

TEST(Primitive, SphereAndPlaneMatchTheRendererTestMeshes) {
    // The renderer's golden images are drawn from these; a scene's primitives must give the
    // same pictures.
    TriangleMesh sphere = makeSphere(8, 16), testSphere = testing::uvSphere(8, 16);
    EXPECT_EQ(sphere.positions, testSphere.positions);
    EXPECT_EQ(sphere.triangles, testSphere.triangles);
    TriangleMesh plane = makePlane(4), testPlane = testing::gridQuad(1.0f, 4);
    EXPECT_EQ(plane.positions, testPlane.positions);
    EXPECT_EQ(plane.triangles, testPlane.triangles);
}

TEST(Primitive, SphereFacesPointOutwards) {
    TriangleMesh mesh = makeSphere(16, 32);
    for (const Triangle& t : mesh.triangles) {
        Vec3 centroid = mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]];
        ASSERT_GT(dot(faceNormalScaled(mesh, t), centroid), 0.0f);
    }
    // A little less than the ball's 4/3 pi: the polyhedron is inscribed in it.
    double ball = 4.0 / 3.0 * M_PI;
    EXPECT_LT(signedVolume(mesh), ball);
    EXPECT_GT(signedVolume(mesh), 0.97 * ball);
}

TEST(Primitive, CubeHasEightSharedVerticesAndFacesPointingOutwards) {
    TriangleMesh mesh = makeCube();
    ASSERT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    expectClosedAndConsistent(mesh);
    for (const Vec3& p : mesh.positions) {
        EXPECT_EQ(std::abs(p.x), 1.0f);
        EXPECT_EQ(std::abs(p.y), 1.0f);
        EXPECT_EQ(std::abs(p.z), 1.0f);
    }
    // Each face's normal is an axis, pointing to the side the face is on.
    for (const Triangle& t : mesh.triangles) {
        Vec3 n = normalizeOrZero(faceNormalScaled(mesh, t));
        Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
        EXPECT_NEAR(dot(n, centroid), 1.0f, 1e-6f) << "the normal must be the face's axis";
    }
    EXPECT_DOUBLE_EQ(signedVolume(mesh), 8.0);
}

TEST(Primitive, PlaneIsASubdividedSquareFacingPlusZ) {
    TriangleMesh mesh = makePlane(3);
    EXPECT_EQ(mesh.positions.size(), 16u);
    EXPECT_EQ(mesh.triangles.size(), 18u);
    Bounds bounds = computeBounds(mesh);
    EXPECT_EQ(bounds.min, Vec3(-1, -1, 0));
    EXPECT_EQ(bounds.max, Vec3(1, 1, 0));
    double area = 0;
    for (const Triangle& t : mesh.triangles) {
        Vec3 n = faceNormalScaled(mesh, t);
        EXPECT_GT(n.z, 0.0f);
        EXPECT_EQ(n.x, 0.0f);
        EXPECT_EQ(n.y, 0.0f);
        area += static_cast<double>(n.z) / 2.0;
    }
    EXPECT_NEAR(area, 4.0, 1e-5);
}

TEST(Primitive, TorusLiesFlatAroundTheYAxisAndIsClosed) {
    TriangleMesh mesh = makeTorus(1.0f, 0.25f);
    EXPECT_EQ(mesh.positions.size(), std::size_t(kTorusRings * kTorusSides));
    EXPECT_EQ(mesh.triangles.size(), std::size_t(2 * kTorusRings * kTorusSides));
    expectClosedAndConsistent(mesh);
    for (const Vec3& p : mesh.positions) {
        // Distance from the tube's centre circle (radius 1 in the XZ plane) is the minor radius.
        float radial = std::sqrt(p.x * p.x + p.z * p.z);
        EXPECT_NEAR(std::hypot(radial - 1.0f, p.y), 0.25f, 1e-6f);
    }
    for (const Triangle& t : mesh.triangles) {
        Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
        Vec3 tubeCentre = normalizeOrZero(Vec3(centroid.x, 0, centroid.z));
        ASSERT_GT(dot(faceNormalScaled(mesh, t), centroid - tubeCentre), 0.0f);
    }
    // Pappus: 2 pi R * pi r^2, less a little for the polygonal approximation.
    double exact = 2 * M_PI * M_PI * 0.25 * 0.25;
    EXPECT_LT(signedVolume(mesh), exact);
    EXPECT_GT(signedVolume(mesh), 0.98 * exact);
}

TEST(Primitive, DefaultsMatchTheDocumentation) {
    TriangleMesh sphere = loadMesh("sphere");
    EXPECT_EQ(sphere.positions.size(), 2u + 31u * 64u);
    EXPECT_EQ(loadMesh("sphere:32:64").triangles, sphere.triangles);
    EXPECT_EQ(loadMesh("sphere:8").positions.size(), 2u + 7u * 16u);  // slices = 2 stacks
    EXPECT_EQ(loadMesh("cube").triangles.size(), 12u);
    EXPECT_EQ(loadMesh("plane").triangles.size(), 2u);
    EXPECT_EQ(loadMesh("plane:8").triangles.size(), 128u);
    TriangleMesh torus = loadMesh("torus");
    Bounds bounds = computeBounds(torus);
    EXPECT_NEAR(bounds.max.x, 1.35f, 1e-5f);
    EXPECT_NEAR(bounds.max.y, 0.35f, 1e-5f);
    Bounds scaled = computeBounds(loadMesh("torus:2"));  // keeps the 0.35 proportion
    EXPECT_NEAR(scaled.max.x, 2.7f, 1e-5f);
    Bounds custom = computeBounds(loadMesh("torus:1:0.3"));
    EXPECT_NEAR(custom.max.y, 0.3f, 1e-5f);
}

TEST(Primitive, MalformedSpecsAreInputErrorsNamingTheSpec) {
    const std::pair<const char*, const char*> cases[] = {
        {"sphere:abc", "sphere:abc: stacks must be a whole number from 2 to 4096"},
        {"sphere:1:1", "sphere:1:1: stacks must be a whole number from 2 to 4096"},
        {"sphere:8:2", "sphere:8:2: slices must be a whole number from 3 to 4096"},
        {"sphere:", "sphere:: stacks must be a whole number from 2 to 4096"},
        {"sphere:8.5", "sphere:8.5: stacks must be a whole number from 2 to 4096"},
        {"sphere:4097", "sphere:4097: stacks must be a whole number from 2 to 4096"},
        {"sphere:99999999999999999999",
         "sphere:99999999999999999999: stacks must be a whole number from 2 to 4096"},
        {"sphere:8:8:8", "sphere:8:8:8: too many parameters (sphere[:STACKS[:SLICES]])"},
        {"cube:2", "cube:2: cube takes no parameters"},
        {"plane:0", "plane:0: divisions must be a whole number from 1 to 4096"},
        {"plane:-3", "plane:-3: divisions must be a whole number from 1 to 4096"},
        {"plane:2:2", "plane:2:2: too many parameters (plane[:DIVISIONS])"},
        {"torus:0", "torus:0: major radius must be a positive number"},
        {"torus:nan", "torus:nan: major radius must be a positive number"},
        {"torus:1:inf", "torus:1:inf: minor radius must be a positive number"},
        {"torus:1:-0.2", "torus:1:-0.2: minor radius must be a positive number"},
        {"torus:1:0.2:5", "torus:1:0.2:5: too many parameters (torus[:MAJOR[:MINOR]])"},
    };
    for (const auto& [spec, message] : cases) {
        try {
            loadMesh(spec);
            ADD_FAILURE() << spec << " was accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Input);
            EXPECT_EQ(std::string(e.what()), message);
        }
    }
}

TEST(Primitive, TheLargestSpecsStayWithinTheMeshLimits) {
    // Counted, not built: the largest sphere has 2 * 4096 * 4095 triangles.
    std::size_t largestSphere = 2ull * kMaxPrimitiveSegments * (kMaxPrimitiveSegments - 1);
    std::size_t largestPlane = 2ull * kMaxPrimitiveSegments * kMaxPrimitiveSegments;
    EXPECT_LE(largestSphere, kMaxMeshTriangles);
    EXPECT_LE(largestPlane, kMaxMeshTriangles);
    EXPECT_LE((kMaxPrimitiveSegments + 1ull) * (kMaxPrimitiveSegments + 1ull), kMaxMeshVertices);
}

TEST(MeshLoader, IsPrimitiveSpecOnlyForPrimitiveNames) {
    for (const char* spec :
         {"sphere", "sphere:8", "sphere:abc", "cube", "plane:3", "torus:1:0.2"}) {
        EXPECT_TRUE(isPrimitiveSpec(spec)) << spec;
    }
    for (const char* path : {"./sphere", "sphere.obj", "spheres", "Sphere", "", "models/cube",
                             "cube.stl", ":sphere"}) {
        EXPECT_FALSE(isPrimitiveSpec(path)) << path;
    }
}

}  // namespace
}  // namespace shadelab
