// Moving a light with the mouse: a point or spot light slides in the view plane through its
// current depth, so it stays under the cursor; a directional light turns. Also where each light's
// marker is drawn, which is where the mouse picks it up.
#pragma once

#include "shadelab/core/vec_math.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/scene/camera.h"
#include "shadelab/scene/light.h"

namespace shadelab {

// The world-space point a light's marker stands for: a point or spot light's position; for a
// directional light, the point at `reach` world units from `center` against the way the light
// travels (where it comes from).
Vec3 lightMarkerWorld(const Light& light, Vec3 center, float reach);

// Moves light by (dxPixels, dyPixels) on an image height pixels high seen by camera (x right, y
// down). A point or spot light moves in the plane normal to the view direction through its
// position, by as many world units as the pixels span at its depth, so its marker follows the
// mouse exactly; its direction is kept. A light behind the eye moves at the target's depth. A
// directional light turns about the camera's up (dx) and right (dy) axes, degPerPixel degrees
// per pixel, so that the side it lights follows the mouse. A camera-space light moves as seen and
// stays in camera space.
void dragLight(Light& light, const Camera& camera, int height, float dxPixels, float dyPixels,
               float degPerPixel = 0.5f);

}  // namespace shadelab
