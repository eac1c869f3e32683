// explainPixel: the pixel's samples drawn again as the reference pipeline draws them (the same
// vertex stage, set-up, rasterizer, depth test and shaders, in the same order of draws and
// triangles, restricted to the pixel's samples), then the winning triangle's shading redone term
// by term with the operations of illumination.h's evaluateIlluminationGroups, so that each term
// is the float the renderer adds and the sum is its unclamped value bit for bit.
#include "shadelab/explain/pixel_explain.h"

#include <algorithm>
#include <cmath>

#include "shadelab/core/colour.h"
#include "shadelab/core/error.h"
#include "shadelab/render/frame_target.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/material_groups.h"
#include "shadelab/render/renderer.h"
#include "shadelab/render/vertex_colours.h"
#include "shadelab/scene/crease_default.h"
#include "shadelab/scene/framing.h"
#include "shadelab/shading/coloured_shaders.h"
#include "shadelab/shading/shaders.h"

namespace shadelab {
namespace {

using detail::DrawParams;

bool usesFileColours(const SceneObject& object, const TriangleMesh& mesh,
                     const RenderOptions& options) {
    return options.fileColors && !(object.material.given & Material::kGivenColor) &&
           hasUsableColours(mesh);
}

// The frame's fixed parts, world <-> eye.
struct Frame {
    Mat4 viewFromWorld, worldFromView, clipFromView;
    int targetWidth = 0, targetHeight = 0;  // samples
    WeightMode weights = WeightMode::Perspective;
};

// What one draw (an object, or a material group of one) lights with.
struct DrawLighting {
    const PreparedLighting* prepared = nullptr;  // coloured: the white lighting
    bool coloured = false;
    Vec3 emission;  // coloured: the emission term apart
    Material material;
    const Vec3* vertexColours = nullptr;
    const Vec3* faceColours = nullptr;
    int object = 0;
    long triangleBase = -1;  // -1: f is the object's triangle; else see triangleOf
    const std::vector<std::uint32_t>* groupTriangles = nullptr;
};

// The model at one eye-space point, term by term, with evaluateIlluminationGroups' operations
// (one lane): the same products in the same order, so that sum is the renderer's sum.
ExplainedPoint evaluateTerms(const PreparedLighting& p, const LightingSetup& setup,
                             const DrawLighting& d, Vec3 objectColour, Vec3 positionView,
                             Vec3 normalView, const Frame& frame) {
    using detail::dotLanes;
    using V = Vec3Lanes<float>;
    ExplainedPoint out;
    out.objectColour = d.coloured ? objectColour : d.material.color;
    out.position = transformPoint(frame.worldFromView, positionView);
    out.normal = transformDirection(frame.worldFromView, normalView);
    Vec3 colour;
    if (d.coloured) {
        out.emission = d.emission;
        out.ambient = {p.base.x * objectColour.x, p.base.y * objectColour.y,
                       p.base.z * objectColour.z};
        colour = {d.emission.x + out.ambient.x, d.emission.y + out.ambient.y,
                  d.emission.z + out.ambient.z};
    } else {
        const Material& m = d.material;
        if (setup.terms.emission) out.emission = m.emission;
        if (setup.terms.ambient) out.ambient = setup.ambient * m.color * m.ka;
        colour = p.base;
    }
    const V position{positionView.x, positionView.y, positionView.z};
    const V normal{normalView.x, normalView.y, normalView.z};
    const V toViewer = normalizeOrZeroLanes(V{-position.x, -position.y, -position.z});
    const bool phong = p.phongSpecular;
    const float nDotV = phong ? dotLanes(normal, toViewer) : 0.0f;
    for (std::size_t index = 0; index < p.lights.size(); ++index) {
        const PreparedLight& light = p.lights[index];
        LightTerm t;
        t.index = static_cast<int>(index);
        t.type = light.kind;
        float nDotL, lDotV = 0.0f, fatt = 1.0f, distanceFactor = 1.0f;
        V toLight{};
        bool reached = true;
        if (light.kind == LightKind::Directional) {
            toLight = detail::splat3<float>(light.towardLightView);
            nDotL = dotLanes(normal, toLight);
            if (phong) lDotV = dotLanes(toLight, toViewer);
        } else {
            const V lp = detail::splat3<float>(light.positionView);
            const V dv{lp.x - position.x, lp.y - position.y, lp.z - position.z};
            const float squaredDistance = dotLanes(dv, dv);
            const float inverseDistance = inverseLengthOrZeroLanes(squaredDistance);
            nDotL = dotLanes(normal, dv) * inverseDistance;
            if (phong) lDotV = dotLanes(dv, toViewer) * inverseDistance;
            toLight = detail::scaleLanes(dv, inverseDistance);
            const float distance = squaredDistance * inverseDistance;
            t.distance = distance;
            const Vec3 abc = light.attenuation;
            switch (light.falloff) {
                case Falloff::Constant:
                    fatt = light.constantFactor;
                    break;
                case Falloff::Usual:
                case Falloff::ClampedUsual: {
                    float denom = abc.x + abc.y * distance + abc.z * distance * distance;
                    fatt = 1.0f / denom;
                    if (light.falloff == Falloff::ClampedUsual) fatt = std::min(1.0f, fatt);
                    break;
                }
                case Falloff::General:
                    fatt = attenuationFactorLanes<float>(abc, distance);
                    break;
            }
            distanceFactor = fatt;
            if (light.kind == LightKind::Spot) {
                float cosAngle = dotLanes(V{-toLight.x, -toLight.y, -toLight.z},
                                          detail::splat3<float>(light.spotDirectionView));
                reached = cosAngle >= light.cosSpotCutoff;
                float spot = 1.0f;
                if (light.spotExponent != 0.0f) {
                    spot = lanes::powOfExponent(std::max(cosAngle, 0.0f), light.spotExponent);
                    fatt = fatt * spot;
                }
                t.spot = reached ? spot : 0.0f;
            }
        }
        t.fatt = distanceFactor;
        const bool active = reached && nDotL > 0.0f;
        t.reached = active;
        const float diffuseWeight = p.diffuse && active ? p.kd * nDotL * fatt : 0.0f;
        float cosAlpha = 0.0f, specularWeight = 0.0f;
        const V half = normalizeOrZeroLanes(detail::addLanes(toLight, toViewer));
        if (p.specular) {
            float c = phong ? 2.0f * nDotL * nDotV - lDotV : dotLanes(normal, half);
            cosAlpha = std::max(c, 0.0f);
            detail::withSpecularPower<float>(p, [&](auto power) {
                specularWeight = active ? p.ks * power(cosAlpha) * fatt : 0.0f;
            });
        }
        const Vec3 ld = light.diffuse, ls = light.specular;
        if (d.coloured) {
            t.diffuse = {ld.x * objectColour.x * diffuseWeight,
                         ld.y * objectColour.y * diffuseWeight,
                         ld.z * objectColour.z * diffuseWeight};
        } else {
            t.diffuse = {ld.x * diffuseWeight, ld.y * diffuseWeight, ld.z * diffuseWeight};
        }
        t.specular = {ls.x * specularWeight, ls.y * specularWeight, ls.z * specularWeight};
        colour.x = colour.x + t.diffuse.x + t.specular.x;
        colour.y = colour.y + t.diffuse.y + t.specular.y;
        colour.z = colour.z + t.diffuse.z + t.specular.z;

        // The vectors as shown (the renderer needs only their dot products): world space.
        const Vec3 l{toLight.x, toLight.y, toLight.z}, v{toViewer.x, toViewer.y, toViewer.z};
        const Vec3 n = normalView, h{half.x, half.y, half.z};
        const float nl = dot(n, l);
        const Vec3 r = n * (2.0f * nl) - l;
        t.L = transformDirection(frame.worldFromView, l);
        t.V = transformDirection(frame.worldFromView, v);
        t.N = transformDirection(frame.worldFromView, n);
        t.R = transformDirection(frame.worldFromView, r);
        t.H = transformDirection(frame.worldFromView, h);
        t.NdotL = nDotL;
        t.RdotV = phong ? 2.0f * nDotL * nDotV - lDotV : dot(r, v);
        t.NdotH = dotLanes(normal, half);
        out.lights.push_back(t);
    }
    out.sum = colour;
    auto clamp01 = [](float x) { return x < 0.0f ? 0.0f : (1.0f < x ? 1.0f : x); };
    out.colour = {clamp01(colour.x), clamp01(colour.y), clamp01(colour.z)};
    return out;
}

// A mesh vertex or a clipped polygon's vertex, as the triangle that won a sample holds it.
struct WinningTriangle {
    bool fan = false;
    std::uint32_t ids[3] = {0, 0, 0};
    ClipVertex fanVertices[3];
};

struct SampleTarget {
    int x = 0, y = 0;  // in samples
    float depth = 1.0f;
    ExplainedSample* out = nullptr;
};

// The depth test of the pixel's samples alone: a rectangle of the sample grid.
struct SampleDepth {
    PixelRect rect;
    std::vector<float> depth;
    float& at(int x, int y) {
        return depth[static_cast<std::size_t>(y - rect.y0) * (rect.x1 - rect.x0) + (x - rect.x0)];
    }
};

struct ExplainContext {
    const Scene* scene = nullptr;
    const LightingSetup* setup = nullptr;
    Frame frame;
    PixelRect rect;  // the pixel's samples
    SampleDepth depth;
    std::vector<ExplainedSample>* samples = nullptr;
    int ssaa = 1;
};

// The explanation of a sample that triangle f of the draw won, with weights w.
template <class Shader>
void explainSample(const ShadingMesh& mesh, const detail::VertexStageOutput& vs,
                   const Shader& shader, const Mat4& normalFromObject, const DrawLighting& d,
                   const detail::SetTriangle& t, const WinningTriangle& won, const float w[3],
                   const float* varyings, Vec3 written, ExplainContext& ctx, ExplainedSample& s) {
    constexpr int K = Shader::kVaryingCount;
    const Frame& frame = ctx.frame;
    const RenderOptions& options = ctx.scene->options;
    const PreparedLighting& p = *d.prepared;
    s.hit = true;
    s.object = d.object;
    s.triangle = d.groupTriangles ? static_cast<long>((*d.groupTriangles)[t.face])
                                  : static_cast<long>(t.face);
    s.backFace = t.backFace;
    s.clipped = won.fan;
    s.material = d.material;
    s.points.clear();
    s.lights.clear();
    s.colour = written;
    const bool flip = t.backFace && options.twoSided;
    // The vertices' eye-space positions (a clipped piece's from its clip-space ones).
    Vec3 vertexView[3];
    Mat4 viewFromClip;
    if (won.fan) invert(frame.clipFromView, viewFromClip);
    for (int k = 0; k < 3; ++k) {
        if (!won.fan) {
            vertexView[k] = vs.positionView(won.ids[k]);
        } else {
            const Vec4 q = viewFromClip * won.fanVertices[k].position;
            vertexView[k] = Vec3{q.x, q.y, q.z} / q.w;
        }
    }
    const Vec3 pointView = vertexView[0] * w[0] + vertexView[1] * w[1] + vertexView[2] * w[2];
    s.position = transformPoint(frame.worldFromView, pointView);
    s.view = transformDirection(frame.worldFromView, normalizeOrZero(-pointView));

    if constexpr (Shader::kPixelStage == PixelStage::FaceColour) {
        // Flat: the model once, at the centroid with the face normal.
        const detail::FaceLightingInput in =
            detail::faceLightingInput(mesh, vs, normalFromObject, t.face, false);
        const Vec3 n = normalizeForShading(in.normalView);
        const Vec3 od = d.coloured ? d.faceColours[t.face] : Vec3{1, 1, 1};
        ExplainedPoint point =
            evaluateTerms(p, *ctx.setup, d, od, in.centroidView, flip ? -n : n, frame);
        point.where = "centroid";
        point.weight = 1.0f;
        s.normal = point.normal;
        s.emission = point.emission;
        s.ambient = point.ambient;
        s.lights = point.lights;
        s.total = point.sum;
        s.points.push_back(std::move(point));
    } else if constexpr (Shader::kPixelStage == PixelStage::ColourVaryings) {
        // Gouraud: the model at the three vertices, their clamped colours interpolated.
        const int offset = Shader::colourVaryingOffset(t.backFace);
        Vec3 normalSum;
        for (int k = 0; k < 3; ++k) {
            ExplainedPoint point;
            if (!won.fan) {
                const std::uint32_t id = won.ids[k];
                const Vec3 n =
                    normalizeForShading(transformDirection(normalFromObject, mesh.normals[id]));
                const Vec3 od = d.coloured ? d.vertexColours[id] : Vec3{1, 1, 1};
                point = evaluateTerms(p, *ctx.setup, d, od, vertexView[k], flip ? -n : n, frame);
                point.where = "vertex " + std::to_string(k);
            } else {
                // A piece of a clipped triangle: its corners' colours were interpolated along
                // the clipped edges; only the colours are known there.
                const float* v = won.fanVertices[k].varyings + offset;
                point.where = "clipped vertex " + std::to_string(k);
                point.position = transformPoint(frame.worldFromView, vertexView[k]);
                point.colour = point.sum = {v[0], v[1], v[2]};
            }
            point.weight = w[k];
            normalSum += point.normal * w[k];
            s.points.push_back(std::move(point));
        }
        s.normal = normalizeOrZero(normalSum);
        // The pixel's value: the rasterizer's interpolation of the colour varyings.
        s.total = {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
        // The terms at the pixel: the vertices' terms, weighted (their sum is the total where
        // no vertex's sum was clamped).
        for (int k = 0; k < 3; ++k) {
            const ExplainedPoint& point = s.points[k];
            s.emission += point.emission * w[k];
            s.ambient += point.ambient * w[k];
        }
        // The vectors at the pixel, for the arrows: the model as Phong would see it there.
        const Vec3 nView = transformDirection(frame.viewFromWorld, s.normal);
        ExplainedPoint here =
            evaluateTerms(p, *ctx.setup, d, Vec3{1, 1, 1}, pointView, nView, frame);
        s.lights = here.lights;
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            LightTerm& light = s.lights[i];
            light.diffuse = light.specular = Vec3{};
            for (int k = 0; k < 3; ++k) {
                if (s.points[k].lights.size() <= i) continue;
                light.diffuse += s.points[k].lights[i].diffuse * w[k];
                light.specular += s.points[k].lights[i].specular * w[k];
            }
        }
    } else {
        // Phong: position and normal (and O_d) interpolated, the model at the pixel.
        constexpr int kNormal = K == 9 ? 6 : 3;
        const Vec3 n = normalizeForShading(
            Vec3{varyings[kNormal], varyings[kNormal + 1], varyings[kNormal + 2]});
        const Vec3 od = K == 9 ? Vec3{varyings[3], varyings[4], varyings[5]} : Vec3{1, 1, 1};
        const Vec3 position{varyings[0], varyings[1], varyings[2]};
        ExplainedPoint point = evaluateTerms(p, *ctx.setup, d, od, position, flip ? -n : n, frame);
        point.where = "pixel";
        point.weight = 1.0f;
        s.position = point.position;
        s.view = transformDirection(frame.worldFromView, normalizeOrZero(-position));
        s.normal = point.normal;
        s.emission = point.emission;
        s.ambient = point.ambient;
        s.lights = point.lights;
        s.total = point.sum;
        s.points.push_back(std::move(point));
    }
    (void)shader;
}

// One draw as drawMeshReference draws it, rasterized over the pixel's samples only.
template <class Shader>
void drawExplained(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                   const DrawLighting& d, ExplainContext& ctx) {
    constexpr int K = Shader::kVaryingCount;
    const Frame& frame = ctx.frame;
    const int width = frame.targetWidth, height = frame.targetHeight;
    const detail::FrontEndParams params{draw.clipFromView,
                                        draw.cull,
                                        draw.screenSpaceVaryings,
                                        width,
                                        height,
                                        detail::guardBandPlanes(width, height)};
    detail::VertexStageOutput vs;
    detail::runVertexStage<false>(mesh, draw.viewFromObject, draw.clipFromView, shader,
                                  params.planes, width, height, 1, vs);
    const Mat4 normalFromObject = normalMatrix(draw.viewFromObject);
    detail::SetupCounters counters;
    detail::setUpTriangles(
        mesh, vs, shader, normalFromObject, params, 0, mesh.triangles.size(), counters,
        [&](const detail::SetTriangle& t) {
            WinningTriangle won;
            float corner[3][K > 0 ? K : 1];
            for (int k = 0; k < 3; ++k) {
                if (t.fan) {
                    won.fan = true;
                    won.fanVertices[k] = *t.fan[k];
                } else {
                    won.ids[k] = t.vertexIds[k];
                }
                for (int v = 0; v < K; ++v)
                    corner[k][v] =
                        t.fan ? t.fan[k]->varyings[v] : vs.varyings[t.vertexIds[k] * K + v];
            }
            rasterizeTriangle(
                *t.setup, ctx.rect, ctx.depth, frame.weights, [&](int x, int y, const float w[3]) {
                    float interpolated[K > 0 ? K : 1];
                    for (int v = 0; v < K; ++v)
                        interpolated[v] =
                            w[0] * corner[0][v] + w[1] * corner[1][v] + w[2] * corner[2][v];
                    const Vec3 written = shader.pixel(interpolated, t.faceColour, t.backFace);
                    const int index = (y - ctx.rect.y0) * ctx.ssaa + (x - ctx.rect.x0);
                    explainSample(mesh, vs, shader, normalFromObject, d, t, won, w, interpolated,
                                  written, ctx, (*ctx.samples)[index]);
                });
        });
}

// renderer.cpp's drawObjects, for the explanation: the same draws (objects, material groups,
// colours) with the same shaders and lighting.
template <class Shader>
void explainObjects(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                    ExplainContext& ctx) {
    const RenderOptions& options = scene.options;
    constexpr bool kColoured = std::is_base_of_v<ColouredInputs, Shader>;
    const std::size_t count = std::min(scene.objects.size(), meshes.size());
    for (std::size_t i = 0; i < count; ++i) {
        const SceneObject& object = scene.objects[i];
        const TriangleMesh& source = meshes[i];
        const ShadingMesh whole =
            buildShadingMesh(source, options.normals, objectCreaseDeg(object, options));
        ColouredShadingMesh coloured;
        const ShadingMesh* mesh = &whole;
        if constexpr (kColoured) {
            coloured = usesFileColours(object, source, options)
                           ? withFileColours(whole, source)
                           : withOneColour(whole, object.material.color);
            mesh = &coloured.mesh;
        }
        struct Part {
            const ShadingMesh* mesh;
            Material material;
            const Vec3* vertexColours;
            const Vec3* faceColours;
            std::vector<std::uint32_t> triangles;  // the object's triangle of each of the part's
        };
        std::vector<Part> parts;
        std::vector<MaterialGroup> groups;
        if (options.fileColors && hasUsableMaterials(source)) {
            groups = kColoured ? splitByMaterial(coloured, source) : splitByMaterial(whole, source);
            for (const MaterialGroup& g : groups) {
                const MeshMaterial* file = g.materialId == TriangleMesh::kNoMaterial
                                               ? nullptr
                                               : &source.materials[g.materialId];
                Part part{&g.mesh,
                          withFileMaterial(object.material, file),
                          g.vertexColours.data(),
                          g.faceColours.data(),
                          {}};
                // splitByMaterial keeps the triangles' order within a group.
                for (std::size_t f = 0; f < source.materialIds.size(); ++f)
                    if (source.materialIds[f] == g.materialId)
                        part.triangles.push_back(static_cast<std::uint32_t>(f));
                parts.push_back(std::move(part));
            }
        } else {
            parts.push_back({mesh,
                             object.material,
                             kColoured ? coloured.vertexColours.data() : nullptr,
                             kColoured ? coloured.faceColours.data() : nullptr,
                             {}});
        }
        for (const Part& part : parts) {
            DrawParams draw{ctx.frame.viewFromWorld * object.worldFromObject,
                            ctx.frame.clipFromView, options.cull,
                            options.interpolation == Interpolation::Screen};
            DrawLighting d;
            d.material = part.material;
            d.object = static_cast<int>(i);
            d.groupTriangles = part.triangles.empty() ? nullptr : &part.triangles;
            Shader shader;
            shader.twoSided = options.twoSided;
            PreparedLighting prepared;
            ColouredLighting colouredLighting;
            if constexpr (kColoured) {
                colouredLighting = prepareColouredLighting(*ctx.setup, part.material);
                shader.lighting = &colouredLighting.white;
                shader.coloured = &colouredLighting;
                shader.vertexColours = part.vertexColours;
                shader.faceColours = part.faceColours;
                d.prepared = &colouredLighting.white;
                d.coloured = true;
                d.emission = colouredLighting.emission;
                d.vertexColours = part.vertexColours;
                d.faceColours = part.faceColours;
            } else {
                prepared = prepareLighting(*ctx.setup, part.material);
                shader.lighting = &prepared;
                d.prepared = &prepared;
            }
            drawExplained(*part.mesh, draw, shader, d, ctx);
        }
    }
}

// The world-space arrow tip positions projected to image pixels.
Vec2 toImage(const Mat4& clipFromWorld, Vec3 world, int width, int height) {
    const Vec4 clip = clipFromWorld * Vec4(world, 1.0f);
    const RasterVertex v = detail::project(clip, width, height);
    return {v.x, v.y};
}

}  // namespace

PixelExplanation explainPixel(const Scene& scene, const std::vector<TriangleMesh>& meshes, int x,
                              int y) {
    const RenderOptions& options = scene.options;
    if (x < 0 || y < 0 || x >= options.width || y >= options.height)
        throw Error(ErrorKind::Usage, "--pixel " + std::to_string(x) + "," + std::to_string(y) +
                                          " is outside the " + std::to_string(options.width) + "x" +
                                          std::to_string(options.height) + " image (x 0.." +
                                          std::to_string(options.width - 1) + ", y 0.." +
                                          std::to_string(options.height - 1) + ")");
    if (options.ssaa < 1 || options.ssaa > 16)
        throw Error(ErrorKind::Limit, "ssaa " + std::to_string(options.ssaa) + " is outside 1..16");
    Camera camera = resolveCamera(scene, meshes);
    validateCamera(camera);
    const int ssaa = options.ssaa;

    PixelExplanation e;
    e.x = x;
    e.y = y;
    e.width = options.width;
    e.height = options.height;
    e.shading = options.shading;
    e.interpolation = options.interpolation;
    e.specular = options.specular;
    e.twoSided = options.twoSided;
    e.srgb = options.srgb;
    e.ssaa = ssaa;
    e.terms = options.terms;
    e.background = options.background;
    e.backgroundAlpha = options.backgroundAlpha;
    e.hasAlpha = options.backgroundAlpha < 1.0f;
    e.defaultLight = scene.lights.empty();

    ExplainContext ctx;
    ctx.scene = &scene;
    ctx.ssaa = ssaa;
    ctx.frame.viewFromWorld = camera.viewFromWorld();
    ctx.frame.worldFromView = camera.worldFromView();
    ctx.frame.clipFromView =
        camera.clipFromView(static_cast<float>(options.width) / static_cast<float>(options.height));
    ctx.frame.targetWidth = options.width * ssaa;
    ctx.frame.targetHeight = options.height * ssaa;
    ctx.frame.weights = options.interpolation == Interpolation::Screen ? WeightMode::Screen
                                                                       : WeightMode::Perspective;
    ctx.rect = {x * ssaa, y * ssaa, (x + 1) * ssaa, (y + 1) * ssaa};
    ctx.depth.rect = ctx.rect;
    ctx.depth.depth.assign(static_cast<std::size_t>(ssaa) * ssaa, 1.0f);

    LightingSetup lighting;
    lighting.ambient = scene.ambient;
    lighting.specularModel = options.specular;
    lighting.terms = options.terms;
    std::vector<Light> worldLights;
    if (scene.lights.empty()) {
        lighting.lights.push_back(toEyeSpace(defaultLight(camera), ctx.frame.viewFromWorld));
        worldLights.push_back(defaultLight(camera));
    }
    for (const Light& light : scene.lights) {
        lighting.lights.push_back(toEyeSpace(light, ctx.frame.viewFromWorld));
        worldLights.push_back(lightInWorld(light, camera));
    }
    ctx.setup = &lighting;

    e.samples.resize(static_cast<std::size_t>(ssaa) * ssaa);
    for (int sy = 0; sy < ssaa; ++sy)
        for (int sx = 0; sx < ssaa; ++sx) {
            ExplainedSample& s = e.samples[static_cast<std::size_t>(sy) * ssaa + sx];
            s.at = {(static_cast<float>(x * ssaa + sx) + 0.5f) / static_cast<float>(ssaa),
                    (static_cast<float>(y * ssaa + sy) + 0.5f) / static_cast<float>(ssaa)};
            s.colour = s.total = options.background;
        }
    ctx.samples = &e.samples;

    bool fileColours = false;
    for (std::size_t i = 0; i < std::min(scene.objects.size(), meshes.size()); ++i)
        fileColours = fileColours || usesFileColours(scene.objects[i], meshes[i], options);
    switch (options.shading) {
        case ShadingMode::Flat:
            fileColours ? explainObjects<ColouredFlatShader>(scene, meshes, ctx)
                        : explainObjects<FlatShader>(scene, meshes, ctx);
            break;
        case ShadingMode::Gouraud:
            fileColours ? explainObjects<ColouredGouraudShader>(scene, meshes, ctx)
                        : explainObjects<GouraudShader>(scene, meshes, ctx);
            break;
        case ShadingMode::Phong:
            fileColours ? explainObjects<ColouredPhongShader>(scene, meshes, ctx)
                        : explainObjects<PhongShader>(scene, meshes, ctx);
            break;
    }

    // The light's own description, world space.
    auto describe = [&](LightTerm& t) {
        const Light& light = worldLights[static_cast<std::size_t>(t.index)];
        t.position = light.position;
        t.direction = normalizeOrZero(light.direction);
        t.intensityDiffuse = light.diffuse;
        t.intensitySpecular = light.specular;
        t.attenuation = light.attenuation;
        t.spotCutoffDeg = light.spotCutoffDeg;
        t.spotExponent = light.spotExponent;
    };
    for (ExplainedSample& s : e.samples) {
        for (LightTerm& t : s.lights) describe(t);
        for (ExplainedPoint& point : s.points)
            for (LightTerm& t : point.lights) describe(t);
    }
    // The material at the point (of the main sample's draw; the object's where nothing is hit).
    const ExplainedSample& main = e.samples[static_cast<std::size_t>(ssaa / 2) * ssaa + ssaa / 2];
    e.mainSample = (ssaa / 2) * ssaa + ssaa / 2;
    e.hit = main.hit;

    // The resolve, as renderer.cpp's (and alpha_resolve.cpp's with an alpha channel).
    auto clamp01 = [](Vec3 c) {
        return Vec3{std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f),
                    std::clamp(c.z, 0.0f, 1.0f)};
    };
    const float sampleWeight = 1.0f / static_cast<float>(ssaa * ssaa);
    Vec3 value;
    if (e.hasAlpha) {
        Vec3 sum{};
        int covered = 0;
        for (const ExplainedSample& s : e.samples) {
            if (!s.hit) continue;
            sum += clamp01(s.colour);
            ++covered;
        }
        const float coverage = static_cast<float>(covered) * sampleWeight;
        const float uncovered = (1.0f - coverage) * options.backgroundAlpha;
        const float alpha = coverage + uncovered;
        value = alpha > 0.0f
                    ? (sum * sampleWeight + options.background * uncovered) * (1.0f / alpha)
                    : options.background;
        e.alpha = alpha;
        e.total = value;
    } else if (ssaa == 1) {
        value = e.samples[0].colour;
        e.total = e.samples[0].hit ? e.samples[0].total : options.background;
    } else {
        Vec3 sum{};
        for (const ExplainedSample& s : e.samples) sum += clamp01(s.colour);
        value = sum * sampleWeight;
        e.total = value;
    }
    e.clamped = clamp01(value);
    e.encoded = e.srgb ? Vec3{linearToSrgb(e.clamped.x), linearToSrgb(e.clamped.y),
                              linearToSrgb(e.clamped.z)}
                       : e.clamped;
    encodePixel(value.x, value.y, value.z, options.srgb, e.pixel.data());
    e.pixel[3] = e.hasAlpha ? quantize(e.alpha) : 255;

