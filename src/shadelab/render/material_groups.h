// A mesh with the file's materials (OBJ usemtl) is drawn as one group of triangles per
// material, each with its own Material: the pipelines draw a group as they draw an object, so
// both draw materials alike with no per-triangle work, and a mesh without materials takes no
// part of this.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/vertex_colours.h"
#include "shadelab/scene/material.h"

namespace shadelab {

// The triangles of one material, with the vertices they use (normals as the whole mesh's, so
// that smoothing crosses material borders as it does without materials).
struct MaterialGroup {
    std::uint32_t materialId = TriangleMesh::kNoMaterial;
    ShadingMesh mesh;
    HugeVector<Vec3> vertexColours, faceColours;  // with colours: of mesh's vertices, triangles
};

// Whether source's materials are usable: present, one id per triangle, each in range or
// kNoMaterial.
bool hasUsableMaterials(const TriangleMesh& source);

// Splits whole (built from source by buildShadingMesh: the same triangles in the same order)
// into one group per material id, in increasing id order, kNoMaterial last.
std::vector<MaterialGroup> splitByMaterial(const ShadingMesh& whole, const TriangleMesh& source);
// The same for a mesh with colours, each group carrying its vertices' and triangles' colours.
std::vector<MaterialGroup> splitByMaterial(const ColouredShadingMesh& whole,
                                           const TriangleMesh& source);

// The material a group is drawn with: object's, with the file's values (file may be null: none)
// in every field that the command line or scene file did not set (Material::given):
//   Kd -> k_d = max(Kd), O_d = Kd / k_d;  Ks -> k_s = max(Ks), O_s = Ks / k_s;  Ns -> n;
//   Ke -> emission. Ka is not used: k_a stays the object's (docs/colours.md says why).
Material withFileMaterial(const Material& object, const MeshMaterial* file);

}  // namespace shadelab
