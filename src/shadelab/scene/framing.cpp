// Clip planes fitted to the scene and automatic framing (framing.h).
#include "shadelab/scene/framing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shadelab {

namespace {

// Calls visit(world position) for every finite vertex that a triangle uses, each once.
template <class Visit>
void forEachUsedWorldVertex(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                            Visit&& visit) {
    std::vector<bool> used;
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshes.size()); ++i) {
        const TriangleMesh& mesh = meshes[i];
        used.assign(mesh.positions.size(), false);
        for (const Triangle& t : mesh.triangles)
            for (std::uint32_t v : t)
                if (v < used.size()) used[v] = true;
        for (std::size_t v = 0; v < used.size(); ++v) {
            if (!used[v]) continue;
            Vec3 w = transformPoint(scene.objects[i].worldFromObject, mesh.positions[v]);
            if (isFinite(w)) visit(w);
        }
    }
}

struct AxisFrame {
    Vec3 up, front, right;  // right = up x front
};

AxisFrame axisFrame(UpAxis axis) {
    AxisFrame f;
    switch (axis) {
        case UpAxis::PosX:
            f = {{1, 0, 0}, {0, 0, 1}, {}};
            break;
        case UpAxis::NegX:
            f = {{-1, 0, 0}, {0, 0, 1}, {}};
            break;
        case UpAxis::PosY:
            f = {{0, 1, 0}, {0, 0, 1}, {}};
            break;
        case UpAxis::NegY:
            f = {{0, -1, 0}, {0, 0, 1}, {}};
            break;
        // Blender's front view of a Z-up scene: from -Y, with +X to the right.
        case UpAxis::PosZ:
            f = {{0, 0, 1}, {0, -1, 0}, {}};
            break;
        case UpAxis::NegZ:
            f = {{0, 0, -1}, {0, -1, 0}, {}};
            break;
    }
    f.right = cross(f.up, f.front);
    return f;
}

constexpr float kFramingMargin = 1.05f;  // the image is 5% wider than what it must show
constexpr float kFlatSideRatio = 0.01f;  // a box side this short of the longest: flat
constexpr float kMinDegreesOffFlatPlane = 35;

float aspectOf(const RenderOptions& o) {
    return static_cast<float>(o.width) / static_cast<float>(o.height);
}

}  // namespace

Bounds sceneBounds(const Scene& scene, const std::vector<TriangleMesh>& meshes) {
    Bounds world;
    forEachUsedWorldVertex(scene, meshes, [&](Vec3 w) {
        world.min = world.empty ? w : minComponents(world.min, w);
        world.max = world.empty ? w : maxComponents(world.max, w);
        world.empty = false;
    });
    return world;
}

Camera fitClipPlanes(Camera camera, const Bounds& worldBox) {
    const bool fitNear = camera.nearPlane == 0.0f, fitFar = camera.farPlane == 0.0f;
    if (!fitNear && !fitFar) return camera;
    Vec3 forward = normalizeOrZero(camera.target - camera.eye);
    float nearest = 0, farthest = 0;
    bool any = false;
    if (!worldBox.empty && length(forward) > 0.0f) {
        for (int corner = 0; corner < 8; ++corner) {
            Vec3 p{(corner & 1) ? worldBox.max.x : worldBox.min.x,
                   (corner & 2) ? worldBox.max.y : worldBox.min.y,
                   (corner & 4) ? worldBox.max.z : worldBox.min.z};
            float depth = dot(p - camera.eye, forward);
            if (!std::isfinite(depth)) continue;
            nearest = any ? std::min(nearest, depth) : depth;
            farthest = any ? std::max(farthest, depth) : depth;
            any = true;
        }
    }
    float nearPlane = Camera::kUnfittedNear, farPlane = Camera::kUnfittedFar;
    if (any && farthest > 0.0f) {
        // A margin of 1% of the depth span (and of the distance, for a box seen face-on) keeps
        // the nearest and farthest points off the planes whatever the rounding of the matrix.
        float margin = 0.01f * std::max(farthest - nearest, std::abs(farthest));
        farPlane = farthest + margin;
        nearPlane = std::max(nearest - margin, farPlane * kMinNearOverFar);
    }
    if (!fitFar) farPlane = camera.farPlane;
    if (!fitNear) nearPlane = camera.nearPlane;
    // One plane given, the other fitted past it: keep the given one and an ordered pair.
    if (fitFar && !(farPlane > nearPlane)) farPlane = nearPlane * 2.0f;
    if (fitNear && !(nearPlane < farPlane)) nearPlane = farPlane * kMinNearOverFar;
    camera.nearPlane = nearPlane;
    camera.farPlane = farPlane;
    return camera;
}

