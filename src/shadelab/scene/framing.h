// What the renderer does with a scene's camera before drawing: near and far planes that were
// not given are fitted to the objects' world-space box as seen from the camera, and a scene
// without a camera gets one framed on its objects.
#pragma once

#include <string_view>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/camera.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// The world-space box of every vertex that a triangle uses, over all objects (meshes[i] is the
// mesh of scene.objects[i]); non-finite positions are skipped. Empty when nothing is drawn.
Bounds sceneBounds(const Scene& scene, const std::vector<TriangleMesh>& meshes);

// camera with each clip plane that is 0 ("fitted") set from the depths of worldBox's eight
// corners along the view direction: far just past the farthest corner, near just short of the
// nearest one (as large as possible, for depth precision, without cutting the box). When the
// box reaches behind or almost to the eye, near is far * kMinNearOverFar. Given planes are kept
// exactly; an empty box leaves the former fixed range (Camera::kUnfittedNear, kUnfittedFar).
Camera fitClipPlanes(Camera camera, const Bounds& worldBox);

constexpr float kMinNearOverFar = 1.0f / 4096.0f;

// The automatic camera of scene (framing in scene.h): it looks at the centre of worldBox from
// scene.framing's azimuth and elevation about its up axis, at the distance (perspective) or with
// the view height (orthographic) where every vertex fits the image with a 5% margin. Its clip
// planes are left to fitClipPlanes. An empty scene is framed as the cube [-1, 1]^3.
Camera frameScene(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                  const Bounds& worldBox);

// The direction from the target to the eye for the framing's azimuth and elevation, turned at
// least 35 degrees off the plane of a flat scene when both are at their defaults. The plane is
// planeNormal when it is not zero (flatPlaneNormal), else that of a flat box (one side under 1%
// of the longest).
Vec3 framingDirection(const Framing& framing, const Bounds& worldBox, Vec3 planeNormal = {});

// The unit normal of the plane that holds every vertex of the scene to within 1% of worldBox's
// diagonal, in any orientation (a tilted sheet, a single triangle); zero when there is none.
Vec3 flatPlaneNormal(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                     const Bounds& worldBox);

// Whether the [camera] key only places the automatic camera (azimuth, elevation, distance,
// zoom, up_axis): with an explicit eye or target it would mean nothing, so it is refused.
bool placesAutomaticCameraOnly(std::string_view key);

// The camera a frame is drawn with: the scene's, or one framed on the objects when it has none,
// with its fitted clip planes set. Throws nothing; validateCamera checks the result.
Camera resolveSceneCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes);

// resolveSceneCamera for frame after frame: what it measures over every vertex (a serial pass)
// is kept while the objects stay the same. Meshes are recognised by address and size, as the
// renderer's shading meshes are.
class FramingCache {
public:
    Camera cameraFor(const Scene& scene, const std::vector<TriangleMesh>& meshes);

private:
    struct Key {
        const void* positions;
        std::size_t positionCount;
        const void* triangles;
        std::size_t triangleCount;
        Mat4 worldFromObject;
        bool operator==(const Key& o) const;
    };
    std::vector<Key> keys_;
    bool valid_ = false;
    Bounds box_;
    // The automatic camera, for these framing inputs.
    bool framedValid_ = false;
    Framing framing_;
    float fovYDeg_ = 0, aspect_ = 0;
    Camera framed_;
};

}  // namespace shadelab
