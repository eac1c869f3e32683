// render(): lights and camera to eye space, each object through the chosen pipeline (tiled or
// reference, which give the same image), then the resolve to 8-bit pixels. The output never
// depends on the thread count.
#include "shadelab/render/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/core/parallel.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/render/reference_pipeline.h"
#include "shadelab/render/tiled_pipeline.h"
#include "shadelab/shading/shaders.h"

namespace shadelab {
namespace {

using detail::DrawParams;
using detail::FrameTarget;

// What the renderer keeps of one object between frames.
struct ObjectState {
    // The shading mesh is valid for this source mesh and these normal settings.
    const TriangleMesh* source = nullptr;
    const void* positionsData = nullptr;
    std::size_t positionCount = 0, triangleCount = 0;
    NormalMethod normals = NormalMethod::Auto;
    float creaseDeg = 0;
    ShadingMesh mesh;
    detail::TiledWorkspace workspace;

    const ShadingMesh& shadingMeshFor(const TriangleMesh& m, const RenderOptions& o) {
        if (source != &m || positionsData != m.positions.data() ||
            positionCount != m.positions.size() || triangleCount != m.triangles.size() ||
            normals != o.normals || creaseDeg != o.creaseDeg) {
            mesh = buildShadingMesh(m, o.normals, o.creaseDeg);
            source = &m;
            positionsData = m.positions.data();
            positionCount = m.positions.size();
            triangleCount = m.triangles.size();
            normals = o.normals;
            creaseDeg = o.creaseDeg;
        }
        return mesh;
    }
};

template <class Shader>
void drawMesh(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
              RasterizerKind rasterizer, FrameTarget& target, ObjectState& state) {
    if (rasterizer == RasterizerKind::Reference)
        detail::drawMeshReference(mesh, draw, shader, target);
    else
        detail::drawMeshTiled(mesh, draw, shader, target, state.workspace);
}

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Light defaultLight(const Camera& camera) {
    // "One white light near the camera": above and to the right of the eye, so that
    // highlights sit off-centre and the shape reads.
    Vec3 forward = normalizeOrZero(camera.target - camera.eye);
    Vec3 right = normalizeOrZero(cross(forward, camera.up));
    Vec3 up = cross(right, forward);
    float distance = length(camera.target - camera.eye);
    Light light;
    light.position = camera.eye + (right + up) * (0.3f * distance);
    return light;
}

void checkLimits(const RenderOptions& o) {
    if (o.width < 1 || o.height < 1 || o.width > kMaxImageSide || o.height > kMaxImageSide)
        throw Error(ErrorKind::Limit, "image size " + std::to_string(o.width) + "x" +
                                          std::to_string(o.height) + " is outside 1.." +
                                          std::to_string(kMaxImageSide) + " per side");
    if (o.ssaa < 1 || o.ssaa > 16)
        throw Error(ErrorKind::Limit, "ssaa " + std::to_string(o.ssaa) + " is outside 1..16");
    long long samples = 1LL * o.width * o.height * o.ssaa * o.ssaa;
    if (samples > kMaxImageSamples)
        throw Error(ErrorKind::Limit, "image size times ssaa squared is " +
                                          std::to_string(samples) + " samples, over the limit of " +
                                          std::to_string(kMaxImageSamples));
}

}  // namespace

std::vector<TriangleMesh> loadSceneMeshes(const Scene& scene) {
    std::vector<TriangleMesh> meshes;
    meshes.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        std::size_t same = 0;
        while (same < i && scene.objects[same].mesh != scene.objects[i].mesh) ++same;
        meshes.push_back(same < i ? meshes[same] : loadMesh(scene.objects[i].mesh));
    }
    return meshes;
}

Camera resolveCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes) {
    if (scene.camera) return *scene.camera;
    // Frame the sphere around the centre of the world-space box that holds every vertex: much
    // tighter than the box's own bounding sphere for round objects.
    Bounds world;
    auto forEachWorldVertex = [&](auto&& visit) {
        for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i)
            for (const Triangle& t : meshes[i].triangles)
                for (std::uint32_t v : t) {
                    Vec3 w =
                        transformPoint(scene.objects[i].worldFromObject, meshes[i].positions[v]);
                    if (isFinite(w)) visit(w);
                }
    };
    forEachWorldVertex([&](Vec3 w) {
        world.min = world.empty ? w : minComponents(world.min, w);
        world.max = world.empty ? w : maxComponents(world.max, w);
        world.empty = false;
    });
    Vec3 center = world.empty ? Vec3{} : world.center();
    float radiusSquared = 0;
    forEachWorldVertex(
        [&](Vec3 w) { radiusSquared = std::max(radiusSquared, dot(w - center, w - center)); });
    float aspect =
        static_cast<float>(scene.options.width) / static_cast<float>(scene.options.height);
    return frameSphere(center, std::sqrt(radiusSquared), scene.fovYDeg, aspect);
}

