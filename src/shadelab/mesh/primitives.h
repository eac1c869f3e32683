// Built-in meshes, centred at the origin with +Y up: a UV sphere, a cube, a subdivided plane and
// a torus. Every one is counter-clockwise seen from outside (or from +Z for the plane), shares
// its vertices (the sphere and torus have no duplicated seam), and has no file normals.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Bounds on the parameters, chosen so that no primitive exceeds kMaxMeshTriangles.
constexpr int kMaxPrimitiveSegments = 4096;
constexpr int kTorusRings = 64;  // segments around the axis of symmetry
constexpr int kTorusSides = 32;  // segments around the tube

// Unit sphere, poles at +-Y: one vertex per pole, stacks - 1 rings of slices vertices.
// stacks in [2, kMaxPrimitiveSegments], slices in [3, kMaxPrimitiveSegments].
TriangleMesh makeSphere(int stacks, int slices);
// The cube [-1, 1]^3: 8 vertices, 12 triangles.
TriangleMesh makeCube();
// The square [-1, 1]^2 in the plane z = 0, facing +Z, split into divisions x divisions quads of
// two triangles each. divisions in [1, kMaxPrimitiveSegments].
TriangleMesh makePlane(int divisions);
// Torus around the Y axis (lying flat in the XZ plane): the tube's centre circle has radius
// majorRadius, the tube radius minorRadius (both finite and positive).
TriangleMesh makeTorus(float majorRadius, float minorRadius);

// True when the text before the first ':' is sphere, cube, plane or torus: such a name is a
// primitive spec, never a file ("./sphere" or "sphere.obj" name files).
bool namesPrimitive(std::string_view spec);

// Builds the primitive a spec names: "sphere[:STACKS[:SLICES]]" (default 32 stacks, slices twice
// the stacks, so 64), "cube", "plane[:N]" (default 1), "torus[:MAJOR[:MINOR]]" (default 1 and
// 0.35; a lone MAJOR keeps that proportion). Throws Error(ErrorKind::Input) "SPEC: message"
// for a malformed or out-of-range parameter.
TriangleMesh makePrimitive(const std::string& spec);

}  // namespace shadelab
