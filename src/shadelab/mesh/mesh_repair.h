// Repairing a mesh for rendering: welds duplicate vertices, removes degenerate triangles,
// splits triangles at T-junctions so that neighbours share every vertex along their common
// edges, makes the winding consistent, and drops unreferenced vertices. No step is kept that
// makes any count of `mesh check` worse, and repairing a repaired mesh changes nothing.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// The problems `mesh check` counts (MeshReport), as numbers to compare.
struct ProblemCounts {
    std::size_t degenerateTriangles = 0, duplicateVertices = 0, boundaryEdges = 0,
                nonManifoldEdges = 0, inconsistentEdges = 0, tJunctions = 0, duplicateTriangles = 0;
    bool operator==(const ProblemCounts&) const = default;
};

ProblemCounts countProblems(const MeshReport& report);

// "add 165 boundary edges and 3 T-junctions": the counts higher in after than in before, or ""
// when none is.
std::string describeWorsening(const ProblemCounts& before, const ProblemCounts& after);

// "0 degenerate triangles, 0 duplicate vertices, 2 boundary edges, ..." (every count).
std::string formatProblemCounts(const ProblemCounts& counts);

struct RepairReport {
    std::size_t weldedVertices = 0;       // vertices merged into an earlier one
    std::size_t removedDegenerate = 0;    // the input's degenerate triangles no longer there
    std::size_t collapsedEdges = 0;       // short edges of needle triangles collapsed
    std::size_t removedDuplicates = 0;    // triangles with the corners of an earlier one
    std::size_t tJunctionsSplit = 0;      // (vertex, edge) T-junctions resolved
    std::size_t splitTriangles = 0;       // triangles replaced by their split
    std::size_t addedTriangles = 0;       // net triangles added by the splits
    std::size_t flippedTriangles = 0;     // triangles whose winding was reversed
    std::size_t removedUnreferenced = 0;  // vertices no triangle used
    bool droppedFileNormals = false;      // the input's normals were dropped (recomputed later)
    // Steps not taken, or taken in part, and why: "welding skipped: it would add 165 boundary
    // edges", "T-junctions left: 3 (splitting there would make degenerate triangles)".
    std::vector<std::string> notes;
    ProblemCounts before, after;  // `mesh check`'s counts of the input and of the result

    // Whether the triangles differ from the input's (beyond dropping unreferenced vertices).
    bool changedTriangles() const {
        return weldedVertices || removedDegenerate || collapsedEdges || removedDuplicates ||
               tJunctionsSplit || flippedTriangles;
    }
};

// The repaired mesh. Rounds of these steps, each run on a copy that is kept only if `mesh check`
// (with options) counts no problem more than before it and at least one fewer: weld positions
// within the tolerance (the earliest vertex stays); remove degenerate triangles (deleting the
// ones with a repeated index, folding slivers into their neighbour by an edge flip, collapsing
// the short edge of needles); remove triangles repeating an earlier one's corners; split the
// triangles that have vertices on their edges, with no new vertex; orient each connected piece
// consistently across its manifold edges (outward for a closed piece, else keeping the
// majority's winding). The rounds repeat until one changes nothing, so the result is a fixed
// point: repairing it again changes nothing. Then unreferenced vertices are dropped. File
// normals are dropped, since the topology may change.
TriangleMesh repairMesh(const TriangleMesh& mesh, RepairReport* report = nullptr,
                        const MeshCheckOptions& options = {});

// One line per kind of change ("welded duplicate vertices: 3"), or "nothing to repair", then
// the notes.
std::string formatRepairReport(const RepairReport& report);

}  // namespace shadelab