    // Arrows at the main sample's point, in image pixels: a unit vector drawn an eighth of the
    // image's height long where it faces the viewer.
    if (main.hit) {
        const Mat4 clipFromWorld = ctx.frame.clipFromView * ctx.frame.viewFromWorld;
        const Vec3 pointView = transformPoint(ctx.frame.viewFromWorld, main.position);
        const float viewHeightThere =
            camera.projection == Projection::Orthographic
                ? camera.viewHeight()
                : 2.0f * std::max(-pointView.z, 1e-6f) * std::tan(radians(camera.fovYDeg) * 0.5f);
        const float length = viewHeightThere / 8.0f;
        const Vec2 from = toImage(clipFromWorld, main.position, e.width, e.height);
        auto arrow = [&](std::string name, Vec3 direction) {
            e.arrows.push_back(
                {std::move(name), from,
                 toImage(clipFromWorld, main.position + direction * length, e.width, e.height)});
        };
        arrow("N", main.normal);
        arrow("V", main.view);
        for (const LightTerm& t : main.lights) {
            const std::string i = std::to_string(t.index);
            arrow("L" + i, t.L);
            if (options.specular == SpecularModel::Blinn)
                arrow("H" + i, t.H);
            else
                arrow("R" + i, t.R);
        }
    }
    // The material as the renderer lit the main sample with.
    if (main.hit) {
        e.material = main.material;
    } else if (!scene.objects.empty()) {
        e.material = scene.objects[0].material;
    }
    return e;
}

}  // namespace shadelab
