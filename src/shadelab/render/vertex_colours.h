// The file's colours on the shading mesh: O_d per shading vertex (a vertex whose corners have
// different colours, as face colours give, is split like a crease splits normals) and per
// triangle (the mean of its corners', for flat shading).
#pragma once

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

struct ColouredShadingMesh {
    ShadingMesh mesh;
    HugeVector<Vec3> vertexColours;  // one per mesh.positions
    HugeVector<Vec3> faceColours;    // one per mesh.triangles
};

// Whether source's colours are usable: present and one index triplet per triangle, in range.
bool hasUsableColours(const TriangleMesh& source);

// whole (built from source by buildShadingMesh: the same triangles in the same order) with
// source's corner colours.
ColouredShadingMesh withFileColours(const ShadingMesh& whole, const TriangleMesh& source);

// whole with one colour everywhere (an object without colours drawn beside coloured ones).
ColouredShadingMesh withOneColour(const ShadingMesh& whole, Vec3 colour);

}  // namespace shadelab
