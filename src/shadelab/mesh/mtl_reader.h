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

namespace detail {
class TextScanner;
// A material's name in newmtl and usemtl: the rest of the line up to a comment, without the
// blanks around it (names with spaces are common: "Material name with many, many spaces").
std::string_view materialName(TextScanner& scanner);
}  // namespace detail

// The .mtl file an OBJ's mtllib names: relative to the OBJ file's folder unless absolute.
std::string mtlPathFor(const std::string& objPath, std::string_view name);

}  // namespace shadelab
