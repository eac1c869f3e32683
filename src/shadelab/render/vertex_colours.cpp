#include "shadelab/render/vertex_colours.h"

#include <algorithm>
#include <unordered_map>

namespace shadelab {

bool hasUsableColours(const TriangleMesh& source) {
    if (source.colorTriangles.empty() || source.colorTriangles.size() != source.triangles.size())
        return false;
    const std::size_t n = source.colors.size();
    return std::all_of(source.colorTriangles.begin(), source.colorTriangles.end(),
                       [n](const Triangle& t) { return t[0] < n && t[1] < n && t[2] < n; });
}

ColouredShadingMesh withFileColours(const ShadingMesh& whole, const TriangleMesh& source) {
    ColouredShadingMesh out;
    out.mesh = whole;
    ShadingMesh& mesh = out.mesh;
    constexpr std::uint32_t kUnset = 0xffffffffu;
    // The colour index each shading vertex took first, and the copies made for other colours.
    std::vector<std::uint32_t> colourOf(whole.positions.size(), kUnset);
    std::unordered_map<std::uint64_t, std::uint32_t> copies;
    out.vertexColours.resize(whole.positions.size());
    out.faceColours.resize(whole.triangles.size());
    for (std::size_t t = 0; t < whole.triangles.size(); ++t) {
        const Triangle& c = source.colorTriangles[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = whole.triangles[t][k];
            if (colourOf[v] == kUnset) {
                colourOf[v] = c[k];
                out.vertexColours[v] = source.colors[c[k]];
            } else if (colourOf[v] != c[k]) {
                const std::uint64_t key = std::uint64_t(v) << 32 | c[k];
                auto [it, added] =
                    copies.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
                if (added) {
                    mesh.positions.push_back(whole.positions[v]);
                    mesh.normals.push_back(whole.normals[v]);
                    out.vertexColours.push_back(source.colors[c[k]]);
                }
                mesh.triangles[t][k] = it->second;
            }
        }
        // A face colour is its own mean; a vertex-coloured face takes the mean of its corners.
        out.faceColours[t] =
            c[0] == c[1] && c[1] == c[2]
                ? source.colors[c[0]]
                : (source.colors[c[0]] + source.colors[c[1]] + source.colors[c[2]]) / 3.0f;
    }
    return out;
}

ColouredShadingMesh withOneColour(const ShadingMesh& whole, Vec3 colour) {
    ColouredShadingMesh out;
    out.mesh = whole;
    out.vertexColours.assign(whole.positions.size(), colour);
    out.faceColours.assign(whole.triangles.size(), colour);
    return out;
}

}  // namespace shadelab
