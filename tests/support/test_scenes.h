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

// A 40x20 view from (0, 0, 2) with a 90-degree field of view of the z = 0 plane, lit by one
// directional light straight down -z, and a material without a highlight (ks 0): each pixel is
// the ambient and diffuse terms alone.
inline Scene facingScene() {
    Scene s;
    Material m;
    m.ks = 0;
    s.objects.push_back({"", Mat4::identity(), m});
    s.options.width = 40;
    s.options.height = 20;
    Camera c;
    c.eye = {0, 0, 2};
    c.target = {0, 0, 0};
    c.fovYDeg = 90;
    c.nearPlane = 0.1f;
    c.farPlane = 100;
    s.camera = c;
    Light l;
    l.kind = LightKind::Directional;
    l.direction = {0, 0, -1};
    s.lights = {l};
    return s;
}

}  // namespace shadelab::testing
