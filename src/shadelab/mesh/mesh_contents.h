// What a mesh file carries besides its geometry (normals, materials, colours), as `mesh check`
// reports it, and the readers' warnings for the front ends to print.
#pragma once

#include <string>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Lines such as "materials: 2 (12 of 12 triangles)", "vertex colours: yes", one per attribute.
std::string formatMeshContents(const TriangleMesh& mesh);

// Every warning of the meshes, each line once (a mesh named twice is loaded once and copied).
std::vector<std::string> meshWarnings(const std::vector<TriangleMesh>& meshes);

}  // namespace shadelab
