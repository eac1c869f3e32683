// STL reader, ASCII and binary. STL stores every facet with its own three corners; coincident
// corners are welded back into shared vertices so that smooth vertex normals can be computed.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Parses an STL file held in memory. The file is binary when its size is exactly
// 84 + 50 * (the triangle count at byte 80), even if it begins with "solid" as some binary
// writers' headers do; otherwise it is ASCII if it begins with "solid", else binary. Corners
// with bit-identical float positions (with -0 equal to +0) become one vertex; a corner with a NaN
// coordinate is never welded. The facet normals are not kept: they are face normals, and the
// renderer derives those itself. path is used in error messages only; errors are
// Error(ErrorKind::Input), "path:line: message" (ASCII) or "path: byte N: message" (binary).
TriangleMesh readStl(std::string_view bytes, const std::string& path);

}  // namespace shadelab
