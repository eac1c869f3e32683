// Camera: a pinhole looking from eye to target, OpenGL-style perspective.
#pragma once

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

struct Camera {
    Vec3 eye{0, 0, 3};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    float fovYDeg = 45.0f;   // vertical field of view, degrees
    float nearPlane = 0.1f;  // distances along the view direction, world units, 0 < near < far
    float farPlane = 100.0f;

    Mat4 viewFromWorld() const { return lookAt(eye, target, up); }
    Mat4 clipFromView(float aspect) const {
        return perspective(fovYDeg, aspect, nearPlane, farPlane);
    }
};

// A camera that frames the world-space sphere (center, radius): it looks at the centre from the
// front, a little to the right and above, at a distance where the sphere fits the field of view.
Camera frameSphere(Vec3 center, float radius, float fovYDeg, float aspect);

// Throws a Usage error when the camera cannot define a view (eye == target, up parallel to the
// view direction, field of view outside (0, 180), near <= 0 or far <= near, non-finite values).
void validateCamera(const Camera& camera);

}  // namespace shadelab
