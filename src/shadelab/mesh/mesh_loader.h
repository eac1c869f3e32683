// Loading a mesh by name: a file (format chosen by extension, case-insensitive: .obj .ply .stl
// .off) or a built-in primitive spec ("sphere", "sphere:32:64", "cube", "plane:8", "torus:1:0.3").
// Every failure throws shadelab::Error(ErrorKind::Input) with one line naming the file and the
// line (text formats) or byte offset (binary formats).
#pragma once

#include <cstddef>
#include <string>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Hard limits that every reader enforces before allocating (stated in the README).
constexpr std::size_t kMaxMeshVertices = 50'000'000;
constexpr std::size_t kMaxMeshTriangles = 50'000'000;

bool isPrimitiveSpec(const std::string& name);
TriangleMesh loadMesh(const std::string& pathOrPrimitive);

// The contract every mesh meets before the renderer sees it, whatever its source (a file, a
// primitive, arrays): at least one triangle, counts within the limits, every position and
// normal index in range. Throws Error(ErrorKind::Input) "source: message".
void validateMesh(const TriangleMesh& mesh, const std::string& source);

}  // namespace shadelab