struct Renderer::State {
    FrameTarget target{0, 0, Vec3{}, 1, WeightMode::Perspective};
    std::vector<ObjectState> objects;
};

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;
void Renderer::forget() { state_ = std::make_unique<State>(); }

Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes, RenderStats* stats) {
    Renderer renderer;
    return renderer.render(scene, meshes, stats);
}

Image Renderer::render(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                       RenderStats* stats) {
    const RenderOptions& options = scene.options;
    checkLimits(options);
    Camera camera = resolveCamera(scene, meshes);
    validateCamera(camera);

    const int ssaa = options.ssaa;
    FrameTarget& target = state_->target;
    target.reset(options.width * ssaa, options.height * ssaa, options.background, options.threads,
                 options.interpolation == Interpolation::Screen ? WeightMode::Screen
                                                                : WeightMode::Perspective);
    state_->objects.resize(scene.objects.size());
    const Mat4 viewFromWorld = camera.viewFromWorld();
    const Mat4 clipFromView =
        camera.clipFromView(static_cast<float>(options.width) / static_cast<float>(options.height));

    LightingSetup lighting;
    lighting.ambient = scene.ambient;
    lighting.specularModel = options.specular;
    lighting.terms = options.terms;
    if (scene.lights.empty())
        lighting.lights.push_back(toEyeSpace(defaultLight(camera), viewFromWorld));
    for (const Light& light : scene.lights)
        lighting.lights.push_back(toEyeSpace(light, viewFromWorld));

    for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        ObjectState& state = state_->objects[i];
        auto start = Clock::now();
        const ShadingMesh& mesh = state.shadingMeshFor(meshes[i], options);
        target.stats.normalsMs += millisecondsSince(start);
        target.stats.trianglesIn += mesh.triangles.size();
        DrawParams draw{viewFromWorld * object.worldFromObject, clipFromView, options.cull,
                        options.interpolation == Interpolation::Screen};
        ShaderInputs inputs{&lighting, &object.material, options.twoSided};
        switch (options.shading) {
            case ShadingMode::Flat:
                drawMesh(mesh, draw, FlatShader{inputs}, options.rasterizer, target, state);
                break;
            case ShadingMode::Gouraud:
                drawMesh(mesh, draw, GouraudShader{inputs}, options.rasterizer, target, state);
                break;
            case ShadingMode::Phong:
                drawMesh(mesh, draw, PhongShader{inputs}, options.rasterizer, target, state);
                break;
        }
    }

    // Resolve: box filter the ssaa x ssaa samples of each pixel in linear light, then encode.
    auto resolveStart = Clock::now();
    Image image(options.width, options.height);
    const float sampleWeight = 1.0f / static_cast<float>(ssaa * ssaa);
    constexpr int kResolveRows = 16;
    parallelFor((options.height + kResolveRows - 1) / kResolveRows, options.threads, [&](int task) {
        int yEnd = std::min(options.height, (task + 1) * kResolveRows);
        for (int y = task * kResolveRows; y < yEnd; ++y) {
            std::uint8_t* out = image.at(0, y);
            for (int x = 0; x < options.width; ++x, out += 3) {
                Vec3 mean;
                if (ssaa == 1) {
                    mean = target.colour[static_cast<std::size_t>(y) * target.width + x];
                } else {
                    Vec3 sum{};
                    for (int sy = 0; sy < ssaa; ++sy)
                        for (int sx = 0; sx < ssaa; ++sx) {
                            Vec3 c =
                                target
                                    .colour[static_cast<std::size_t>(y * ssaa + sy) * target.width +
                                            x * ssaa + sx];
                            sum += Vec3{std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f),
                                        std::clamp(c.z, 0.0f, 1.0f)};
                        }
                    mean = sum * sampleWeight;
                }
                // quantize() clamps, so an unfiltered sample needs no clamp of its own.
                if (options.srgb)
                    for (int c = 0; c < 3; ++c)
                        out[c] = quantize(linearToSrgb(std::clamp(mean[c], 0.0f, 1.0f)));
                else
                    for (int c = 0; c < 3; ++c) out[c] = quantize(mean[c]);
            }
        }
    });
    target.stats.resolveMs = millisecondsSince(resolveStart);
    if (stats) *stats = target.stats;
    return image;
}

}  // namespace shadelab
