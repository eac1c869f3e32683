// Automatic framing and validation of cameras (see camera.h).
#include "shadelab/scene/camera.h"

#include <algorithm>
#include <cmath>

#include "shadelab/core/error.h"

namespace shadelab {

Mat4 Camera::clipFromView(float aspect) const {
    float n = nearPlane > 0.0f ? nearPlane : kUnfittedNear;
    float f = farPlane > 0.0f ? farPlane : kUnfittedFar;
    if (projection == Projection::Perspective) return perspective(fovYDeg, aspect, n, f);
    return orthographic(viewHeight(), aspect, n, f);
}

Mat4 Camera::worldFromView() const {
    Vec3 forward = normalizeOrZero(target - eye);
    Vec3 right = normalizeOrZero(cross(forward, up));
    Vec3 trueUp = cross(right, forward);
    // Columns: the eye's axes in world space, then the eye itself (lookAt transposed).
    const Vec3 columns[4] = {right, trueUp, -forward, eye};
    Mat4 m;
    for (int column = 0; column < 4; ++column) {
        m.at(0, column) = columns[column].x;
        m.at(1, column) = columns[column].y;
        m.at(2, column) = columns[column].z;
    }
    return m;
}

float Camera::viewHeight() const {
    if (orthoHeight > 0.0f) return orthoHeight;
    return 2.0f * length(target - eye) * std::tan(radians(fovYDeg) * 0.5f);
}

Light lightInWorld(Light light, const Camera& camera) {
    if (light.space == LightSpace::World) return light;
    Mat4 worldFromView = camera.worldFromView();
    light.position = transformPoint(worldFromView, light.position);
    light.direction = transformDirection(worldFromView, light.direction);
    light.space = LightSpace::World;
    return light;
}

Light lightInSpace(Light worldLight, LightSpace space, const Camera& camera) {
    if (space == LightSpace::World) return worldLight;
    Mat4 viewFromWorld = camera.viewFromWorld();
    worldLight.position = transformPoint(viewFromWorld, worldLight.position);
    worldLight.direction = transformDirection(viewFromWorld, worldLight.direction);
    worldLight.space = space;
    return worldLight;
}

void validateCamera(const Camera& c) {
    auto fail = [](const std::string& message) { throw Error(ErrorKind::Usage, message); };
    if (!isFinite(c.eye) || !isFinite(c.target) || !isFinite(c.up))
        fail("camera: eye, target and up must be finite");
    Vec3 forward = c.target - c.eye;
    if (!(length(forward) > 0.0f)) fail("camera: eye and target are the same point");
    if (!(length(c.up) > 0.0f)) fail("camera: up must not be the zero vector");
    if (!(length(cross(normalizeOrZero(forward), normalizeOrZero(c.up))) > 1e-6f))
        fail("camera: up is parallel to the view direction");
    if (!(c.fovYDeg > 0.0f && c.fovYDeg < 180.0f))
        fail("camera: field of view must be between 0 and 180 degrees (exclusive)");
    if (!(c.orthoHeight >= 0.0f) || !std::isfinite(c.orthoHeight))
        fail("camera: the orthographic height must be 0 (framed) or greater");
    if (!(c.nearPlane >= 0.0f) || !std::isfinite(c.nearPlane))
        fail("camera: near must be 0 (fitted) or greater");
    if (!(c.farPlane >= 0.0f) || !std::isfinite(c.farPlane))
        fail("camera: far must be 0 (fitted) or greater");
    if (c.nearPlane > 0.0f && c.farPlane > 0.0f && !(c.farPlane > c.nearPlane))
        fail("camera: far must be greater than near");
}

}  // namespace shadelab
