// Orbit, pan and zoom of the viewer's camera (orbit_camera.h).
#include "shadelab/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

Camera OrbitCamera::toCamera() const {
    if (unmoved) {
        Camera camera = *unmoved;
        camera.fovYDeg = fovYDeg;  // the panel's slider changes it without moving the eye
        return camera;
    }
    float yaw = radians(yawDeg), pitch = radians(pitchDeg);
    Vec3 horizontal = back * std::cos(yaw) + right * std::sin(yaw);
    Vec3 direction = horizontal * std::cos(pitch) + up * std::sin(pitch);
    Camera camera;
    camera.target = target;
    camera.eye = target + direction * distance;
    camera.up = up;
    camera.fovYDeg = fovYDeg;
    camera.projection = projection;
    camera.orthoHeight = orthoHeight;
    camera.nearPlane = nearOverDistance * distance;
    camera.farPlane = farOverDistance * distance;
    return camera;
}

OrbitCamera OrbitCamera::fromCamera(const Camera& camera) {
    OrbitCamera orbit;
    orbit.target = camera.target;
    Vec3 toEye = camera.eye - camera.target;
    orbit.distance = length(toEye);
    if (!(orbit.distance > 0)) orbit.distance = 1;
    orbit.up = normalizeOrZero(camera.up);
    if (!(length(orbit.up) > 0)) orbit.up = {0, 1, 0};
    Vec3 direction = toEye / orbit.distance;
    // back: the eye direction with its up component removed; when the eye is straight above or
    // below the target any direction normal to up will do.
    Vec3 flat = direction - orbit.up * dot(direction, orbit.up);
    if (length(flat) < 1e-4f)
        flat = cross(orbit.up, std::abs(orbit.up.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 0, 1});
    orbit.back = normalizeOrZero(flat);
    orbit.right = cross(orbit.up, orbit.back);
    orbit.yawDeg = 0;
    orbit.pitchDeg =
        std::clamp(degrees(std::asin(std::clamp(dot(direction, orbit.up), -1.0f, 1.0f))),
                   -kMaxPitchDeg, kMaxPitchDeg);
    orbit.fovYDeg = camera.fovYDeg;
    orbit.projection = camera.projection;
    orbit.orthoHeight = camera.orthoHeight;
    orbit.nearOverDistance = camera.nearPlane / orbit.distance;
    orbit.farOverDistance = camera.farPlane / orbit.distance;
    orbit.unmoved = camera;
    return orbit;
}

void OrbitCamera::orbit(float dxPixels, float dyPixels, float degPerPixel) {
    unmoved.reset();
    yawDeg = std::remainder(yawDeg - dxPixels * degPerPixel, 360.0f);
    pitchDeg = std::clamp(pitchDeg + dyPixels * degPerPixel, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, int imageHeight) {
    unmoved.reset();
    Camera camera = toCamera();
    Vec3 forward = normalizeOrZero(camera.target - camera.eye);
    Vec3 screenRight = normalizeOrZero(cross(forward, up));
    Vec3 screenUp = cross(screenRight, forward);
    // World units per pixel at the target's depth: the view's height there over its pixels.
    float unitsPerPixel = camera.projection == Projection::Orthographic
                              ? camera.viewHeight() / static_cast<float>(std::max(1, imageHeight))
                              : 2.0f * distance * std::tan(radians(fovYDeg) * 0.5f) /
                                    static_cast<float>(std::max(1, imageHeight));
    // Pixel y grows downwards; the object follows the mouse, so the target moves against it.
    target += (screenRight * -dxPixels + screenUp * dyPixels) * unitsPerPixel;
}

void OrbitCamera::zoom(float steps) {
    unmoved.reset();
    float before = distance;
    distance *= std::pow(kZoomPerStep, steps);
    distance = std::clamp(distance, 1e-4f, 1e6f);
    // An orthographic view zooms by its height (its distance alone changes nothing on screen).
    orthoHeight *= distance / before;
}

}  // namespace shadelab
