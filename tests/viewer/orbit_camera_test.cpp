// The viewer's orbit camera: it reproduces the camera it starts from, and orbit, pan and zoom
// move the eye the way the mouse asks.
#include "shadelab/viewer/orbit_camera.h"

#include <gtest/gtest.h>

#include "shadelab/gallery/projection.h"

namespace shadelab {
namespace {

void expectNear(Vec3 a, Vec3 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(OrbitCamera, FromCameraThenToCameraGivesTheSameCamera) {
    Camera c;
    c.eye = {1, 2, 5};
    c.target = {0.5f, -0.5f, 0};
    c.up = {0, 1, 0};
    c.fovYDeg = 30;
    c.nearPlane = 0.5f;
    c.farPlane = 50;
    Camera back = OrbitCamera::fromCamera(c).toCamera();
    EXPECT_EQ(back.eye, c.eye);  // unmoved: exactly the camera it came from
    // Moved by nothing, the angles give the same camera up to rounding.
    OrbitCamera turned = OrbitCamera::fromCamera(c);
    turned.orbit(0, 0);
    back = turned.toCamera();
    expectNear(back.eye, c.eye);
    expectNear(back.target, c.target);
    expectNear(back.up, c.up);
    EXPECT_FLOAT_EQ(back.fovYDeg, 30);
    EXPECT_NEAR(back.nearPlane, 0.5f, 1e-5f);
    EXPECT_NEAR(back.farPlane, 50, 1e-3f);
}

TEST(OrbitCamera, WorksWithAnUpOtherThanY) {
    Camera c;
    c.eye = {4, 0, 1};
    c.target = {0, 0, 0};
    c.up = {0, 0, 1};
    OrbitCamera orbit = OrbitCamera::fromCamera(c);
    expectNear(orbit.toCamera().eye, c.eye);
    orbit.orbit(100, 0);
    Camera turned = orbit.toCamera();
    EXPECT_NEAR(turned.eye.z, 1.0f, 1e-4f);  // turning about up keeps the height along up
    EXPECT_NEAR(length(turned.eye - turned.target), length(c.eye - c.target), 1e-4f);
}

TEST(OrbitCamera, DraggingRightTurnsTheObjectToTheRight) {
    // A point on the front of the object, left of centre, moves right on screen.
    OrbitCamera orbit = OrbitCamera::fromCamera(Camera{});
    Vec3 point{-0.3f, 0, 0.5f};
    PixelPoint before = projectToPixel(orbit.toCamera(), 400, 300, point);
    orbit.orbit(20, 0);
    PixelPoint after = projectToPixel(orbit.toCamera(), 400, 300, point);
    EXPECT_GT(after.x, before.x + 1);
}

TEST(OrbitCamera, PitchStopsShortOfThePoles) {
    OrbitCamera orbit = OrbitCamera::fromCamera(Camera{});
    orbit.orbit(0, 100000);
    EXPECT_LE(orbit.pitchDeg, OrbitCamera::kMaxPitchDeg);
    validateCamera(orbit.toCamera());  // up is never parallel to the view direction
}

TEST(OrbitCamera, PanMovesThePointUnderTheTargetWithTheMouse) {
    OrbitCamera orbit = OrbitCamera::fromCamera(Camera{});
    Vec3 target = orbit.target;
    orbit.pan(40, -25, 300);
    PixelPoint p = projectToPixel(orbit.toCamera(), 400, 300, target);
    EXPECT_NEAR(p.x, 200 + 40, 0.05f);
    EXPECT_NEAR(p.y, 150 - 25, 0.05f);
}

TEST(OrbitCamera, ZoomInMovesTheEyeCloserAndKeepsTheDepthRange) {
    Camera given;
    given.nearPlane = 0.5f;
    given.farPlane = 50;
    OrbitCamera orbit = OrbitCamera::fromCamera(given);
    Camera before = orbit.toCamera();
    orbit.zoom(2);
    Camera after = orbit.toCamera();
    float ratio = OrbitCamera::kZoomPerStep * OrbitCamera::kZoomPerStep;
    EXPECT_NEAR(length(after.eye - after.target), ratio * length(before.eye - before.target),
                1e-5f);
    EXPECT_NEAR(after.nearPlane, ratio * before.nearPlane, 1e-6f);
}

TEST(OrbitCamera, ZoomScalesAnOrthographicViewsHeight) {
    Camera c;
    c.eye = {0, 0, 4};
    c.projection = Projection::Orthographic;
    c.orthoHeight = 2;
    OrbitCamera orbit = OrbitCamera::fromCamera(c);
    orbit.zoom(1);
    Camera after = orbit.toCamera();
    EXPECT_EQ(after.projection, Projection::Orthographic);
    EXPECT_NEAR(after.orthoHeight, 2 * OrbitCamera::kZoomPerStep, 1e-6f);
}

}  // namespace
}  // namespace shadelab
