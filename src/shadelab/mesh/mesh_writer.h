// Mesh files as text: Wavefront OBJ and ASCII PLY, which every reader of mesh_loader.h reads back
// to the same positions and triangles (floats are written in the shortest form that reads back
// exactly). The caller writes the text (core/output_file.h's writeOutputFile), since
// the mesh layer does no file output.
#pragma once

#include <string>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// "v x y z" lines then "f i j k" (1-based); file normals as "vn" and "f i//n" when present.
// comment becomes "# " lines at the top.
std::string formatObj(const TriangleMesh& mesh, const std::string& comment = "");
// ASCII PLY 1.0 with float x, y, z and uchar/uint vertex_indices lists.
std::string formatPly(const TriangleMesh& mesh, const std::string& comment = "");

// The format for path's extension (.obj or .ply, case-insensitive; OBJ for "-", standard output);
// throws Error(Usage) for any other extension.
std::string formatMeshForPath(const TriangleMesh& mesh, const std::string& path,
                              const std::string& comment = "");

}  // namespace shadelab
