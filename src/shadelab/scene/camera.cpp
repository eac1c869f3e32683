// Automatic framing and validation of cameras (see camera.h).
#include "shadelab/scene/camera.h"

#include <algorithm>
#include <cmath>

#include "shadelab/core/error.h"

namespace shadelab {

Camera frameSphere(Vec3 center, float radius, float fovYDeg, float aspect) {
    Camera camera;
    camera.fovYDeg = fovYDeg;
    if (!isFinite(center)) center = {};
    if (!(radius > 0.0f) || !std::isfinite(radius)) radius = 1.0f;
    // The sphere fits when its radius subtends half the narrower field of view.
    float halfFovY = radians(fovYDeg) * 0.5f;
    float halfFovX = std::atan(std::tan(halfFovY) * aspect);
    float halfFov = std::min(halfFovY, halfFovX);
    float distance = radius / std::sin(halfFov) * 1.05f;
    // From the front (+Z), a little to the right and above: a familiar three-quarter view.
    Vec3 direction = normalizeOrZero(Vec3{0.25f, 0.35f, 1.0f});
    camera.target = center;
    camera.eye = center + direction * distance;
    camera.up = {0, 1, 0};
    camera.nearPlane = std::max(distance - radius * 1.5f, distance * 0.01f);
    camera.farPlane = distance + radius * 1.5f;
    return camera;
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
    if (!(c.nearPlane > 0.0f) || !std::isfinite(c.nearPlane))
        fail("camera: near must be greater than 0");
    if (!(c.farPlane > c.nearPlane) || !std::isfinite(c.farPlane))
        fail("camera: far must be greater than near");
}

}  // namespace shadelab
