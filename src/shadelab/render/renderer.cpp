// render(): lights and camera to eye space, each object through the chosen pipeline (tiled or
// reference, which give the same image), then the resolve to 8-bit pixels. The output never
// depends on the thread count.
#include "shadelab/render/renderer.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/core/parallel.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/primitives.h"
#include "shadelab/render/alpha_resolve.h"
#include "shadelab/render/material_groups.h"
#include "shadelab/render/reference_pipeline.h"
#include "shadelab/render/sample_data.h"
#include "shadelab/render/tiled/back_end.h"
#include "shadelab/render/tiled/front_end.h"
#include "shadelab/render/vertex_colours.h"
#include "shadelab/scene/crease_default.h"
#include "shadelab/scene/framing.h"
#include "shadelab/shading/coloured_shaders.h"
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
    // The file's materials: the shading mesh split by material (valid while groupsBuilt), each
    // group with its own workspace.
    bool groupsBuilt = false, groupsColoured = false;
    std::vector<MaterialGroup> groups;
    std::vector<detail::TiledWorkspace> groupWorkspaces;
    // In a frame with colours: the shading mesh with the file's colours, or with one colour
    // (an object without them, or whose colour is set), valid while colouredBuilt.
    bool colouredBuilt = false, colouredFromFile = false;
    Vec3 colouredWith;
    ColouredShadingMesh coloured;

    const ColouredShadingMesh& colouredFor(const TriangleMesh& m, bool fromFile, Vec3 colour) {
        if (!colouredBuilt || colouredFromFile != fromFile ||
            (!fromFile && !(colouredWith == colour))) {
            coloured = fromFile ? withFileColours(mesh, m) : withOneColour(mesh, colour);
            colouredBuilt = true;
            colouredFromFile = fromFile;
            colouredWith = colour;
            groupsBuilt = false;
        }
        return coloured;
    }

    // withColours: split the coloured mesh (colouredFor first).
    const std::vector<MaterialGroup>& groupsFor(const TriangleMesh& m, bool withColours) {
        if (!groupsBuilt || groupsColoured != withColours) {
            groups = withColours ? splitByMaterial(coloured, m) : splitByMaterial(mesh, m);
            groupWorkspaces.resize(groups.size());
            groupsBuilt = true;
            groupsColoured = withColours;
        }
        return groups;
    }

    const ShadingMesh& shadingMeshFor(const TriangleMesh& m, const RenderOptions& o,
                                      float objectCrease) {
        if (source != &m || positionsData != m.positions.data() ||
            positionCount != m.positions.size() || triangleCount != m.triangles.size() ||
            normals != o.normals || creaseDeg != objectCrease) {
            mesh = buildShadingMesh(m, o.normals, objectCrease);
            source = &m;
            positionsData = m.positions.data();
            positionCount = m.positions.size();
            triangleCount = m.triangles.size();
            normals = o.normals;
            creaseDeg = objectCrease;
            groupsBuilt = false;
            colouredBuilt = false;
        }
        return mesh;
    }
};

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// What every object's draw shares.
struct FrameSetup {
    Mat4 viewFromWorld, clipFromView;
    const LightingSetup* lighting;
    Image* image;  // the tiled pipeline encodes into it directly when there is no SSAA
};

// Whether object is drawn with its mesh file's colours: they are on, usable, and the object's
// colour was not set (the command line's --color wins over the file's).
bool usesFileColours(const SceneObject& object, const TriangleMesh& mesh,
                     const RenderOptions& options) {
    return options.fileColors && !(object.material.given & Material::kGivenColor) &&
           hasUsableColours(mesh);
}