Vec3 flatPlaneNormal(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                     const Bounds& worldBox) {
    if (worldBox.empty) return {};
    // The face normals, each turned to the side of their running sum: on a plane they all lie
    // along one line. A face more than 60 degrees off the sum so far ends the search early, as
    // it does within a few faces on a closed mesh.
    Vec3 sum{0, 0, 0};
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshes.size()); ++i) {
        const TriangleMesh& mesh = meshes[i];
        const Mat4& worldFromObject = scene.objects[i].worldFromObject;
        for (const Triangle& t : mesh.triangles) {
            if (t[0] >= mesh.positions.size() || t[1] >= mesh.positions.size() ||
                t[2] >= mesh.positions.size())
                continue;
            Vec3 a = transformPoint(worldFromObject, mesh.positions[t[0]]);
            Vec3 b = transformPoint(worldFromObject, mesh.positions[t[1]]);
            Vec3 c = transformPoint(worldFromObject, mesh.positions[t[2]]);
            Vec3 n = normalizeOrZero(cross(b - a, c - a));
            if (!isFinite(n) || !(length(n) > 0.0f)) continue;
            const float sumLength = length(sum);
            if (sumLength > 0.0f) {
                float along = dot(n, sum) / sumLength;
                if (std::abs(along) < 0.5f) return {};
                if (along < 0.0f) n = -n;
            }
            sum = sum + n;
        }
    }
    const Vec3 normal = normalizeOrZero(sum);
    if (!isFinite(normal) || !(length(normal) > 0.0f)) return {};
    const Vec3 center = worldBox.center();
    float lowest = 0, highest = 0;
    forEachUsedWorldVertex(scene, meshes, [&](Vec3 w) {
        float height = dot(w - center, normal);
        lowest = std::min(lowest, height);
        highest = std::max(highest, height);
    });
    const float diagonal = lengthOfAny(worldBox.max - worldBox.min);
    return highest - lowest <= kFlatSideRatio * diagonal ? normal : Vec3{};
}

Vec3 framingDirection(const Framing& framing, const Bounds& worldBox, Vec3 planeNormal) {
    const AxisFrame axes = axisFrame(framing.upAxis);
    float azimuth = radians(framing.azimuthDeg), elevation = radians(framing.elevationDeg);
    Vec3 back = axes.front * (std::cos(elevation) * std::cos(azimuth)) +
                axes.right * (std::cos(elevation) * std::sin(azimuth)) +
                axes.up * std::sin(elevation);
    back = normalizeOrZero(back);
    const Framing defaults;
    if (worldBox.empty || framing.azimuthDeg != defaults.azimuthDeg ||
        framing.elevationDeg != defaults.elevationDeg)
        return back;
    Vec3 normal = planeNormal;
    if (!(length(normal) > 0.0f)) {
        Vec3 sides = worldBox.max - worldBox.min;
        float sideArray[3] = {sides.x, sides.y, sides.z};
        int thinnest = 0;
        for (int k = 1; k < 3; ++k)
            if (sideArray[k] < sideArray[thinnest]) thinnest = k;
        float longest = std::max({sides.x, sides.y, sides.z});
        if (!(longest > 0.0f) || !(sideArray[thinnest] <= kFlatSideRatio * longest)) return back;
        normal = {thinnest == 0 ? 1.0f : 0.0f, thinnest == 1 ? 1.0f : 0.0f,
                  thinnest == 2 ? 1.0f : 0.0f};
    }
    float along = dot(back, normal);
    const float minSine = std::sin(radians(kMinDegreesOffFlatPlane));
    if (std::abs(along) >= minSine) return back;
    // Keep the view's heading within the plane and lift it off the plane to the minimum angle,
    // on the side it was already on.
    Vec3 inPlane = normalizeOrZero(back - normal * along);
    float side = along >= 0.0f ? 1.0f : -1.0f;
    return normalizeOrZero(inPlane * std::cos(radians(kMinDegreesOffFlatPlane)) +
                           normal * (side * minSine));
}

