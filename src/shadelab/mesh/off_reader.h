// Object File Format (Geomview OFF) reader, text form.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Parses OFF text: an optional header keyword (OFF, or a variant such as COFF, NOFF, STOFF whose
// extra per-vertex values are ignored), the counts "vertices faces [edges]" (on the header line
// or the next), one vertex per line (x y z, then anything), one face per line (n, n 0-based
// indices, then an optional colour that is ignored). Polygons are split by PolygonTriangulator
// (the fan where it is valid, else ear clipping); '#' starts a comment. 4OFF, nOFF and binary OFF
// are rejected. path is used in error messages only; errors are Error(ErrorKind::Input),
// "path:line: message".
TriangleMesh readOff(std::string_view text, const std::string& path);

}  // namespace shadelab