// Draws every object with one shader type: the reference pipeline object by object; the tiled
// pipeline with each object's front end first, then one back end for the whole frame.
template <class Shader>
void drawObjects(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                 const FrameSetup& frame, FrameTarget& target, std::vector<ObjectState>& objects) {
    const RenderOptions& options = scene.options;
    const std::size_t count = std::min(scene.objects.size(), meshes.size());
    // One draw per object, or per material group of an object whose file has materials.
    // A frame with the files' colours draws every object with colours (kColoured).
    constexpr bool kColoured = std::is_base_of_v<ColouredInputs, Shader>;
    struct Draw {
        const ShadingMesh* mesh;
        Material material;
        detail::TiledWorkspace* workspace;
        const SceneObject* object;
        const Vec3* vertexColours = nullptr;
        const Vec3* faceColours = nullptr;
    };
    std::vector<Draw> draws;
    draws.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const SceneObject& object = scene.objects[i];
        ObjectState& state = objects[i];
        auto start = Clock::now();
        const ShadingMesh* mesh =
            &state.shadingMeshFor(meshes[i], options, objectCreaseDeg(object, options));
        const ColouredShadingMesh* coloured = nullptr;
        if constexpr (kColoured) {
            coloured = &state.colouredFor(meshes[i], usesFileColours(object, meshes[i], options),
                                          object.material.color);
            mesh = &coloured->mesh;
        }
        if (options.fileColors && hasUsableMaterials(meshes[i])) {
            const std::vector<MaterialGroup>& groups = state.groupsFor(meshes[i], kColoured);
            for (std::size_t g = 0; g < groups.size(); ++g) {
                const std::uint32_t id = groups[g].materialId;
                const MeshMaterial* file =
                    id == TriangleMesh::kNoMaterial ? nullptr : &meshes[i].materials[id];
                draws.push_back({&groups[g].mesh, withFileMaterial(object.material, file),
                                 &state.groupWorkspaces[g], &object, groups[g].vertexColours.data(),
                                 groups[g].faceColours.data()});
            }
        } else {
            draws.push_back({mesh, object.material, &state.workspace, &object,
                             coloured ? coloured->vertexColours.data() : nullptr,
                             coloured ? coloured->faceColours.data() : nullptr});
        }
        target.stats.normalsMs += millisecondsSince(start);
    }
    std::vector<Shader> shaders;
    std::vector<PreparedLighting> lightings;          // one per draw: the lights with its material
    std::vector<ColouredLighting> colouredLightings;  // the same for a frame with colours
    // Reserved for every draw: the tiled draws keep pointers to these.
    shaders.reserve(draws.size());
    lightings.reserve(draws.size());
    if constexpr (kColoured) colouredLightings.reserve(draws.size());
    std::vector<detail::TiledDraw<Shader>> tiled;
    for (const Draw& d : draws) {
        const ShadingMesh& mesh = *d.mesh;
        target.stats.trianglesIn += mesh.triangles.size();
        DrawParams draw{frame.viewFromWorld * d.object->worldFromObject, frame.clipFromView,
                        options.cull, options.interpolation == Interpolation::Screen};
        if constexpr (kColoured) {
            colouredLightings.push_back(prepareColouredLighting(*frame.lighting, d.material));
            Shader shader;
            shader.lighting = &colouredLightings.back().white;
            shader.twoSided = options.twoSided;
            shader.coloured = &colouredLightings.back();
            shader.vertexColours = d.vertexColours;
            shader.faceColours = d.faceColours;
            shaders.push_back(shader);
        } else {
            lightings.push_back(prepareLighting(*frame.lighting, d.material));
            shaders.push_back(Shader{ShaderInputs{&lightings.back(), options.twoSided}});
        }
        if (options.rasterizer == RasterizerKind::Reference) {
            detail::drawMeshReference(mesh, draw, shaders.back(), target);
        } else {
            detail::prepareMeshTiled(mesh, draw, shaders.back(), target, *d.workspace);
            tiled.push_back({&shaders.back(), d.workspace});
        }
    }
    if (options.rasterizer == RasterizerKind::Tiled)
        detail::drawTiles(tiled, target,
                          detail::TileOutput{frame.image, options.srgb, options.background});
}

