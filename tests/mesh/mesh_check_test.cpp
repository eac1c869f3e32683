// mesh check and mesh repair on meshes whose problems are known: every T-junction is found,
// none in closed meshes without them, and the repaired mesh checks clean.
#include "shadelab/mesh/mesh_check.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <limits>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_repair.h"
#include "shadelab/mesh/mesh_writer.h"
#include "shadelab/mesh/obj_reader.h"
#include "shadelab/mesh/ply_reader.h"
#include "shadelab/mesh/primitives.h"

namespace shadelab {
namespace {

// An n x n grid of the unit square whose right column of cells is replaced by one column of
// 2n quads of half the height: every second vertex of that column is on the edge of a big cell.
// *tJunctions receives the number of T-junctions built in.
TriangleMesh gridWithRefinedColumn(int n, std::size_t* tJunctions) {
    TriangleMesh m;
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.positions.push_back({static_cast<float>(i) / n, static_cast<float>(j) / n, 0});
    for (int j = 0; j < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    // The refined column between x = (n-1)/n and 1: own vertices at every half step, so the
    // ones at odd half steps on x = (n-1)/n lie on the big cells' right edges.
    std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    for (int j = 0; j <= 2 * n; ++j) {
        m.positions.push_back({static_cast<float>(n - 1) / n, static_cast<float>(j) / (2 * n), 0});
        m.positions.push_back({1, static_cast<float>(j) / (2 * n), 0});
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(2 * n); ++j) {
        std::uint32_t a = base + 2 * j;
        m.triangles.push_back({a, a + 1, a + 3});
        m.triangles.push_back({a, a + 3, a + 2});
    }
    // The half-step vertices on x = (n-1)/n: n at odd steps lie on big edges (T-junctions);
    // the n + 1 at even steps duplicate grid vertices.
    *tJunctions = static_cast<std::size_t>(n);
    return m;
}

TEST(MeshCheck, FindsEveryKnownTJunctionWithItsEdge) {
    for (int n : {2, 3, 8}) {
        std::size_t expected = 0;
        TriangleMesh m = gridWithRefinedColumn(n, &expected);
        MeshReport r = checkMesh(m);
        EXPECT_EQ(r.tJunctions.size(), expected) << "n = " << n;
        EXPECT_EQ(r.duplicateVertices.size(), static_cast<std::size_t>(n + 1)) << "n = " << n;
        for (const TJunction& t : r.tJunctions) {
            EXPECT_NEAR(t.t, 0.5f, 1e-5f);
            EXPECT_FLOAT_EQ(m.positions[t.vertex].x, static_cast<float>(n - 1) / n);
        }
    }
}

TEST(MeshCheck, ClosedMeshesWithoutTJunctionsAreClean) {
    for (const char* spec : {"sphere:16:32", "cube", "torus", "sphere:3:3"}) {
        TriangleMesh m = makePrimitive(spec);
        MeshReport r = checkMesh(m);
        EXPECT_TRUE(r.clean()) << spec << "\n" << formatMeshReport(r, m);
        EXPECT_TRUE(r.boundaryEdges.empty()) << spec;
        EXPECT_TRUE(r.tJunctions.empty()) << spec;
    }
}

TEST(MeshCheck, BoundaryEdgesAreAProblemUnlessOpenSurfacesAreAllowed) {
    TriangleMesh m = makePlane(10);
    MeshReport closed = checkMesh(m);
    EXPECT_EQ(closed.boundaryEdges.size(), 40u);
    EXPECT_FALSE(closed.clean());
    EXPECT_NE(formatMeshReport(closed, m).find(
                  "the surface is open (40 boundary edges): a closed mesh has none; "
                  "--allow-open accepts open surfaces"),
              std::string::npos)
        << formatMeshReport(closed, m);
    MeshReport open = checkMesh(m, {.allowOpen = true});
    EXPECT_EQ(open.boundaryEdges.size(), 40u);
    EXPECT_TRUE(open.clean());
    EXPECT_NE(formatMeshReport(open, m).find("no problems found (an open surface, as allowed)"),
              std::string::npos);
}

TEST(MeshCheck, ReportsDegenerateNonManifoldAndInconsistentWinding) {
    TriangleMesh m = makePlane(1);  // (0, 1, 3) and (0, 3, 2): the diagonal is edge 0-3
    m.triangles.push_back({0, 0, 1});
    m.positions.push_back({0, 0, 1});
    m.triangles.push_back({0, 3, 4});  // a third triangle on edge 0-3
    MeshReport r = checkMesh(m);
    EXPECT_EQ(r.degenerateTriangles, std::vector<std::uint32_t>{2});
    ASSERT_EQ(r.nonManifoldEdges.size(), 1u);
    EXPECT_EQ(r.nonManifoldEdges[0].faceCount, 3);
    std::string text = formatMeshReport(r, m);
    EXPECT_NE(text.find("degenerate triangles: 1"), std::string::npos) << text;
    EXPECT_NE(text.find("non-manifold edges: 1"), std::string::npos) << text;

    TriangleMesh flipped = makePlane(1);
    flipped.triangles[1] = {0, 2, 3};  // now both run 0 -> 3
    EXPECT_EQ(checkMesh(flipped).inconsistentEdges.size(), 1u);
}

TEST(MeshCheck, AnInfiniteVertexDoesNotStallTheTJunctionSearch) {
    // A coordinate like "-4.2e916" reads as -inf; its edges once made the grid walk for
    // minutes (2**31 steps of half a cell).
    TriangleMesh m = makeCube();
    m.positions.push_back({-std::numeric_limits<float>::infinity(), 0, 0});
    m.triangles.push_back({0, 1, 8});
    auto start = std::chrono::steady_clock::now();
    MeshReport r = checkMesh(m);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0);
    EXPECT_TRUE(r.tJunctions.empty());
    EXPECT_EQ(r.triangleCount, 13u);
}

TEST(MeshRepair, OutputPassesCheckAndKeepsTheSurface) {
    std::size_t expected = 0;
    TriangleMesh m = gridWithRefinedColumn(6, &expected);
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.weldedVertices, 7u);
    EXPECT_EQ(report.tJunctionsSplit, expected);
    // An open surface (the unit square), as the input was.
    MeshReport r = checkMesh(repaired, {.allowOpen = true});
    EXPECT_TRUE(r.clean()) << formatMeshReport(r, repaired);
    // The surface is still the unit square: total area 1.
    double area = 0;
    for (const Triangle& t : repaired.triangles)
        area += 0.5 * static_cast<double>(length(faceNormalScaled(repaired, t)));
    EXPECT_NEAR(area, 1.0, 1e-5);
    // And every triangle faces +Z, as the input did.
    for (const Triangle& t : repaired.triangles) EXPECT_GT(faceNormalScaled(repaired, t).z, 0);
}

TEST(MeshRepair, MakesWindingConsistentAndOutwardOnClosedMeshes) {
    TriangleMesh cube = makeCube();
    for (std::size_t i = 0; i < cube.triangles.size(); i += 3)
        std::swap(cube.triangles[i][1], cube.triangles[i][2]);
    EXPECT_FALSE(checkMesh(cube).inconsistentEdges.empty());
    RepairReport report;
    TriangleMesh repaired = repairMesh(cube, &report);
    EXPECT_EQ(report.flippedTriangles, 4u);
    EXPECT_TRUE(checkMesh(repaired).clean());
    // Outward: the signed volume of the cube [-1, 1]^3 is +8.
    double volume = 0;
    for (const Triangle& t : repaired.triangles)
        volume +=
            static_cast<double>(dot(repaired.positions[t[0]],
                                    cross(repaired.positions[t[1]], repaired.positions[t[2]]))) /
            6.0;
    EXPECT_NEAR(volume, 8.0, 1e-4);
}

TEST(MeshRepair, WeldsAnUnsharedSoupAndRemovesDegenerates) {
    TriangleMesh sphere = makeSphere(6, 12);
    TriangleMesh soup;
    for (const Triangle& t : sphere.triangles) {
        std::uint32_t base = static_cast<std::uint32_t>(soup.positions.size());
        for (std::uint32_t v : t) soup.positions.push_back(sphere.positions[v]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    soup.triangles.push_back({0, 0, 1});
    RepairReport report;
    TriangleMesh repaired = repairMesh(soup, &report);
    EXPECT_EQ(repaired.positions.size(), sphere.positions.size());
    EXPECT_EQ(report.removedDegenerate, 1u);
    EXPECT_TRUE(checkMesh(repaired).clean());
    EXPECT_TRUE(checkMesh(repaired).boundaryEdges.empty());
}

TEST(MeshWriter, ObjAndPlyReadBackToTheSameMesh) {
    TriangleMesh m = makeTorus(1.0f, 0.3f);
    TriangleMesh obj = readObj(formatObj(m, "a comment\nover two lines"), "t.obj");
    EXPECT_EQ(obj.positions.size(), m.positions.size());
    EXPECT_EQ(obj.triangles, m.triangles);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        EXPECT_EQ(obj.positions[i], m.positions[i]);
    std::string ply = formatPly(m, "c");
    TriangleMesh back = readPly(std::string_view(ply), "t.ply");
    EXPECT_EQ(back.triangles, m.triangles);
    EXPECT_EQ(back.positions[5], m.positions[5]);
    EXPECT_THROW(formatMeshForPath(m, "out.stl"), Error);
}

// The bunny's check and repair are timed by bench/ (shadelab_mesh_bench), not here.
TEST(MeshCheck, TheBunnyIsCheckedAndItsRepairHasNoTJunctions) {
    const char* bunny = "/usr/share/glmark2/models/bunny.obj";
    if (!std::filesystem::exists(bunny)) GTEST_SKIP() << bunny << " is not installed";
    TriangleMesh m = loadMesh(bunny);
    MeshReport r = checkMesh(m);
    EXPECT_EQ(r.vertexCount, m.positions.size());
    TriangleMesh repaired = repairMesh(m);
    EXPECT_TRUE(checkMesh(repaired).tJunctions.empty());
}

}  // namespace
}  // namespace shadelab
