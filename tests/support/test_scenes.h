// Scenes the render tests share.
#pragma once

#include "shadelab/scene/scene.h"

namespace shadelab::testing {

// One object with the default material, seen from (0, 0, distance) looking at the origin with a
// 60-degree field of view and clip planes 0.1 and 100, width x height pixels.
inline Scene frontViewScene(int width, int height, float distance) {
    Scene s;
    s.objects.push_back({"", Mat4::identity(), Material{}});
    s.options.width = width;
    s.options.height = height;
    Camera c;
    c.eye = {0, 0, distance};
    c.target = {0, 0, 0};
    c.fovYDeg = 60.0f;
    c.nearPlane = 0.1f;
    c.farPlane = 100.0f;
    s.camera = c;
    return s;
}

}  // namespace shadelab::testing
