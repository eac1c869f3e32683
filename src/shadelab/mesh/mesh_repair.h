// Repairing a mesh for rendering: welds duplicate vertices, removes degenerate triangles,
// splits triangles at T-junctions so that neighbours share every vertex along their common
// edges, makes the winding consistent, and drops unreferenced vertices.
#pragma once

#include <cstddef>
#include <string>

#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

struct RepairReport {
    std::size_t weldedVertices = 0;       // vertices merged into an earlier one
    std::size_t removedDegenerate = 0;    // triangles removed as degenerate
    std::size_t tJunctionsSplit = 0;      // (vertex, edge) T-junctions resolved
    std::size_t splitTriangles = 0;       // triangles replaced by a fan
    std::size_t addedTriangles = 0;       // net triangles added by the splits
    std::size_t addedVertices = 0;        // centroids added to split triangles
    std::size_t flippedTriangles = 0;     // triangles whose winding was reversed
    std::size_t removedUnreferenced = 0;  // vertices no triangle used
    bool droppedFileNormals = false;      // the input's normals were dropped (recomputed later)
};

// The repaired mesh. The steps, in order: weld positions within the tolerance (the earliest
// vertex stays); remove triangles that have become degenerate; split each triangle that has
// vertices on its edges (into a fan from the opposite corner when they are on one edge, else
// from a new centroid vertex); orient each connected piece consistently across its manifold
// edges (outward for a closed piece, else keeping the majority's winding); drop unreferenced
// vertices. File normals are dropped, since the topology changes.
TriangleMesh repairMesh(const TriangleMesh& mesh, RepairReport* report = nullptr,
                        const MeshCheckOptions& options = {});

// "welded 3 duplicate vertices\n..." with one line per kind of change, or "nothing to repair".
std::string formatRepairReport(const RepairReport& report);

}  // namespace shadelab
