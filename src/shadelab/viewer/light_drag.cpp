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
    if (light.space != LightSpace::World) {
        // A headlight is dragged where it is seen, and stays in the camera's space.
        Light world = lightInWorld(light, camera);
        dragLight(world, camera, height, dxPixels, dyPixels, degPerPixel);
        light = lightInSpace(world, light.space, camera);
        return;
    }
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
    // A light in (or behind, or within 1% of the target's distance of) the eye's plane, like
    // the default light beside the eye, moves as if it were at the target's depth.
    float targetDistance = length(camera.target - camera.eye);
    float depth = dot(light.position - camera.eye, forward);
    if (!(depth > std::max(camera.nearPlane, 0.01f * targetDistance))) depth = targetDistance;
    // The view's height at this depth over its pixels (perspective: 2 d tan(fov/2)).
    float unitsPerPixel = 2.0f * depth * std::tan(radians(camera.fovYDeg) * 0.5f) /
                          static_cast<float>(std::max(1, height));
    light.position += (right * dxPixels - up * dyPixels) * unitsPerPixel;
}

}  // namespace shadelab