// The files' colours: the same three methods with O_d per vertex (coloured_shaders.h).
void drawColouredObjects(ShadingMode mode, const Scene& scene,
                         const std::vector<TriangleMesh>& meshes, const FrameSetup& frame,
                         FrameTarget& target, std::vector<ObjectState>& objects) {
    switch (mode) {
        case ShadingMode::Flat:
            return drawObjects<ColouredFlatShader>(scene, meshes, frame, target, objects);
        case ShadingMode::Gouraud:
            return drawObjects<ColouredGouraudShader>(scene, meshes, frame, target, objects);
        case ShadingMode::Phong:
            break;
    }
    drawObjects<ColouredPhongShader>(scene, meshes, frame, target, objects);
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

namespace {

// A mesh named by a scene file that cannot be read is reported with the scene file's line
// before the mesh reader's own message (which names the mesh file and its line).
TriangleMesh loadObjectMesh(const SceneObject& object) {
    try {
        return loadMesh(object.mesh);
    } catch (const Error& error) {
        if (object.meshSource.empty() || error.kind() != ErrorKind::Input) throw;
        throw Error(ErrorKind::Input, object.meshSource + ": mesh: " + error.what());
    }
}

}  // namespace

std::string sceneMeshKey(const Scene& scene) {
    std::string key;
    for (const SceneObject& object : scene.objects) {
        key += object.mesh;
        key += '\0';
        key += object.meshSource;
        struct stat info {};
        if (!isPrimitiveSpec(object.mesh) && ::stat(object.mesh.c_str(), &info) == 0)
            key += std::to_string(info.st_size) + ":" + std::to_string(info.st_mtim.tv_sec) + "." +
                   std::to_string(info.st_mtim.tv_nsec);
        key += '\n';
    }
    return key;
}

std::vector<TriangleMesh> loadSceneMeshes(const Scene& scene) {
    std::vector<TriangleMesh> meshes;
    meshes.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        std::size_t same = 0;
        while (same < i && scene.objects[same].mesh != scene.objects[i].mesh) ++same;
        meshes.push_back(same < i ? meshes[same] : loadObjectMesh(scene.objects[i]));
    }
    return meshes;
}

Camera resolveCamera(const Scene& scene, const std::vector<TriangleMesh>& meshes) {
    return resolveSceneCamera(scene, meshes);
}

struct Renderer::State {
    FrameTarget target;
    std::vector<ObjectState> objects;
    FramingCache framing;
    detail::SampleData samples;  // the data pass's, when a frame asks for it
};

namespace {

// The data pass over every object's shading mesh (built by the colour pass), drawn as
// the colour pass draws it.
void drawSamples(const Scene& scene, std::size_t meshCount, const std::vector<ObjectState>& objects,
                 const Mat4& viewFromWorld, const Mat4& clipFromView, detail::SampleData& out) {
    const RenderOptions& options = scene.options;
    std::vector<detail::SampleDataDraw> draws;
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshCount); ++i)
        draws.push_back(
            {&objects[i].mesh, DrawParams{viewFromWorld * scene.objects[i].worldFromObject,
                                          clipFromView, options.cull, false}});
    detail::drawSampleData(draws, options.width * options.ssaa, options.height * options.ssaa,
                           options.shading == ShadingMode::Flat, options.twoSided, options.threads,
                           out);
}

}  // namespace

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;
void Renderer::forget() { state_ = std::make_unique<State>(); }

Image render(const Scene& scene, const std::vector<TriangleMesh>& meshes, RenderStats* stats,
             DataImages* data) {
    Renderer renderer;
    return renderer.render(scene, meshes, stats, data);
}

Image Renderer::render(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                       RenderStats* stats, DataImages* data) {
    Image image;
    render(scene, meshes, image, stats, data);
    return image;
}

