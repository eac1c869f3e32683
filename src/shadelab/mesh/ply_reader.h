// Stanford PLY reader: ascii, binary_little_endian and binary_big_endian.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Parses a PLY file held in memory. The vertex element must have x, y and z (any scalar type);
// nx, ny and nz, when all present, become file normals (one per vertex, normalTriangles equal to
// triangles). The face element's vertex_indices (or vertex_index) list gives polygons, split by
// PolygonTriangulator (the fan where it is valid, else ear clipping). Other properties and elements
// are skipped. A file without a face element gives a mesh without triangles. path is used in error
// messages only; errors are Error(ErrorKind::Input), "path:line: message" in the header and ascii
// data, "path: byte N: message" in binary data.
TriangleMesh readPly(std::string_view bytes, const std::string& path);

}  // namespace shadelab
