// The scenes of shadelab_compare (llvmpipe_scenes.h): cameras, lights and materials, and the
// sphere's distance for its coverage of the frame.
#include "llvmpipe_scenes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/primitives.h"
#include "shadelab/render/renderer.h"

namespace shadelab {
namespace {

// 2 * slices * (stacks - 1) = 998,000 triangles: the "about 1M".
constexpr int kSphereStacks = 500;
constexpr int kSphereSlices = 1000;
constexpr float kSphereCoverage = 0.5f;  // of the frame's pixels

Light pointLight(Vec3 position, Vec3 colour, Vec3 attenuation = {1, 0, 0}) {
    Light light;
    light.kind = LightKind::Point;
    light.position = position;
    light.diffuse = colour;
    light.specular = colour;
    light.attenuation = attenuation;
    return light;
}

Scene baseScene(const BenchSceneSettings& o, ShadingMode shading) {
    Scene scene;
    scene.options.width = o.width;
    scene.options.height = o.height;
    scene.options.shading = shading;
    scene.options.cull = CullMode::Back;  // the issue's --cull back
    // With back faces culled, two-sided lighting cannot show in the image; off, so that neither
    // renderer lights the back sides it never draws (the GLSL vertex stage would shade twice).
    scene.options.twoSided = false;
    scene.options.threads = o.threads;
    scene.options.background = {0, 0, 0};
    return scene;
}

// Pixels of a disc of radius r centred in a width x height frame that lie inside the frame.
double discPixelsInFrame(double r, double width, double height) {
    constexpr int kSteps = 4096;
    double halfWidth = width / 2, halfHeight = std::min(height / 2, r), sum = 0;
    double dy = 2 * halfHeight / kSteps;
    for (int i = 0; i < kSteps; ++i) {
        double y = -halfHeight + (i + 0.5) * dy;
        sum += 2 * std::min(halfWidth, std::sqrt(std::max(0.0, r * r - y * y))) * dy;
    }
    return sum;
}

// Distance from the centre of the unit sphere at which its silhouette, seen straight on with
// vertical field of view fovYDeg, covers `fraction` of the frame (clipped by the frame's edges).
// The silhouette of a centred sphere is a disc of radius tan(a) / tan(fov/2) half-heights, with
// sin(a) = 1 / distance.
float sphereDistanceForCoverage(float fraction, int width, int height, float fovYDeg) {
    double target = static_cast<double>(fraction) * width * height;
    double low = 0, high = std::hypot(width, height) / 2;
    for (int i = 0; i < 60; ++i) {
        double mid = (low + high) / 2;
        (discPixelsInFrame(mid, width, height) < target ? low : high) = mid;
    }
    double radiusNdc = low / (height / 2.0);
    double t = radiusNdc * std::tan(static_cast<double>(radians(fovYDeg)) / 2);
    return static_cast<float>(std::sqrt(1 + t * t) / t);
}

BenchScene sphereScene(const BenchSceneSettings& o, ShadingMode shading, const std::string& name,
                       double target) {
    BenchScene b;
    b.name = name;
    b.scene = baseScene(o, shading);
    SceneObject sphere;
    sphere.mesh = "sphere:" + std::to_string(kSphereStacks) + ":" + std::to_string(kSphereSlices);
    sphere.material.color = {0.8f, 0.55f, 0.35f};
    b.scene.objects.push_back(sphere);
    Camera camera;
    camera.fovYDeg = 45.0f;
    float distance = sphereDistanceForCoverage(kSphereCoverage, o.width, o.height, camera.fovYDeg);
    camera.eye = {0, 0, distance};
    camera.target = {0, 0, 0};
    camera.nearPlane = std::max(0.05f, distance - 1.2f);
    camera.farPlane = distance + 1.2f;
    b.scene.camera = camera;
    b.scene.lights = {
        pointLight({4, 4, 6}, {0.6f, 0.6f, 0.6f}), pointLight({-5, 2, 4}, {0.15f, 0.25f, 0.5f}),
        pointLight({0, -5, 3}, {0.4f, 0.25f, 0.15f}), pointLight({2, 0, 5}, {0.2f, 0.2f, 0.2f})};
    b.meshes = {makeSphere(kSphereStacks, kSphereSlices)};
    b.targetRatio = target;
    b.description = sphere.mesh + " (" + std::to_string(b.meshes[0].triangles.size()) +
                    " triangles), 4 point lights";
    return b;
}

// The plane primitive scaled a little past the frame: every pixel is shaded once.
BenchScene quadScene(const BenchSceneSettings& o) {
    BenchScene b;
    b.name = "quad-phong";
    b.scene = baseScene(o, ShadingMode::Phong);
    float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
    SceneObject plane;
    plane.mesh = "plane";
    plane.worldFromObject = scaling({aspect * 1.05f, 1.05f, 1.0f});
    plane.material.color = {0.7f, 0.75f, 0.8f};
    b.scene.objects.push_back(plane);
    Camera camera;
    camera.fovYDeg = 90.0f;  // at distance 1 the frame spans y in [-1, 1], x in [-aspect, aspect]
    camera.eye = {0, 0, 1};
    camera.target = {0, 0, 0};
    camera.nearPlane = 0.1f;
    camera.farPlane = 10.0f;
    b.scene.camera = camera;
    Vec3 attenuation{1, 0.3f, 0.3f};
    b.scene.lights = {pointLight({-0.5f * aspect, 0.5f, 0.4f}, {0.6f, 0.3f, 0.2f}, attenuation),
                      pointLight({0.5f * aspect, 0.5f, 0.4f}, {0.2f, 0.5f, 0.3f}, attenuation),
                      pointLight({-0.5f * aspect, -0.5f, 0.4f}, {0.2f, 0.3f, 0.6f}, attenuation),
                      pointLight({0.5f * aspect, -0.5f, 0.4f}, {0.5f, 0.5f, 0.5f}, attenuation)};
    b.meshes = {makePlane(1)};
    b.targetRatio = 5;
    b.description = "plane (2 triangles) filling the frame, 4 point lights";
    return b;
}

// The bunny framed automatically, one white light above and to the right of the camera.
std::optional<BenchScene> bunnyScene(const BenchSceneSettings& o, ShadingMode shading,
                                     const std::string& name) {
    if (!std::filesystem::exists(o.bunnyPath)) return std::nullopt;
    BenchScene b;
    b.name = name;
    b.scene = baseScene(o, shading);
    SceneObject bunny;
    bunny.mesh = o.bunnyPath;
    bunny.material.color = {0.85f, 0.85f, 0.8f};
    b.scene.objects.push_back(bunny);
    b.meshes = {loadMesh(o.bunnyPath)};
    Camera camera = resolveCamera(b.scene, b.meshes);
    b.scene.camera = camera;
    float distance = length(camera.eye - camera.target);
    b.scene.lights = {pointLight(camera.eye + Vec3{0.3f, 0.5f, 0.0f} * distance, {1, 1, 1})};
    b.targetRatio = 10;
    b.description = "Stanford bunny (" + std::to_string(b.meshes[0].triangles.size()) +
                    " triangles), 1 point light";
    return b;
}

}  // namespace

std::optional<BenchScene> makeBenchScene(const BenchSceneSettings& o, const std::string& name) {
    if (name == "sphere-phong") return sphereScene(o, ShadingMode::Phong, name, 10);
    if (name == "sphere-gouraud") return sphereScene(o, ShadingMode::Gouraud, name, 5);
    if (name == "sphere-flat") return sphereScene(o, ShadingMode::Flat, name, 5);
    if (name == "quad-phong") return quadScene(o);
    if (name == "bunny-phong") return bunnyScene(o, ShadingMode::Phong, name);
    if (name == "bunny-gouraud") return bunnyScene(o, ShadingMode::Gouraud, name);
    if (name == "bunny-flat") return bunnyScene(o, ShadingMode::Flat, name);
    return std::nullopt;
}

}  // namespace shadelab