Camera frameScene(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                  const Bounds& worldBox) {
    const Framing& framing = scene.framing;
    const float aspect = aspectOf(scene.options);
    Bounds box = worldBox;
    if (box.empty) {
        box.min = {-1, -1, -1};
        box.max = {1, 1, 1};
        box.empty = false;
    }
    const Vec3 center = box.center();
    // The flat plane matters only at the default view (framingDirection), so it costs a pass
    // over the faces only there.
    const Framing defaults;
    const bool defaultView =
        framing.azimuthDeg == defaults.azimuthDeg && framing.elevationDeg == defaults.elevationDeg;
    const Vec3 back = framingDirection(
        framing, worldBox, defaultView ? flatPlaneNormal(scene, meshes, worldBox) : Vec3{});
    const AxisFrame axes = axisFrame(framing.upAxis);
    Vec3 up = axes.up;
    if (std::abs(dot(back, up)) > 0.999f) {
        // Straight above or below: the top of the image points away from the front.
        float azimuth = radians(framing.azimuthDeg);
        Vec3 heading = axes.front * std::cos(azimuth) + axes.right * std::sin(azimuth);
        up = heading * (dot(back, axes.up) > 0.0f ? -1.0f : 1.0f);
    }
    const Vec3 forward = -back;
    const Vec3 right = normalizeOrZero(cross(forward, up));
    const Vec3 screenUp = cross(right, forward);

    // In the view's frame about the centre: x right, y up, z towards the eye. A point fits a
    // perspective view from distance d when |x| <= (d - z) tan(halfFovX), and likewise for y.
    const float tanY = std::tan(radians(scene.fovYDeg) * 0.5f), tanX = tanY * aspect;
    float distance = 0, zMax = -1e30f;
    float xMin = 1e30f, xMax = -1e30f, yMin = 1e30f, yMax = -1e30f;
    auto fit = [&](Vec3 w) {
        Vec3 q = w - center;
        float x = dot(q, right), y = dot(q, screenUp), z = dot(q, back);
        distance = std::max({distance, z + kFramingMargin * std::abs(x) / tanX,
                             z + kFramingMargin * std::abs(y) / tanY});
        zMax = std::max(zMax, z);
        xMin = std::min(xMin, x);
        xMax = std::max(xMax, x);
        yMin = std::min(yMin, y);
        yMax = std::max(yMax, y);
    };
    if (worldBox.empty) {
        for (int corner = 0; corner < 8; ++corner)
            fit({(corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f,
                 (corner & 4) ? 1.0f : -1.0f});
    } else {
        forEachUsedWorldVertex(scene, meshes, fit);
    }
    // A mesh of one point (or of zero size) still gets a usable view.
    const float size = std::max(lengthOfAny(box.max - box.min), 1e-6f);
    distance = std::max(distance, zMax + 0.5f * size);

    Camera camera;
    camera.fovYDeg = scene.fovYDeg;
    camera.up = up;
    camera.projection = framing.projection;
    camera.target = center;
    if (framing.projection == Projection::Orthographic) {
        // Centred on the projected extent, which need not be symmetric about the box centre.
        camera.target = center + right * (0.5f * (xMin + xMax)) + screenUp * (0.5f * (yMin + yMax));
        float height = kFramingMargin * std::max(yMax - yMin, (xMax - xMin) / aspect);
        if (!(height > 0.0f)) height = size;
        camera.orthoHeight =
            framing.orthoHeight > 0.0f ? framing.orthoHeight : height / framing.zoom;
        if (framing.distance > 0.0f) distance = framing.distance;
    } else {
        if (framing.distance > 0.0f) distance = framing.distance;
        // Magnified by narrowing the field of view rather than by moving closer, so that a
        // zoomed view keeps its perspective and never puts the eye inside the mesh.
        camera.fovYDeg = degrees(2.0f * std::atan(tanY / framing.zoom));
    }
    camera.eye = camera.target + back * distance;
    return camera;
}

bool placesAutomaticCameraOnly(std::string_view key) {
    return key == "azimuth" || key == "elevation" || key == "distance" || key == "zoom" ||
           key == "up_axis";
}

Camera resolveSceneCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes) {
    Bounds box = sceneBounds(scene, meshes);
    if (scene.camera) return fitClipPlanes(*scene.camera, box);
    return fitClipPlanes(frameScene(scene, meshes, box), box);
}

bool FramingCache::Key::operator==(const Key& o) const {
    return positions == o.positions && positionCount == o.positionCount &&
           triangles == o.triangles && triangleCount == o.triangleCount &&
           std::memcmp(&worldFromObject, &o.worldFromObject, sizeof(Mat4)) == 0;
}

Camera FramingCache::cameraFor(const Scene& scene, const std::vector<TriangleMesh>& meshes) {
    std::vector<Key> now;
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshes.size()); ++i)
        now.push_back({meshes[i].positions.data(), meshes[i].positions.size(),
                       meshes[i].triangles.data(), meshes[i].triangles.size(),
                       scene.objects[i].worldFromObject});
    if (!valid_ || now != keys_) {
        box_ = sceneBounds(scene, meshes);
        keys_ = std::move(now);
        valid_ = true;
        framedValid_ = false;
    }
    if (scene.camera) return fitClipPlanes(*scene.camera, box_);
    const float aspect = aspectOf(scene.options);
    if (!framedValid_ || !(framing_ == scene.framing) || fovYDeg_ != scene.fovYDeg ||
        aspect_ != aspect) {
        framed_ = frameScene(scene, meshes, box_);
        framing_ = scene.framing;
        fovYDeg_ = scene.fovYDeg;
        aspect_ = aspect;
        framedValid_ = true;
    }
    return fitClipPlanes(framed_, box_);
}

}  // namespace shadelab
