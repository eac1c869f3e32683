// What the gallery's special panels share: labels of parameter values and a renderer of scenes
// that loads each mesh once. Internal to gallery/ and the figures made from their files
// (batch/gallery_figures.cpp).
#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/gallery/figure.h"
#include "shadelab/gallery/figures.h"
#include "shadelab/image/image.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/scene.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab::detail {

// "%g" of a value, as labels show parameters.
inline std::string num(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

// Reads scene files and renders them, loading each mesh once per figure.
class PanelRenderer {
public:
    explicit PanelRenderer(const GalleryOptions& options) : options_(options) {}

    Scene load(const std::string& file) const {
        std::string path = (std::filesystem::path(options_.scenesDir) / file).string();
        Scene scene = loadSceneFile(path);
        scene.options.threads = options_.threads;
        return scene;
    }

    // Makes mesh the one used for objects whose mesh is `name` (a name that is not a file).
    void provideMesh(const std::string& name, TriangleMesh mesh) { cache_[name] = std::move(mesh); }

    const TriangleMesh& mesh(const std::string& name) {
        auto it = cache_.find(name);
        if (it == cache_.end()) it = cache_.emplace(name, loadMesh(name)).first;
        return it->second;
    }

    Image render(const Scene& scene) {
        std::vector<TriangleMesh> meshes;
        for (const SceneObject& object : scene.objects) meshes.push_back(mesh(object.mesh));
        return shadelab::render(scene, meshes);
    }

private:
    GalleryOptions options_;
    std::map<std::string, TriangleMesh> cache_;
};

}  // namespace shadelab::detail
