// The viewer's camera: orbit about a target, pan in the view plane, zoom along the view
// direction. It always produces an explicit Camera (eye, target, up, fov, near, far), which is
// what the viewer renders and what a saved scene file holds.
#pragma once

#include <optional>

#include "shadelab/core/vec_math.h"
#include "shadelab/scene/camera.h"

namespace shadelab {

struct OrbitCamera {
    Vec3 target{0, 0, 0};  // world space; orbiting turns about it
    float distance = 3;    // eye to target, world units, > 0
    float yawDeg = 0;      // about up, from the reference direction `back`
    float pitchDeg = 0;    // above (+) or below (-) the plane normal to up; within +-kMaxPitchDeg
    // An orthonormal frame fixed when the orbit is made: up is the camera's (and the world's)
    // up, back points from the target towards the eye at yaw 0, right = up x back.
    Vec3 up{0, 1, 0}, back{0, 0, 1}, right{1, 0, 0};
    float fovYDeg = 45;
    Projection projection = Projection::Perspective;
    float orthoHeight = 0;  // as Camera's; zoom scales it when it is given
    // Near and far as fractions of distance, so that zooming keeps the depth range around the
    // object (a zoomed-in camera would otherwise clip it away at the near plane); 0 = fitted.
    float nearOverDistance = 0, farOverDistance = 0;
    // The camera fromCamera was given, until the first orbit, pan or zoom: an unmoved view is
    // exactly the camera it came from (no rounding through angles), so a scene file opened in
    // the viewer and saved again keeps its camera to the bit.
    std::optional<Camera> unmoved;

    // The pinhole camera of this orbit; fromCamera(c).toCamera() is c.
    Camera toCamera() const;
    static OrbitCamera fromCamera(const Camera& camera);

    // Turns the eye about the target: dx pixels to the right turn it left round the object (the
    // object seems to follow the mouse), dy pixels down tilt it up. degPerPixel degrees each.
    void orbit(float dxPixels, float dyPixels, float degPerPixel = kOrbitDegPerPixel);
    // Moves target and eye together so that the point under the target follows the mouse:
    // imageHeight pixels span the field of view at the target's distance.
    void pan(float dxPixels, float dyPixels, int imageHeight);
    // Scales distance by kZoomPerStep^steps: positive steps (wheel up) move closer.
    void zoom(float steps);

    static constexpr float kOrbitDegPerPixel = 0.4f;
    static constexpr float kMaxPitchDeg = 89.0f;
    static constexpr float kZoomPerStep = 0.9f;
};

}  // namespace shadelab
