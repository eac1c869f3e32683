// Wavefront OBJ reader: v (with optional r g b vertex colours), vn, f, mtllib and usemtl
// statements; everything else (vt, g, o, s, l, p, ...) is ignored.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Parses OBJ text. Faces may be v, v/vt, v//vn or v/vt/vn, with 1-based or negative (relative)
// indices; polygons are split by PolygonTriangulator (the fan where it is valid, else ear
// clipping), each corner's normal going with it. Triangles index positions by
// the v index alone, so the file's shared vertices stay shared. Normals (vn) are kept only when
// every face gives one for every corner. path is used in error messages only; every error is
// Error(ErrorKind::Input) "path:line: message".
TriangleMesh readObj(std::string_view text, const std::string& path);

}  // namespace shadelab
