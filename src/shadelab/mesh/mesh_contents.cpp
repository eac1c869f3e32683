#include "shadelab/mesh/mesh_contents.h"

#include <algorithm>

namespace shadelab {

std::string formatMeshContents(const TriangleMesh& mesh) {
    std::size_t withMaterial = 0;
    for (std::uint32_t id : mesh.materialIds) withMaterial += id != TriangleMesh::kNoMaterial;
    std::string out = "file normals: " + std::string(mesh.hasFileNormals() ? "yes" : "no") + "\n";
    out += "materials: " + std::to_string(mesh.materials.size());
    if (!mesh.materials.empty())
        out += " (used by " + std::to_string(withMaterial) + " of " +
               std::to_string(mesh.triangles.size()) + " triangles)";
    out += "\n";
    const bool colours = mesh.hasFileColors();
    out += "vertex colours: " + std::string(colours && !mesh.faceColors ? "yes" : "no") + "\n";
    out += "face colours: " + std::string(colours && mesh.faceColors ? "yes" : "no") + "\n";
    return out;
}

std::vector<std::string> meshWarnings(const std::vector<TriangleMesh>& meshes) {
    std::vector<std::string> lines;
    for (const TriangleMesh& mesh : meshes)
        for (const std::string& warning : mesh.warnings)
            if (std::find(lines.begin(), lines.end(), warning) == lines.end())
                lines.push_back(warning);
    return lines;
}

}  // namespace shadelab
