// Scene: what is rendered (objects, lights, camera) and how (shading method, options, output).
// Filled from defaults, then a TOML scene file, then command-line flags (flags win).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/core/image_format.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/scene/camera.h"
#include "shadelab/scene/light.h"
#include "shadelab/scene/material.h"

namespace shadelab {

enum class ShadingMode { Flat, Gouraud, Phong };
enum class Interpolation { Perspective, Screen };
enum class SpecularModel { Phong, Blinn };  // R.V or N.H
enum class CullMode { None, Back, Front };
// Which rasterizer draws: the fast tiled one, or the simple reference it is tested against.
// Both give the same image.
enum class RasterizerKind { Tiled, Reference };

// Which terms of the illumination model reach the image (for showing one term alone).
struct TermMask {
    bool emission = true;
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;

    bool operator==(const TermMask&) const = default;
};

struct SceneObject {
    // {mesh, transform, material} without naming where the mesh came from.
    SceneObject(std::string meshName = {}, const Mat4& transform = {}, const Material& look = {})
        : mesh(std::move(meshName)), worldFromObject(transform), material(look) {}

    std::string mesh;      // file path or primitive spec, see mesh_loader.h
    Mat4 worldFromObject;  // model transform
    Material material;
    // Where the mesh was named, "scene.toml:LINE:COLUMN", so that a mesh that cannot be read is
    // reported with the scene line that asked for it; empty when it came from elsewhere.
    std::string meshSource;
};

struct RenderOptions {
    int width = 800, height = 600;
    ShadingMode shading = ShadingMode::Phong;
    Interpolation interpolation = Interpolation::Perspective;
    NormalMethod normals = NormalMethod::Auto;
    float creaseDeg = 180.0f;  // split vertices across edges sharper than this; 180 = never
    // Whether creaseDeg was given (the crease row's setParam marks it): an STL file's own crease
    // angle (crease_default.h) applies only when it was not, so that --crease 180 averages.
    bool creaseGiven = false;
    SpecularModel specular = SpecularModel::Phong;
    bool twoSided = true;
    CullMode cull = CullMode::None;
    Vec3 background{0, 0, 0};
    // The background's opacity: below 1 the image is RGBA (PNG only), straight alpha
    // (render/alpha_resolve.h); 1 gives the RGB image, byte for byte.
    float backgroundAlpha = 1.0f;
    int ssaa = 1;       // ssaa x ssaa samples per pixel, box filtered
    bool srgb = false;  // encode output as sRGB instead of writing linear values
    int threads = 0;    // 0 = all cores
    TermMask terms;
    RasterizerKind rasterizer = RasterizerKind::Tiled;
    ImageFormat format = ImageFormat::Auto;  // of the output file; Auto: from its extension
    int jpegQuality = 90;                    // libjpeg's 1 to 100
    // Draw the mesh files' materials and colours (the material flags set still win over them).
    bool fileColors = true;
};

struct Scene {
    std::vector<SceneObject> objects;
    Vec3 ambient{1, 1, 1};  // I_a
    std::vector<Light> lights;
    std::optional<Camera> camera;  // unset: framed on the objects' bounds at render time
    float fovYDeg = 45.0f;         // used when framing automatically
    Framing framing;               // the automatic camera; projection of any camera
    RenderOptions options;
    std::string output;  // output path from the scene file (relative to it when read), if any
    // Data images written beside the image (render/data_images.h); empty: none.
    std::string depthOutput, normalOutput, objectIdOutput;
};

// Largest image the renderer accepts: per side, and in samples (pixels times ssaa squared; each
// sample costs up to 16 bytes of colour and depth while rendering: the reference rasterizer's
// colour and depth, the tiled one's colour samples with SSAA).
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImageSamples = 8192LL * 8192LL;  // at 16 bytes each: 1 GiB

}  // namespace shadelab
