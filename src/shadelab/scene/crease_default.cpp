// Sharp edges by default where the file means them (crease_default.h).
#include "shadelab/scene/crease_default.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace shadelab {

namespace {

bool isStlPath(std::string_view path) {
    if (path.size() < 4) return false;
    std::string_view ext = path.substr(path.size() - 4);
    return std::equal(ext.begin(), ext.end(), std::string_view(".stl").begin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == b;
    });
}

}  // namespace

float objectCreaseDeg(const SceneObject& object, const RenderOptions& options) {
    if (options.normals == NormalMethod::Auto && !options.creaseGiven && isStlPath(object.mesh))
        return kStlCreaseDeg;
    return options.creaseDeg;
}

}  // namespace shadelab
