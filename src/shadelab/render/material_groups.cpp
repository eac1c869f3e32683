#include "shadelab/render/material_groups.h"

#include <algorithm>

namespace shadelab {

bool hasUsableMaterials(const TriangleMesh& source) {
    if (source.materialIds.empty() || source.materialIds.size() != source.triangles.size())
        return false;
    return std::all_of(source.materialIds.begin(), source.materialIds.end(), [&](std::uint32_t id) {
        return id == TriangleMesh::kNoMaterial || id < source.materials.size();
    });
}

namespace {

std::vector<MaterialGroup> split(const ShadingMesh& whole, const TriangleMesh& source,
                                 const ColouredShadingMesh* coloured) {
    // Ids in increasing order; kNoMaterial, the largest, comes last.
    std::vector<std::uint32_t> ids(source.materialIds.begin(), source.materialIds.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<MaterialGroup> groups(ids.size());
    std::vector<std::uint32_t> newIndex(whole.positions.size());
    constexpr std::uint32_t kUnset = 0xffffffffu;
    for (std::size_t g = 0; g < ids.size(); ++g) {
        MaterialGroup& group = groups[g];
        group.materialId = ids[g];
        std::fill(newIndex.begin(), newIndex.end(), kUnset);
        for (std::size_t t = 0; t < whole.triangles.size(); ++t) {
            if (source.materialIds[t] != ids[g]) continue;
            Triangle tri;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t v = whole.triangles[t][k];
                if (newIndex[v] == kUnset) {
                    newIndex[v] = static_cast<std::uint32_t>(group.mesh.positions.size());
                    group.mesh.positions.push_back(whole.positions[v]);
                    group.mesh.normals.push_back(whole.normals[v]);
                    if (coloured) group.vertexColours.push_back(coloured->vertexColours[v]);
                }
                tri[k] = newIndex[v];
            }
            group.mesh.triangles.push_back(tri);
            group.mesh.faceNormals.push_back(whole.faceNormals[t]);
            if (coloured) group.faceColours.push_back(coloured->faceColours[t]);
        }
    }
    return groups;
}

}  // namespace

std::vector<MaterialGroup> splitByMaterial(const ShadingMesh& whole, const TriangleMesh& source) {
    return split(whole, source, nullptr);
}

std::vector<MaterialGroup> splitByMaterial(const ColouredShadingMesh& whole,
                                           const TriangleMesh& source) {
    return split(whole.mesh, source, &whole);
}

Material withFileMaterial(const Material& object, const MeshMaterial* file) {
    Material m = object;
    if (file == nullptr) return m;
    // A reflectance colour as a coefficient times a colour whose largest component is 1.
    auto split = [](Vec3 c, float& coefficient, Vec3& colour, bool setCoefficient, bool setColour) {
        const float k = std::max({c.x, c.y, c.z, 0.0f});
        if (setCoefficient) coefficient = k;
        if (setColour) colour = k > 0.0f ? c / k : Vec3{1, 1, 1};
    };
    if (file->hasDiffuse)
        split(file->diffuse, m.kd, m.color, !(object.given & Material::kGivenKd),
              !(object.given & Material::kGivenColor));
    if (file->hasSpecular)
        split(file->specular, m.ks, m.specularColor, !(object.given & Material::kGivenKs),
              !(object.given & Material::kGivenSpecularColor));
    if (file->hasShininess && !(object.given & Material::kGivenShininess))
        m.shininess = std::max(file->shininess, 0.0f);
    if (file->hasEmission && !(object.given & Material::kGivenEmission))
        m.emission = file->emission;
    return m;
}

}  // namespace shadelab
