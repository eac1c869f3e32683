// Where world-space points land in a rendered image, for drawing markers and wireframes over a
// render and for measuring a figure's effect at a known place.
#pragma once

#include "shadelab/core/vec_math.h"
#include "shadelab/scene/camera.h"

namespace shadelab {

struct PixelPoint {
    float x = 0, y = 0;    // pixel coordinates: x right, y down, pixel centres at +0.5
    float depth = 0;       // NDC z mapped to [0, 1], as the renderer's depth buffer
    bool visible = false;  // in front of the near plane and inside the view volume
};

// The pixel a world-space point projects to in a width x height image seen by camera, with the
// renderer's conventions (OpenGL perspective, row 0 at the top).
PixelPoint projectToPixel(const Camera& camera, int width, int height, Vec3 pointWorld);

}  // namespace shadelab
