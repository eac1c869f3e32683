// The reference pipeline: vertex stage -> clip -> set up -> rasterize -> shade -> resolve.
// Work is split so that the output never depends on the thread count: vertices and triangle
// setup are split into independent ranges whose results keep submission order, and the
// rasterizer splits the image into row bands, each band drawing every triangle in order.
#include "shadelab/render/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/core/parallel.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/raster/clipper.h"
#include "shadelab/raster/rasterizer.h"
#include "shadelab/shading/shaders.h"

namespace shadelab {
namespace {

// Triangles set up between two rasterization passes: bounds the memory of a frame.
constexpr std::size_t kTriangleBatch = 1 << 15;
// Rows per rasterization task.
constexpr int kBandRows = 16;
// Extra pixels on each side of the viewport inside which no geometric clipping happens.
constexpr float kGuardBandPixels = 8192.0f;

struct DrawTriangle {
    TriangleSetup setup;
    float varyings[3][kMaxVaryings];
    Vec3 faceColour;
    bool backFace;
};

// The sample buffers of a frame (ssaa times the image size in each direction).
struct FrameTarget {
    int width, height;
    std::vector<Vec3> colour;
    DepthBuffer depth;
    int threads;
    WeightMode weights;
    RenderStats stats;

    FrameTarget(int w, int h, Vec3 background, int threadCount, WeightMode mode)
        : width(w),
          height(h),
          colour(static_cast<std::size_t>(w) * h, background),
          depth(w, h),
          threads(threadCount),
          weights(mode) {}
};

RasterVertex project(const Vec4& clip, int width, int height) {
    float invW = 1.0f / clip.w;
    return {(clip.x * invW + 1.0f) * 0.5f * static_cast<float>(width),
            (1.0f - clip.y * invW) * 0.5f * static_cast<float>(height), clip.z * invW * 0.5f + 0.5f,
            invW};
}

bool isFinite(const Vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// Per-range counters, summed in range order after a parallel pass.
struct SetupCounters {
    std::uint64_t culled = 0, clipped = 0, skipped = 0, outside = 0;
};

template <class Shader>
void drawMesh(const ShadingMesh& mesh, const Mat4& viewFromObject, const Mat4& clipFromView,
              const Shader& shader, CullMode cull, bool screenSpaceVaryings, FrameTarget& target) {
    constexpr int K = Shader::kVaryingCount;
    const std::size_t vertexCount = mesh.positions.size();
    const Mat4 normalFromObject = normalMatrix(viewFromObject);

    // Vertex stage.
    std::vector<Vec3> positionsView(vertexCount);
    std::vector<Vec4> positionsClip(vertexCount);
    std::vector<float> varyings(vertexCount * K);
    constexpr std::size_t kVertexRange = 4096;
    int vertexTasks = static_cast<int>((vertexCount + kVertexRange - 1) / kVertexRange);
    parallelFor(vertexTasks, target.threads, [&](int task) {
        std::size_t end = std::min(vertexCount, (task + 1) * kVertexRange);
        for (std::size_t i = task * kVertexRange; i < end; ++i) {
            Vec3 p = transformPoint(viewFromObject, mesh.positions[i]);
            Vec3 n = normalizeOrZero(transformDirection(normalFromObject, mesh.normals[i]));
            positionsView[i] = p;
            positionsClip[i] = clipFromView * Vec4(p, 1.0f);
            shader.vertex(p, n, varyings.data() + i * K);
        }
    });

    const ClipPlanes planes =
        makeClipPlanes(1.0f + 2.0f * kGuardBandPixels / static_cast<float>(target.width),
                       1.0f + 2.0f * kGuardBandPixels / static_cast<float>(target.height));
    const PixelRect viewport{0, 0, target.width, target.height};

    auto setupRange = [&](std::size_t begin, std::size_t end, std::vector<DrawTriangle>& out,
                          SetupCounters& counters) {
        for (std::size_t f = begin; f < end; ++f) {
            const Triangle& tri = mesh.triangles[f];
            ClipVertex in[3];
            bool finite = true;
            for (int k = 0; k < 3; ++k) {
                in[k].position = positionsClip[tri[k]];
                finite = finite && isFinite(in[k].position);
                for (int v = 0; v < K; ++v) in[k].varyings[v] = varyings[tri[k] * K + v];
            }
            if (!finite) {
                ++counters.skipped;
                continue;
            }
            ClipVertex polygon[kMaxClippedVertices];
            ClipResult clip = clipTriangle(in, K, planes, screenSpaceVaryings, polygon);
            if (clip.clipped) ++counters.clipped;
            if (clip.vertexCount == 0) {
                ++counters.outside;
                continue;
            }
            bool drewAny = false, culledAny = false, haveFaceColour = false;
            Vec3 faceColour{};
            for (int i = 1; i + 1 < clip.vertexCount; ++i) {
                const ClipVertex* fan[3] = {&polygon[0], &polygon[i], &polygon[i + 1]};
                RasterVertex rv[3];
                for (int k = 0; k < 3; ++k)
                    rv[k] = project(fan[k]->position, target.width, target.height);
                DrawTriangle d;
                if (!setupTriangle(rv, viewport, d.setup)) continue;
                d.backFace = !d.setup.frontFacing;
                if ((cull == CullMode::Back && d.backFace) ||
                    (cull == CullMode::Front && !d.backFace)) {
                    culledAny = true;
                    continue;
                }
                if (!haveFaceColour) {
                    // Clipping keeps orientation, so every piece of the polygon shares it.
                    Vec3 a = positionsView[tri[0]], b = positionsView[tri[1]],
                         c = positionsView[tri[2]];
                    Vec3 faceNormal =
                        normalizeOrZero(transformDirection(normalFromObject, mesh.faceNormals[f]));
                    faceColour = shader.face((a + b + c) / 3.0f, faceNormal, d.backFace);
                    haveFaceColour = true;
                }
                d.faceColour = faceColour;
                for (int k = 0; k < 3; ++k)
                    for (int v = 0; v < K; ++v) d.varyings[k][v] = fan[k]->varyings[v];
                out.push_back(d);
                drewAny = true;
            }
            if (!drewAny && culledAny) ++counters.culled;
        }
    };

    const std::size_t triangleCount = mesh.triangles.size();
    constexpr std::size_t kSetupRange = 2048;
    const int bandCount = (target.height + kBandRows - 1) / kBandRows;
    for (std::size_t batchBegin = 0; batchBegin < triangleCount; batchBegin += kTriangleBatch) {
        std::size_t batchEnd = std::min(triangleCount, batchBegin + kTriangleBatch);
        int ranges = static_cast<int>((batchEnd - batchBegin + kSetupRange - 1) / kSetupRange);
        std::vector<std::vector<DrawTriangle>> drawn(ranges);
        std::vector<SetupCounters> counters(ranges);
        parallelFor(ranges, target.threads, [&](int r) {
            std::size_t begin = batchBegin + r * kSetupRange;
            drawn[r].reserve(kSetupRange);
            setupRange(begin, std::min(batchEnd, begin + kSetupRange), drawn[r], counters[r]);
        });
        for (const SetupCounters& c : counters) {
            target.stats.trianglesCulled += c.culled;
            target.stats.trianglesClipped += c.clipped;
            target.stats.trianglesSkipped += c.skipped;
            target.stats.trianglesOutside += c.outside;
        }

        std::vector<std::uint64_t> shadedPerBand(bandCount, 0);
        parallelFor(bandCount, target.threads, [&](int band) {
            PixelRect rows{0, band * kBandRows, target.width,
                           std::min(target.height, (band + 1) * kBandRows)};
            std::uint64_t shaded = 0;
            for (const std::vector<DrawTriangle>& range : drawn)
                for (const DrawTriangle& d : range) {
                    if (d.setup.bounds.y1 <= rows.y0 || d.setup.bounds.y0 >= rows.y1) continue;
                    shaded += rasterizeTriangle(
                        d.setup, rows, target.depth, target.weights,
                        [&](int x, int y, const float w[3]) {
                            float interpolated[K > 0 ? K : 1];
                            for (int v = 0; v < K; ++v)
                                interpolated[v] = w[0] * d.varyings[0][v] +
                                                  w[1] * d.varyings[1][v] + w[2] * d.varyings[2][v];
                            target.colour[static_cast<std::size_t>(y) * target.width + x] =
                                shader.pixel(interpolated, d.faceColour, d.backFace);
                        });
                }
            shadedPerBand[band] = shaded;
        });
        for (std::uint64_t s : shadedPerBand) target.stats.pixelsShaded += s;
    }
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

Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes, RenderStats* stats) {
    const RenderOptions& options = scene.options;
    checkLimits(options);
    Camera camera = resolveCamera(scene, meshes);
    validateCamera(camera);

    const int ssaa = options.ssaa;
    FrameTarget target(options.width * ssaa, options.height * ssaa, options.background,
                       options.threads,
                       options.interpolation == Interpolation::Screen ? WeightMode::Screen
                                                                      : WeightMode::Perspective);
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

    const bool screen = options.interpolation == Interpolation::Screen;
    for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        ShadingMesh mesh = buildShadingMesh(meshes[i], options.normals, options.creaseDeg);
        target.stats.trianglesIn += mesh.triangles.size();
        Mat4 viewFromObject = viewFromWorld * object.worldFromObject;
        ShaderInputs inputs{&lighting, &object.material, options.twoSided};
        switch (options.shading) {
            case ShadingMode::Flat:
                drawMesh(mesh, viewFromObject, clipFromView, FlatShader{inputs}, options.cull,
                         screen, target);
                break;
            case ShadingMode::Gouraud:
                drawMesh(mesh, viewFromObject, clipFromView, GouraudShader{inputs}, options.cull,
                         screen, target);
                break;
            case ShadingMode::Phong:
                drawMesh(mesh, viewFromObject, clipFromView, PhongShader{inputs}, options.cull,
                         screen, target);
                break;
        }
    }

    // Resolve: box filter the ssaa x ssaa samples of each pixel in linear light, then encode.
    Image image(options.width, options.height);
    const float sampleWeight = 1.0f / static_cast<float>(ssaa * ssaa);
    parallelFor(options.height, options.threads, [&](int y) {
        for (int x = 0; x < options.width; ++x) {
            Vec3 sum{};
            for (int sy = 0; sy < ssaa; ++sy)
                for (int sx = 0; sx < ssaa; ++sx) {
                    Vec3 c = target.colour[static_cast<std::size_t>(y * ssaa + sy) * target.width +
                                           x * ssaa + sx];
                    sum += Vec3{std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f),
                                std::clamp(c.z, 0.0f, 1.0f)};
                }
            Vec3 mean = ssaa == 1 ? sum : sum * sampleWeight;
            std::uint8_t* out = image.at(x, y);
            for (int c = 0; c < 3; ++c)
                out[c] = quantize(options.srgb ? linearToSrgb(mean[c]) : mean[c]);
        }
    });
    if (stats) *stats = target.stats;
    return image;
}

}  // namespace shadelab
