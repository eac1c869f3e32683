// mesh repair on meshes built to show each way it used to damage a mesh: slivers deleted into
// holes, needles split into new slivers, welds that make non-manifold edges, splits that make
// degenerate triangles, and a second repair that changed the first one's output.
#include "shadelab/mesh/mesh_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/primitives.h"

namespace shadelab {
namespace {

// Every count of after at most the one of before.
void expectNoCountWorse(const ProblemCounts& before, const ProblemCounts& after) {
    EXPECT_EQ(describeWorsening(before, after), "")
        << "before: " << formatProblemCounts(before) << "\nafter: " << formatProblemCounts(after);
}

double totalArea(const TriangleMesh& m) {
    double area = 0;
    for (const Triangle& t : m.triangles)
        area += 0.5 * static_cast<double>(length(faceNormalScaled(m, t)));
    return area;
}

bool hasNote(const RepairReport& r, const std::string& text) {
    return std::any_of(r.notes.begin(), r.notes.end(),
                       [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

// The cube with its -Z face (0, 2, 3) + (0, 3, 1) remade so that a triangle (0, 3, q) with q
// beside the diagonal 0-3, `along` of the way from 0 to 3 and 1e-6 off it towards corner 1, is
// degenerate: a cap when q is mid-way, a needle when q is next to corner 0. Still closed.
TriangleMesh cubeWithSliver(float along) {
    TriangleMesh m = makeCube();
    auto face = std::find(m.triangles.begin(), m.triangles.end(), Triangle{0, 3, 1});
    EXPECT_NE(face, m.triangles.end());
    Vec3 p0 = m.positions[0], p3 = m.positions[3];
    Vec3 towardsCorner1 = normalizeOrZero(Vec3(1, -1, 0));
    auto q = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(p0 + (p3 - p0) * along + towardsCorner1 * 1e-6f);
    *face = {0, 3, q};
    m.triangles.push_back({0, q, 1});
    m.triangles.push_back({q, 3, 1});
    return m;
}

TEST(MeshRepair, FoldsACapSliverIntoItsNeighbourInsteadOfOpeningAHole) {
    TriangleMesh m = cubeWithSliver(0.5f);
    MeshReport before = checkMesh(m);
    ASSERT_EQ(before.degenerateTriangles.size(), 1u);
    ASSERT_TRUE(before.boundaryEdges.empty());
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.removedDegenerate, 1u);
    MeshReport after = checkMesh(repaired);
    EXPECT_TRUE(after.clean()) << formatMeshReport(after, repaired);
    // The same closed cube: six faces of area 4.
    EXPECT_NEAR(totalArea(repaired), 24.0, 1e-4);
}

TEST(MeshRepair, CollapsesTheShortEdgeOfANeedleRatherThanSplittingItIntoSlivers) {
    // q is 4e-5 from corner 0 (the tolerance is 3.5e-5): too far to weld, and the fold would
    // make another sliver, (0, 2, q).
    TriangleMesh m = cubeWithSliver(4e-5f / (2.0f * std::sqrt(2.0f)));
    MeshReport before = checkMesh(m);
    ASSERT_TRUE(before.duplicateVertices.empty());
    ASSERT_FALSE(before.degenerateTriangles.empty());
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.collapsedEdges, 1u);
    EXPECT_EQ(report.removedDegenerate, before.degenerateTriangles.size());
    MeshReport after = checkMesh(repaired);
    EXPECT_TRUE(after.clean()) << formatMeshReport(after, repaired);
    EXPECT_EQ(repaired.triangles.size(), 12u);
    EXPECT_NEAR(totalArea(repaired), 24.0, 1e-3);
}

TEST(MeshRepair, SkipsAWeldThatWouldMakeANonManifoldEdgeAndSaysWhy) {
    // Two cubes touching along the edge x = y = 1 of the first: welding its two pairs of
    // coincident vertices would give that edge four triangles.
    TriangleMesh m = makeCube();
    TriangleMesh other = makeCube();
    auto base = static_cast<std::uint32_t>(m.positions.size());
    for (Vec3 p : other.positions) m.positions.push_back(p + Vec3(2, 2, 0));
    for (Triangle t : other.triangles)
        m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    ASSERT_EQ(checkMesh(m).duplicateVertices.size(), 2u);
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.weldedVertices, 0u);
    EXPECT_TRUE(checkMesh(repaired).nonManifoldEdges.empty());
    EXPECT_TRUE(hasNote(report, "welding 2 vertices skipped: it would add 1 non-manifold edge"))
        << formatRepairReport(report);
    EXPECT_EQ(repaired.triangles, m.triangles);
}

// A split never makes a degenerate triangle (the old repair made them and then deleted them,
// which elsewhere opened holes): this junction is left, and the report says so.
TEST(MeshRepair, LeavesATJunctionWhoseSplitWouldMakeADegenerateTriangle) {
    // A patch in z = 0 with a crack: the flat triangle (a, b, c) above the x axis, and below it
    // (a, d, v) and (v, d, b) with v 1e-4 short of b. Splitting (a, b, c) at v would make
    // (c, v, b), of height 2e-6, degenerate. A cone over the patch's outline closes the rest.
    TriangleMesh m;
    m.positions = {{0, 0, 0},       {1, 0, 0},     {0.5f, 0.01f, 0},
                   {0.9999f, 0, 0}, {0.5f, -1, 0}, {0.5f, -0.5f, 1}};
    enum : std::uint32_t { a, b, c, v, d, e };
    m.triangles = {{a, b, c}, {a, d, v}, {v, d, b}, {c, b, e}, {a, c, e}, {d, a, e}, {b, d, e}};
    MeshReport before = checkMesh(m);
    // v is on a-b and, within the tolerance, on c-b too.
    ASSERT_EQ(before.tJunctions.size(), 2u);
    ASSERT_TRUE(before.degenerateTriangles.empty());
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(repaired.triangles, m.triangles);
    EXPECT_TRUE(hasNote(report, "T-junctions left: 2 (a split there would make a degenerate"))
        << formatRepairReport(report);
    EXPECT_EQ(formatRepairReport(report).rfind("nothing to repair\n", 0), 0u);
}

TEST(MeshRepair, CheckCountsARepeatedTriangleAndRepairRemovesIt) {
    TriangleMesh m = makeCube();
    m.triangles.push_back(m.triangles[4]);
    MeshReport before = checkMesh(m);
    ASSERT_EQ(before.duplicateTriangles.size(), 1u);
    EXPECT_EQ(before.duplicateTriangles[0].triangle, 12u);
    EXPECT_EQ(before.duplicateTriangles[0].sameAs, 4u);
    EXPECT_FALSE(before.clean());
    EXPECT_NE(formatMeshReport(before, m).find("duplicate triangles: 1\n  triangle 12 ("),
              std::string::npos)
        << formatMeshReport(before, m);
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.removedDuplicates, 1u);
    EXPECT_EQ(repaired.triangles, makeCube().triangles);
    EXPECT_TRUE(checkMesh(repaired).clean());
}

TEST(MeshRepair, KeepsBothSidesOfATwoSidedSheet) {
    // One triangle in both windings: removing either would open three edges.
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 1}};
    ASSERT_EQ(checkMesh(m).duplicateTriangles.size(), 1u);
    RepairReport report;
    EXPECT_EQ(repairMesh(m, &report).triangles, m.triangles);
    EXPECT_TRUE(hasNote(report, "removing 1 duplicate triangle skipped: it would add 3 boundary"))
        << formatRepairReport(report);
}

