// The scenes shadelab_compare times Shadelab and llvmpipe on (issue 3): a sphere of about a
// million triangles covering half the frame under four point lights (Phong, Gouraud, flat), a
// quad filling the frame (Phong), and the Stanford bunny under one light (each mode), each with
// the speed-up over llvmpipe it should reach.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

constexpr const char* kDefaultBunnyPath = "/usr/share/glmark2/models/bunny.obj";

// What the scenes take from the command line.
struct BenchSceneSettings {
    int width = 1920, height = 1080;
    int threads = 2;  // Shadelab's render threads
    std::string bunnyPath = kDefaultBunnyPath;
};

struct BenchScene {
    std::string name;
    std::string description;
    Scene scene;
    std::vector<TriangleMesh> meshes;
    double targetRatio = 0;  // llvmpipe time / Shadelab time wanted
};

// The scene called name: sphere-phong, sphere-gouraud, sphere-flat, quad-phong, bunny-phong,
// bunny-gouraud or bunny-flat. nullopt for another name or a scene that cannot be built here
// (the bunny's file is missing).
std::optional<BenchScene> makeBenchScene(const BenchSceneSettings& settings,
                                         const std::string& name);

}  // namespace shadelab
