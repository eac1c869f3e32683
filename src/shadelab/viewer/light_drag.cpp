// Light dragging in screen space (light_drag.h).
#include "shadelab/viewer/light_drag.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

Vec3 lightMarkerWorld(const Light& light, Vec3 center, float reach) {
    if (light.kind == LightKind::Directional)
        return center - normalizeOrZero(light.direction) * reach;
    return light.position;
}

void dragLight(Light& light, const Camera& camera, int height, float dxPixels, float dyPixels,
               float degPerPixel) {
    Vec3 forward = normalizeOrZero(camera.target - camera.eye);
    Vec3 right = normalizeOrZero(cross(forward, camera.up));
    Vec3 up = cross(right, forward);
    if (light.kind == LightKind::Directional) {
        // Turn the direction the light comes from (-direction) as if its marker were dragged
        // on a sphere about the object: right moves the source right, down moves it down.
        Vec3 from = -normalizeOrZero(light.direction);
        Mat4 turn = rotation(up, dxPixels * degPerPixel) * rotation(right, dyPixels * degPerPixel);
        Vec3 turned = normalizeOrZero(transformDirection(turn, from));
        if (length(turned) > 0) light.direction = -turned;
        return;
    }
    float depth = dot(light.position - camera.eye, forward);
    if (!(depth > camera.nearPlane)) depth = length(camera.target - camera.eye);
    // The view's height at this depth over its pixels (perspective: 2 d tan(fov/2)).
    float unitsPerPixel = 2.0f * depth * std::tan(radians(camera.fovYDeg) * 0.5f) /
                          static_cast<float>(std::max(1, height));
    light.position += (right * dxPixels - up * dyPixels) * unitsPerPixel;
}

}  // namespace shadelab
