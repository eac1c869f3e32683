// Face and vertex normals, and the shading mesh the renderer draws: one vertex per (position,
// normal) pair, so that a crease or a file normal can give one position several normals.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

enum class NormalMethod {
    Auto,   // normals from the file when present, else Mean
    Mean,   // average of the unit normals of the incident faces (the lecture's N_v)
    Area,   // sum of unnormalised face normals: larger faces weigh more
    Angle,  // unit face normals weighted by the corner angle at the vertex
};

// Unit face normal of every triangle; a degenerate triangle gets the zero vector.
std::vector<Vec3> computeFaceNormals(const TriangleMesh& mesh);

// Unit vertex normal per position, from the faces that reference it by index. A vertex whose
// faces are all degenerate (or cancel out) gets the zero vector, never NaN. Auto means Mean.
std::vector<Vec3> computeVertexNormals(const TriangleMesh& mesh, NormalMethod method);

// Its arrays are HugeVectors: built afresh by every render() call, they are mostly fresh pages.
struct ShadingMesh {
    HugeVector<Vec3> positions;  // object space
    HugeVector<Vec3> normals;    // object space, unit or zero; one per position
    HugeVector<Triangle> triangles;
    HugeVector<Vec3> faceNormals;  // unit face normal per triangle (for flat shading)
};

// The work crease normals may take: comparisons of a corner's face with the faces around its
// vertex, at most kCreaseVisitAllowance plus kCreaseVisitsPerCorner per corner of the mesh. An
// ordinary mesh (about 6 faces around a vertex) uses a tenth of it; 3000 faces of different
// normals around one vertex of a small mesh need 9 million and are refused.
constexpr std::uint64_t kCreaseVisitAllowance = std::uint64_t(1) << 22;
constexpr std::uint64_t kCreaseVisitsPerCorner = 64;

// Builds the shading mesh. With method Auto and file normals present, the file's normals are
// used as given. Otherwise vertex normals are computed with method; a crease angle below 180
// degrees gives each corner the average over only those incident faces whose normals are within
// creaseDeg of the corner's own face (smoothing groups), splitting vertices across sharp edges.
// Throws Error(Limit) when crease normals would exceed the work limit above.
ShadingMesh buildShadingMesh(const TriangleMesh& mesh, NormalMethod method, float creaseDeg);

}  // namespace shadelab
