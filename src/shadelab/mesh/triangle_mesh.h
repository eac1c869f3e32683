// TriangleMesh: the indexed triangle mesh every reader produces and every renderer consumes.
// It keeps the shared-vertex topology of the file: a position referenced by the same index from
// several faces is one vertex, whatever texture or normal indices the faces also carry.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/core/vec_math.h"

namespace shadelab {

using Triangle = std::array<std::uint32_t, 3>;

// Facts about a file's polygon faces (more than three corners), which mesh check reports.
struct PolygonFaceFacts {
    std::size_t polygonFaces = 0;
    std::size_t nonPlanarFaces = 0;  // polygon_triangulation.h: kNonPlanarTolerance
    float largestNonPlanarity = 0;   // largest corner distance / face size over polygon faces
    // Self-intersecting, folded or of zero net area with a non-zero extent: no set of triangles
    // covers the outline exactly once, and the split given covers it as best it can.
    std::size_t nonSimpleFaces = 0;
    // Split as a fan of their remaining corners once the work allowance ran out.
    std::size_t facesBeyondWorkLimit = 0;
};

// What a reader found in the file beyond its triangles, for mesh check (zero for a primitive).
struct MeshFileFacts {
    PolygonFaceFacts polygons;
};

// A material of the file (an OBJ .mtl's newmtl block): the values it states, each with a flag
// saying whether it does. Colours are taken as linear RGB, as written (docs/colours.md).
struct MeshMaterial {
    std::string name;
    Vec3 ambient{0, 0, 0}, diffuse{0, 0, 0}, specular{0, 0, 0}, emission{0, 0, 0};  // Ka Kd Ks Ke
    float shininess = 0;                                                            // Ns
    bool hasAmbient = false, hasDiffuse = false, hasSpecular = false, hasEmission = false,
         hasShininess = false;
};

// The arrays are HugeVectors: a reader fills them in fresh memory, where each 4 KiB page costs a
// fault, dear on a virtual machine; in whole, aligned 2 MiB pages there is one fault for 512
// (advising huge pages for an unaligned std::vector covers only the whole pages inside it).
struct TriangleMesh {
    // Object-space positions, indexed by triangles. Triangles are counter-clockwise seen from
    // the side their normal points to (the OBJ / PLY / OFF / STL convention).
    HugeVector<Vec3> positions;
    HugeVector<Triangle> triangles;

    // Normals stored in the file, if any: normalTriangles[t][k] indexes normals for corner k of
    // triangle t. Either both are empty or normalTriangles.size() == triangles.size().
    HugeVector<Vec3> normals;
    HugeVector<Triangle> normalTriangles;

    // Object colours O_d stored in the file (linear RGB, 0 to 1), per corner like the normals:
    // colorTriangles[t][k] indexes colors for corner k of triangle t. Vertex colours have
    // colorTriangles == triangles; face colours one colour per triangle, every corner naming it.
    // Either both are empty or colorTriangles.size() == triangles.size().
    HugeVector<Vec3> colors;
    HugeVector<Triangle> colorTriangles;
    // Where the faces say "colors[...] per face" rather than per vertex (for mesh check).
    bool faceColors = false;

    // The file's materials, and for each triangle the index of its own in materials, or
    // kNoMaterial (the object's material). Either materialIds is empty or it has one entry
    // per triangle.
    static constexpr std::uint32_t kNoMaterial = 0xffffffffu;
    std::vector<MeshMaterial> materials;
    std::vector<std::uint32_t> materialIds;

    // What the reader could not use but did not refuse (a missing .mtl file, an unknown
    // material name), as "path:line: message" lines for the front ends to print.
    std::vector<std::string> warnings;

    MeshFileFacts fileFacts;

    bool hasFileNormals() const { return !normalTriangles.empty(); }
    bool hasFileColors() const { return !colorTriangles.empty(); }
    bool hasFileMaterials() const { return !materialIds.empty(); }
};

// Axis-aligned bounds of the positions that triangles reference (finite ones only).
struct Bounds {
    Vec3 min{0, 0, 0}, max{0, 0, 0};
    bool empty = true;
    Vec3 center() const { return (min + max) * 0.5f; }
    // Radius of the bounding sphere around center().
    float radius() const { return lengthOfAny(max - min) * 0.5f; }
};

Bounds computeBounds(const TriangleMesh& mesh);

// Unnormalised face normal (B-A) x (C-A): length is twice the triangle's area.
inline Vec3 faceNormalScaled(const TriangleMesh& mesh, const Triangle& t) {
    Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    return cross(b - a, c - a);
}

}  // namespace shadelab
