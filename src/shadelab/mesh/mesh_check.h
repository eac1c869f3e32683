// Checking a mesh before rendering: counts, bounds, degenerate faces, duplicate vertices,
// boundary and non-manifold edges, inconsistent winding and T-junctions (a vertex lying on an
// edge it is not part of, where Gouraud shading shows a seam). Distances are in the mesh's
// object-space units; the tolerance is relative to the diagonal of its bounding box.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

struct MeshCheckOptions {
    // Two positions closer than this times the bounding-box diagonal are the same point, and a
    // vertex closer than this to an edge lies on it.
    float relativeTolerance = 1e-5f;
    // Boundary edges (holes, an open surface such as a plane) are expected rather than a
    // problem: a closed mesh has none, and checking one is the default.
    bool allowOpen = false;
};

struct MeshEdge {
    std::uint32_t a = 0, b = 0;  // vertex indices, a < b
    int faceCount = 0;           // triangles that use the edge
};

struct DuplicateVertex {
    std::uint32_t vertex = 0;  // a referenced vertex ...
    std::uint32_t sameAs = 0;  // ... within the tolerance of this earlier one
};

// The same three corners twice, in either winding (z-fighting, or non-manifold edges). Added
// for mesh repair's never-worse rule (issue 20).
struct DuplicateTriangle {
    std::uint32_t triangle = 0;  // a triangle with distinct corners ...
    std::uint32_t sameAs = 0;    // ... that has the corners of this earlier one
};

struct TJunction {
    std::uint32_t vertex = 0;    // the vertex that lies on the edge
    std::uint32_t a = 0, b = 0;  // the edge, a < b, of which vertex is not an end
    float t = 0;                 // where along a -> b, in (0, 1)
};

struct MeshReport {
    std::size_t vertexCount = 0, triangleCount = 0;
    std::size_t referencedVertexCount = 0;  // vertices that some triangle uses
    Bounds bounds;
    float tolerance = 0;  // absolute: relativeTolerance times the bounding-box diagonal
    std::vector<std::uint32_t> degenerateTriangles;  // repeated index or height below tolerance
    std::vector<DuplicateVertex> duplicateVertices;
    std::vector<MeshEdge> boundaryEdges;      // used by one triangle
    std::vector<MeshEdge> nonManifoldEdges;   // used by more than two
    std::vector<MeshEdge> inconsistentEdges;  // two triangles traverse it the same way
    std::vector<TJunction> tJunctions;
    std::vector<DuplicateTriangle> duplicateTriangles;
    bool openAllowed = false;  // MeshCheckOptions::allowOpen: boundary edges are no problem
    // The file's polygon faces (mesh.fileFacts): non-planar and self-intersecting ones are
    // warnings, not problems (clean() and --strict ignore them), as their triangles follow the
    // corners the file gives.
    PolygonFaceFacts polygonFaces;

    // No problem found: boundary edges count as one unless open surfaces were allowed.
    bool clean() const {
        return degenerateTriangles.empty() && duplicateVertices.empty() &&
               (openAllowed || boundaryEdges.empty()) && nonManifoldEdges.empty() &&
               inconsistentEdges.empty() && tJunctions.empty() && duplicateTriangles.empty();
    }
};

// The absolute tolerance for mesh: options.relativeTolerance times its bounding-box diagonal
// (times 1 for an empty or single-point mesh).
float meshTolerance(const TriangleMesh& mesh, const MeshCheckOptions& options);

// Every check. Runs in about O(n log n) for n vertices and triangles: a uniform grid over the
// vertices (cells about twice the mean edge length) limits the vertices tested against each edge.
MeshReport checkMesh(const TriangleMesh& mesh, const MeshCheckOptions& options = {});

// The T-junctions alone, with an absolute tolerance. Each (vertex, edge) pair is listed once,
// sorted by edge and then t.
std::vector<TJunction> findTJunctions(const TriangleMesh& mesh, float tolerance);

// Triangles whose three corners an earlier one has (repeated-index triangles left out), in
// order of triangle.
std::vector<DuplicateTriangle> findDuplicateTriangles(const TriangleMesh& mesh);

// The report as text for a modeller: counts and bounds, then each problem with positions
// (at most maxListed of each kind, then how many more).
std::string formatMeshReport(const MeshReport& report, const TriangleMesh& mesh,
                             std::size_t maxListed = 10);

namespace detail {

// One use of an undirected edge by a triangle, running a -> b in the triangle's order.
struct EdgeUse {
    std::uint64_t key = 0;  // min(a, b) << 32 | max(a, b)
    std::uint32_t a = 0, b = 0, triangle = 0;
};

// Every edge of every triangle (triangles with a repeated index left out), sorted by key and
// then triangle, so that the uses of one edge are adjacent.
std::vector<EdgeUse> collectEdgeUses(const TriangleMesh& mesh);

// A repeated index, or a smallest height (twice the area over the longest side) within
// tolerance.
bool isDegenerate(const TriangleMesh& mesh, const Triangle& t, float tolerance);

// A uniform hash grid over the included vertices; queries return candidates (a superset of the
// vertices within the radius) that the caller tests exactly.
class VertexGrid {
public:
    VertexGrid(std::span<const Vec3> positions, const std::vector<bool>& include, float cellSize);
    void collectNearPoint(Vec3 p, float radius, std::vector<std::uint32_t>& out) const;
    // Candidates within radius of the segment a-b; each listed once. None for a non-finite end.
    void collectNearSegment(Vec3 a, Vec3 b, float radius, std::vector<std::uint32_t>& out) const;

private:
    std::array<int, 3> cellOf(Vec3 p) const;
    static std::uint64_t keyOf(const std::array<int, 3>& cell);
    void collectCell(const std::array<int, 3>& cell, std::vector<std::uint32_t>& out) const;

    float inverseCell_;
    std::vector<std::uint32_t> sorted_;  // vertex indices sorted by cell
    std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> ranges_;
};

}  // namespace detail

}  // namespace shadelab
