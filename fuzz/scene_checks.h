// Invariants of a Scene that the scene file or the command line accepted: every value within
// the rules the renderer relies on, so that nothing it reads can be NaN, out of range or huge.
#pragma once

#include <cmath>

#include "fuzz_support.h"
#include "shadelab/scene/camera.h"
#include "shadelab/scene/scene.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab::fuzz {

inline bool isColour(Vec3 c) { return isFinite(c) && c.x >= 0 && c.y >= 0 && c.z >= 0; }

inline void checkScene(const Scene& scene) {
    const RenderOptions& o = scene.options;
    require(o.width >= 1 && o.width <= kMaxImageSide, "image width out of range");
    require(o.height >= 1 && o.height <= kMaxImageSide, "image height out of range");
    require(o.ssaa >= 1 && o.ssaa <= kMaxSsaa, "ssaa out of range");
    require(imageSamplesViolation(o.width, o.height, o.ssaa).empty(), "image over the limit");
    require(o.threads >= 0 && o.threads <= kMaxThreads, "threads out of range");
    require(o.creaseDeg >= 0 && o.creaseDeg <= 180, "crease out of range");
    require(isColour(o.background), "background not a colour");
    require(isColour(scene.ambient), "ambient not a colour");
    require(scene.fovYDeg > 0 && scene.fovYDeg < 180, "fov out of range");
    if (scene.camera) {
        try {
            validateCamera(*scene.camera);
        } catch (const Error& e) {
            violated(std::string("an accepted camera is invalid: ") + e.what());
        }
    }
    for (const Light& light : scene.lights) {
        require(isFinite(light.position) && isFinite(light.direction), "light not finite");
        require(length(light.direction) > 0, "light direction zero");
        require(isColour(light.diffuse) && isColour(light.specular), "light colour");
        require(attenuationViolation(light.attenuation).empty(), "light attenuation");
        require(light.spotCutoffDeg >= 0 && light.spotCutoffDeg <= 90, "spot cutoff");
        require(light.spotExponent >= 0 && std::isfinite(light.spotExponent), "spot exponent");
    }
    for (const SceneObject& object : scene.objects) {
        require(!object.mesh.empty(), "object without a mesh");
        for (const auto& column : object.worldFromObject.m)
            for (float v : column) require(std::isfinite(v), "transform not finite");
        const Material& m = object.material;
        for (float k : {m.ka, m.kd, m.ks, m.shininess})
            require(k >= 0 && std::isfinite(k), "material coefficient");
        require(isColour(m.color) && isColour(m.specularColor) && isColour(m.emission),
                "material colour");
    }
}

}  // namespace shadelab::fuzz
