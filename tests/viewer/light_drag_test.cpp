// Dragging lights in screen space: a point light stays under the cursor at its depth; a
// directional light turns with the mouse.
#include "shadelab/viewer/light_drag.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

Camera testCamera() {
    Camera c;
    c.eye = {1, 1, 4};
    c.target = {0, 0, 0};
    return c;
}

float viewDepth(const Camera& c, Vec3 p) {
    return dot(p - c.eye, normalizeOrZero(c.target - c.eye));
}

TEST(LightDrag, PointLightFollowsTheCursorAtItsDepth) {
    Camera c = testCamera();
    Light light;
    light.position = {0.5f, 0.8f, 1.0f};
    PixelPoint before = projectToPixel(c, 640, 480, light.position);
    float depthBefore = viewDepth(c, light.position);
    dragLight(light, c, 480, 40, 10);
    PixelPoint after = projectToPixel(c, 640, 480, light.position);
    // In the view plane: the depth is kept, and the marker moved by the mouse's pixels.
    EXPECT_NEAR(viewDepth(c, light.position), depthBefore, 1e-4f);
    EXPECT_NEAR(after.x - before.x, 40, 0.5f);
    EXPECT_NEAR(after.y - before.y, 10, 0.5f);
}

TEST(LightDrag, SpotLightKeepsItsDirection) {
    Camera c = testCamera();
    Light light;
    light.kind = LightKind::Spot;
    light.position = {0, 1, 1};
    light.direction = {0, -1, 0};
    dragLight(light, c, 480, -30, 5);
    EXPECT_EQ(light.direction, (Vec3{0, -1, 0}));
    EXPECT_NE(light.position, (Vec3{0, 1, 1}));
}

TEST(LightDrag, DirectionalLightSourceMovesWithTheMouse) {
    Camera c = testCamera();
    Light light;
    light.kind = LightKind::Directional;
    light.direction = normalizeOrZero(c.target - c.eye);  // from behind the viewer
    Vec3 center{0, 0, 0};
    PixelPoint before = projectToPixel(c, 640, 480, lightMarkerWorld(light, center, 2));
    dragLight(light, c, 480, 30, 0);
    PixelPoint after = projectToPixel(c, 640, 480, lightMarkerWorld(light, center, 2));
    EXPECT_NEAR(length(light.direction), 1.0f, 1e-5f);
    EXPECT_GT(after.x, before.x + 1);     // the source moved right
    EXPECT_NEAR(light.position.x, 0, 0);  // a directional light's position is left alone
}

TEST(LightDrag, LightBehindTheEyeMovesAtTheTargetsDepth) {
    Camera c = testCamera();
    Light light;
    light.position = c.eye + (c.eye - c.target);  // behind the camera
    Vec3 start = light.position;
    dragLight(light, c, 480, 48, 0);
    // 48 pixels of 480 at the target's depth: a tenth of the view's height there.
    float distance = length(c.target - c.eye);
    float expected = 0.1f * 2 * distance * std::tan(radians(c.fovYDeg) * 0.5f);
    EXPECT_NEAR(length(light.position - start), expected, 1e-4f);
}

}  // namespace
}  // namespace shadelab