TEST(MeshRepair, AFarStrayTriangleDoesNotLetWeldingCollapseTheMesh) {
    // The stray triangle stretches the bounds to 1e9, and so the tolerance to 1e4: the whole
    // cube is within it (and the stray one too), and welding would fold each to a point.
    TriangleMesh m = makeCube();
    m.positions.insert(m.positions.end(), {{1e9f, 0, 0}, {1e9f, 1, 0}, {1e9f, 0, 1}});
    m.triangles.push_back({8, 9, 10});
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.weldedVertices, 0u);
    EXPECT_EQ(repaired.triangles, m.triangles);
    EXPECT_TRUE(hasNote(report, "welding 9 vertices skipped: it would remove 100% of the surface"))
        << formatRepairReport(report);
}

TEST(MeshRepair, RepairingARepairedMeshChangesNothing) {
    for (float along : {0.5f, 1.4e-5f}) {
        RepairReport first, second;
        TriangleMesh once = repairMesh(cubeWithSliver(along), &first);
        TriangleMesh twice = repairMesh(once, &second);
        EXPECT_TRUE(first.changedTriangles());
        EXPECT_FALSE(second.changedTriangles()) << formatRepairReport(second);
        EXPECT_EQ(twice.triangles, once.triangles);
        EXPECT_EQ(twice.positions.size(), once.positions.size());
        EXPECT_EQ(formatRepairReport(second), "nothing to repair\n");
    }
}

TEST(MeshRepair, ReportSaysWhatItWouldAddInWords) {
    ProblemCounts before, after;
    after.boundaryEdges = 165;
    after.nonManifoldEdges = 1;
    after.tJunctions = 2;
    EXPECT_EQ(describeWorsening(before, after),
              "add 165 boundary edges, 1 non-manifold edge and 2 T-junctions");
    EXPECT_EQ(describeWorsening(after, before), "");
}

// Issue 20's mesh: repair used to open 165 boundary edges in this closed wing, report 6294
// degenerate triangles removed of 842, and give 16,907 T-junctions when run on its own output.
TEST(MeshRepair, TheOpenscadWingStaysClosedAndNoCountGetsWorse) {
    const char* wing = "/usr/share/openscad/testdata/scad/misc/bad-stl-wing.stl";
    if (!std::filesystem::exists(wing)) GTEST_SKIP() << "openscad-testing-data not installed";
    TriangleMesh m = loadMesh(wing);
    ProblemCounts input = countProblems(checkMesh(m));
    ASSERT_EQ(input.boundaryEdges, 0u);
    RepairReport report;
    TriangleMesh repaired = repairMesh(m, &report);
    EXPECT_EQ(report.before, input);
    ProblemCounts output = countProblems(checkMesh(repaired));
    EXPECT_EQ(report.after, output);
    expectNoCountWorse(input, output);
    EXPECT_EQ(output.boundaryEdges, 0u);
    EXPECT_LT(output.degenerateTriangles, input.degenerateTriangles);
    EXPECT_LT(output.tJunctions, input.tJunctions);
    // Triangles of this mesh that were degenerate, not of intermediate splits.
    EXPECT_EQ(report.removedDegenerate, input.degenerateTriangles - output.degenerateTriangles);
    RepairReport again;
    EXPECT_EQ(repairMesh(repaired, &again).triangles, repaired.triangles);
    EXPECT_FALSE(again.changedTriangles()) << formatRepairReport(again);
}

}  // namespace
}  // namespace shadelab
