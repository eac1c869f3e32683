// Wavefront MTL reader: the newmtl blocks an OBJ's mtllib names, with the values the local
// illumination model uses (Ka, Kd, Ks, Ke, Ns). Texture maps, illum, d / Tr (the renderer has no
// blending), Ni and the rest are ignored.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// Parses MTL text. A colour is "K? r g b" or "K? grey"; "spectral" and "xyz" colours are not
// RGB and are refused. path is used in messages only; every error is Error(ErrorKind::Input)
// "path:line: message".
std::vector<MeshMaterial> readMtl(std::string_view text, const std::string& path);

// The .mtl file an OBJ's mtllib names: relative to the OBJ file's folder unless absolute.
std::string mtlPathFor(const std::string& objPath, std::string_view name);

}  // namespace shadelab