void Renderer::render(const Scene& scene, const std::vector<TriangleMesh>& meshes, Image& image,
                      RenderStats* stats, DataImages* data) {
    const RenderOptions& options = scene.options;
    checkLimits(options);
    Camera camera = state_->framing.cameraFor(scene, meshes);
    validateCamera(camera);

    const int ssaa = options.ssaa;
    const bool tiled = options.rasterizer == RasterizerKind::Tiled;
    // An alpha channel needs each sample's coverage (the colour pass keeps linear
    // samples), data images its surface: the data pass (sample_data.h) runs after the colour
    // pass. Decided once per frame.
    const bool withAlpha = options.backgroundAlpha < 1.0f;
    const bool withSamples = withAlpha || data != nullptr;
    FrameTarget& target = state_->target;
    target.reset(options.width * ssaa, options.height * ssaa, options.background, options.threads,
                 options.interpolation == Interpolation::Screen ? WeightMode::Screen
                                                                : WeightMode::Perspective,
                 !tiled                    ? FrameTarget::Buffers::Cleared
                 : ssaa == 1 && !withAlpha ? FrameTarget::Buffers::None
                                           : FrameTarget::Buffers::ColourUncleared);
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

    // Every pixel is written below, so the image's old contents need no clearing.
    image.width = options.width;
    image.height = options.height;
    image.pixels.resize(static_cast<std::size_t>(options.width) * options.height * 3);
    // Without SSAA (or alpha) the tiled back end writes the finished pixels itself.
    const bool encodedByTiles = tiled && ssaa == 1 && !withAlpha;
    const FrameSetup frame{viewFromWorld, clipFromView, &lighting,
                           encodedByTiles ? &image : nullptr};
    bool fileColours = false;
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshes.size()); ++i)
        fileColours = fileColours || usesFileColours(scene.objects[i], meshes[i], options);
    if (fileColours) {
        drawColouredObjects(options.shading, scene, meshes, frame, target, state_->objects);
    } else {
        switch (options.shading) {
            case ShadingMode::Flat:
                drawObjects<FlatShader>(scene, meshes, frame, target, state_->objects);
                break;
            case ShadingMode::Gouraud:
                drawObjects<GouraudShader>(scene, meshes, frame, target, state_->objects);
                break;
            case ShadingMode::Phong:
                drawObjects<PhongShader>(scene, meshes, frame, target, state_->objects);
                break;
        }
    }

    if (withSamples)
        drawSamples(scene, meshes.size(), state_->objects, viewFromWorld, clipFromView,
                    state_->samples);

    // Resolve: box filter the ssaa x ssaa samples of each pixel in linear light, then encode.
    auto resolveStart = Clock::now();
    const float sampleWeight = 1.0f / static_cast<float>(ssaa * ssaa);
    constexpr int kResolveRows = 16;
    image.alpha.clear();
    if (withAlpha)
        detail::resolveWithAlpha(target.colour, state_->samples, ssaa, options.background,
                                 options.backgroundAlpha, options.srgb, options.threads, image);
    else if (!encodedByTiles)
        parallelFor(
            (options.height + kResolveRows - 1) / kResolveRows, options.threads, [&](int task) {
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
                                    Vec3 c = target.colour[static_cast<std::size_t>(y * ssaa + sy) *
                                                               target.width +
                                                           x * ssaa + sx];
                                    sum += Vec3{std::clamp(c.x, 0.0f, 1.0f),
                                                std::clamp(c.y, 0.0f, 1.0f),
                                                std::clamp(c.z, 0.0f, 1.0f)};
                                }
                            mean = sum * sampleWeight;
                        }
                        encodePixel(mean.x, mean.y, mean.z, options.srgb, out);
                    }
                }
            });
    target.stats.resolveMs = millisecondsSince(resolveStart);
    if (data) {
        detail::dataImagesFromSamples(state_->samples, ssaa, *data);
        data->nearPlane = camera.nearPlane;
        data->farPlane = camera.farPlane;
    }
    if (stats) *stats = target.stats;
}

}  // namespace shadelab
