// Camera: a pinhole looking from eye to target, OpenGL-style perspective.
#pragma once

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/light.h"

namespace shadelab {

enum class Projection { Perspective, Orthographic };

struct Camera {
    Vec3 eye{0, 0, 3};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    float fovYDeg = 45.0f;  // vertical field of view, degrees (perspective)
    Projection projection = Projection::Perspective;
    // Orthographic: the height of the view, world units; 0 = the perspective view's height at
    // the target (2 |target - eye| tan(fov / 2)), so that switching projection keeps the size.
    float orthoHeight = 0.0f;
    // Distances along the view direction, world units, near < far. 0 means "fitted": the
    // renderer sets it from the objects' bounds (fitClipPlanes in framing.h) before drawing.
    float nearPlane = 0.0f;
    float farPlane = 0.0f;

    Mat4 viewFromWorld() const { return lookAt(eye, target, up); }
    // The inverse of viewFromWorld: eye space (x right, y up, -z forward) to world space.
    Mat4 worldFromView() const;
    // A plane still 0 (not yet fitted) stands for kUnfittedNear / kUnfittedFar here, which is
    // right wherever only x and y matter (overlays, figure labels).
    Mat4 clipFromView(float aspect) const;
    // The orthographic view's height as drawn (orthoHeight, or what 0 stands for).
    float viewHeight() const;

    static constexpr float kUnfittedNear = 0.1f, kUnfittedFar = 100.0f;
};

// Which world axis points up on screen for the automatic camera: Y for most meshes, Z for CAD
// files (STL, 3MF) and Blender exports.
enum class UpAxis { PosX, NegX, PosY, NegY, PosZ, NegZ };

// How the automatic camera (a scene without eye or target) is placed, and the projection of
// whichever camera is used. The eye looks at the centre of the objects' box from azimuth and
// elevation; the distance (perspective) or the view height (orthographic) is the smallest that
// shows every vertex with a 5% margin, unless given; zoom then magnifies that view.
struct Framing {
    // Degrees about the up axis, from the front (+Z for Y up, -Y for Z up, as Blender's front
    // view) towards the right (+X); the default is a three-quarter view from the front right.
    float azimuthDeg = 15.0f;
    // Degrees above the plane normal to the up axis (-90..90). At the defaults a flat mesh is
    // seen at least 35 degrees off its plane, never edge-on.
    float elevationDeg = 20.0f;
    float distance = 0.0f;  // eye to target, world units; 0 = fitted
    float zoom = 1.0f;      // > 0: the view magnified zoom times (perspective: a narrower fov)
    UpAxis upAxis = UpAxis::PosY;
    Projection projection = Projection::Perspective;  // also of an explicit camera
    float orthoHeight = 0.0f;  // orthographic view height, world units; 0 = framed

    bool operator==(const Framing&) const = default;
};

// light with its position and direction in world space: a camera-space light (a headlight) as
// camera places it; a world-space light as it is.
Light lightInWorld(Light light, const Camera& camera);
// The inverse: worldLight (in world space) given back in space, relative to camera.
Light lightInSpace(Light worldLight, LightSpace space, const Camera& camera);

// Throws a Usage error when the camera cannot define a view (eye == target, up parallel to the
// view direction, field of view outside (0, 180), near or far negative, far <= near when both
// are given, non-finite values). A plane of 0 is fitted and passes.
void validateCamera(const Camera& camera);

}  // namespace shadelab
