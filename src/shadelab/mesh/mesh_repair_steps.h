// The single steps of mesh repair (mesh_repair.h), each changing a mesh in place. None of them
// checks the result: repairMesh runs each on a copy and keeps it only when `mesh check` finds no
// count worse. Tolerances are absolute, in the mesh's units (meshTolerance). A vertex marked in
// `blocked` (indexed by vertex; shorter than the positions means the rest are not) takes part in
// no change, which is how repairMesh leaves out the few places where a step would do harm.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab::detail {

// Maps each referenced vertex to the earliest vertex within tolerance that itself stays (so that
// chains do not drift). Positions are not moved. Returns the vertices welded away.
std::size_t weldVertices(TriangleMesh& mesh, float tolerance, const std::vector<bool>& blocked);

struct DegenerateRemoval {
    std::size_t collapsed = 0;  // repeated-index triangles deleted: they have no edges
    std::size_t folded = 0;     // slivers folded into their neighbour by an edge flip
    std::size_t deleted = 0;    // slivers none of whose edges is shared by exactly two triangles
    std::size_t removed() const { return collapsed + folded + deleted; }
};

// Removes degenerate triangles without opening holes. A triangle with a repeated index is
// deleted. A sliver (distinct corners, height within tolerance) has its third corner c on its
// longest edge a-b: it and its neighbour (b, a, d) are replaced by (a, d, c) and (d, b, c), the
// flip of a-b to c-d, so every other edge keeps its two triangles. Deleting it instead would
// leave its three edges open.
DegenerateRemoval removeDegenerateTriangles(TriangleMesh& mesh, float tolerance,
                                            const std::vector<bool>& blocked);

struct NeedleCollapse {
    std::size_t edges = 0;  // short edges collapsed
};

// The degenerate triangles a fold cannot remove are needles: two corners p, q close together
// (but farther apart than the tolerance, or welding would have merged them). Collapsing the
// short edge, q into p, removes the needle and its neighbour across p-q, and its other
// triangles keep their two neighbours each. A collapse is made only where it keeps the surface
// a manifold (p and q have no common neighbour but the two across their edge), flips or
// degenerates no triangle, and moves q by at most kMaxCollapse times the tolerance and a tenth
// of the needle's longest side.
inline constexpr float kMaxCollapse = 100.0f;
NeedleCollapse collapseNeedles(TriangleMesh& mesh, float tolerance,
                               const std::vector<bool>& blocked);

// Removes each triangle with the corners of an earlier one, in either winding (a two-sided
// sheet); repairMesh keeps the result only where no edge opens. Returns the triangles removed.
std::size_t removeDuplicateTriangles(TriangleMesh& mesh, const std::vector<bool>& blocked);

struct TJunctionSplit {
    std::size_t junctions = 0;  // (vertex, edge) T-junctions resolved
    std::size_t triangles = 0;  // triangles replaced by their split
    std::size_t added = 0;      // net triangles added
};

// Splits every triangle at the vertices lying on its edges, with no new vertex: a point on one
// edge gives the fan from the opposite corner, points on several edges an ear-clipped polygon.
// An edge is split in all of its triangles or in none, so no crack opens; an edge whose split
// would make a degenerate triangle in any of them is left as it is.
// junctions are findTJunctions(mesh, tolerance), which the caller has from its check.
TJunctionSplit splitTJunctions(TriangleMesh& mesh, float tolerance,
                               const std::vector<TJunction>& junctions,
                               const std::vector<bool>& blocked);

// Orients every connected piece consistently across its manifold edges: outward (positive
// volume) for a closed piece, else the winding most of its triangles have. Returns the flips.
std::size_t orientPieces(TriangleMesh& mesh);

// Drops unreferenced vertices, keeping the order of the others. Returns the vertices dropped.
std::size_t compactVertices(TriangleMesh& mesh);

}  // namespace shadelab::detail
