// The rows of the parameter table (parameter_table.h).
#include "shadelab/scene/parameter_table.h"

#include <array>

namespace shadelab {

namespace {

inline constexpr auto kShadingChoices = namesOf(kShadingNames);
inline constexpr auto kInterpolationChoices = namesOf(kInterpolationNames);
inline constexpr auto kNormalMethodChoices = namesOf(kNormalMethodNames);
inline constexpr auto kSpecularModelChoices = namesOf(kSpecularModelNames);
inline constexpr auto kCullModeChoices = namesOf(kCullModeNames);
inline constexpr auto kRasterizerChoices = namesOf(kRasterizerNames);
inline constexpr auto kLightKindChoices = namesOf(kLightKindNames);
inline constexpr auto kImageFormatChoices = namesOf(kImageFormatNames);
inline constexpr auto kProjectionChoices = namesOf(kProjectionNames);
inline constexpr auto kUpAxisChoices = namesOf(kUpAxisNames);
inline constexpr auto kLightSpaceChoices = namesOf(kLightSpaceNames);

constexpr ParamAccess imageSize() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                const RenderOptions& o = static_cast<const Scene*>(scene)->options;
                return ParamValue(ImageSize{o.width, o.height});
            },
            [](void* scene, const ParamValue& value) {
                RenderOptions& o = static_cast<Scene*>(scene)->options;
                o.width = std::get<ImageSize>(value).width;
                o.height = std::get<ImageSize>(value).height;
            }};
}

// fov is the explicit camera's when there is one, else the field of view of the framing.
constexpr ParamAccess fieldOfView() {
    return {ParamOwner::Scene,
            [](const void* owner) -> ParamValue {
                const Scene& scene = *static_cast<const Scene*>(owner);
                return ParamValue(scene.camera ? scene.camera->fovYDeg : scene.fovYDeg);
            },
            [](void* owner, const ParamValue& value) {
                Scene& scene = *static_cast<Scene*>(owner);
                scene.fovYDeg = std::get<float>(value);
                if (scene.camera) scene.camera->fovYDeg = scene.fovYDeg;
            }};
}

// The background row: the colour and its opacity, two fields of RenderOptions.
constexpr ParamAccess backgroundColourAlpha() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                const RenderOptions& o = static_cast<const Scene*>(scene)->options;
                return ParamValue(ColourAlpha{o.background, o.backgroundAlpha});
            },
            [](void* scene, const ParamValue& value) {
                RenderOptions& o = static_cast<Scene*>(scene)->options;
                o.background = std::get<ColourAlpha>(value).colour;
                o.backgroundAlpha = std::get<ColourAlpha>(value).alpha;
            }};
}

// A file name field Member of the scene.
template <std::string Scene::*Member>
constexpr ParamAccess scenePath() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(FilePath{static_cast<const Scene*>(scene)->*Member});
            },
            [](void* scene, const ParamValue& value) {
                static_cast<Scene*>(scene)->*Member = std::get<FilePath>(value).path;
            }};
}

// A field Member of the scene's Framing.
template <auto Member>
constexpr ParamAccess framingField() {
    using Type = typename detail::MemberOf<decltype(Member)>::Type;
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(static_cast<const Scene*>(scene)->framing.*Member);
            },
            [](void* scene, const ParamValue& value) {
                static_cast<Scene*>(scene)->framing.*Member = std::get<Type>(value);
            }};
}

// Projection and ortho_height are the explicit camera's when there is one, else the
// framing's; setting them sets both, as fov does.
constexpr ParamAccess projectionAccess() {
    return {
        ParamOwner::Scene,
        [](const void* owner) -> ParamValue {
            const Scene& scene = *static_cast<const Scene*>(owner);
            return ParamValue(nameOf(kProjectionNames, scene.camera ? scene.camera->projection
                                                                    : scene.framing.projection));
        },
        [](void* owner, const ParamValue& value) {
            Scene& scene = *static_cast<Scene*>(owner);
            if (auto v = valueFromName(kProjectionNames, std::get<std::string_view>(value))) {
                scene.framing.projection = *v;
                if (scene.camera) scene.camera->projection = *v;
            }
        }};
}

constexpr ParamAccess upAxisAccess() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(
                    nameOf(kUpAxisNames, static_cast<const Scene*>(scene)->framing.upAxis));
            },
            [](void* scene, const ParamValue& value) {
                if (auto v = valueFromName(kUpAxisNames, std::get<std::string_view>(value)))
                    static_cast<Scene*>(scene)->framing.upAxis = *v;
            }};
}

constexpr ParamAccess orthoHeightAccess() {
    return {
        ParamOwner::Scene,
        [](const void* owner) -> ParamValue {
            const Scene& scene = *static_cast<const Scene*>(owner);
            return ParamValue(scene.camera ? scene.camera->orthoHeight : scene.framing.orthoHeight);
        },
        [](void* owner, const ParamValue& value) {
            Scene& scene = *static_cast<Scene*>(owner);
            scene.framing.orthoHeight = std::get<float>(value);
            if (scene.camera) scene.camera->orthoHeight = scene.framing.orthoHeight;
        }};
}

constexpr ParamAccess lightIntensity() {
    return {ParamOwner::Light,
            [](const void* light) -> ParamValue {
                return ParamValue(static_cast<const Light*>(light)->diffuse);
            },
            [](void* light, const ParamValue& value) {
                Light& l = *static_cast<Light*>(light);
                l.diffuse = l.specular = std::get<Vec3>(value);
            }};
}

using T = ParamType;

// The order is the help text's and the writer's; within [[light]] intensity comes before
// diffuse and specular, so that applying a light's keys in table order lets them win over it.
constexpr std::array kParameters{
    Parameter{.table = "",
              .key = "ambient",
              .flag = "--ambient",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "ambient intensity I_a",
              .access = field<&Scene::ambient>()},
    Parameter{.table = "",
              .key = "light",
              .flag = "--light",
              .type = T::Light,
              .hint = "\"position=X,Y,Z ...\"",
              .help = "a light; repeatable, the first replaces the scene's lights",
              .access = {ParamOwner::Scene, nullptr, nullptr}},

    Parameter{.table = "output",
              .key = "size",
              .flag = "--size",
              .type = T::Size,
              .hint = "WxH",
              .help = "image size in pixels",
              .rule = kImageSideRule,
              .access = imageSize()},
    Parameter{.table = "output",
              .key = "width",
              .type = T::WholeNumber,
              .hint = "W",
              .help = "image width in pixels (instead of size)",
              .rule = kImageSideRule,
              .access = option<&RenderOptions::width>(),
              .shorthand = true,
              .viewer = false},
    Parameter{.table = "output",
              .key = "height",
              .type = T::WholeNumber,
              .hint = "H",
              .help = "image height in pixels (instead of size)",
              .rule = kImageSideRule,
              .access = option<&RenderOptions::height>(),
              .shorthand = true,
              .viewer = false},
    Parameter{.table = "output",
              .key = "ssaa",
              .flag = "--ssaa",
              .type = T::WholeNumber,
              .hint = "N",
              .help = "N x N samples per pixel, box filtered",
              .rule = kSsaaRule,
              .slider = {1, 4, 1},
              .access = option<&RenderOptions::ssaa>()},
    Parameter{.table = "output",
              .key = "srgb",
              .flag = "--srgb",
              .type = T::OnOff,
              .hint = "on|off",
              .help = "encode the image as sRGB instead of linear values",
              .access = option<&RenderOptions::srgb>(),
              .bareFlag = true},
    // The background's opacity rides on its colour, as R,G,B,A.
    Parameter{.table = "output",
              .key = "background",
              .flag = "--background",
              .type = T::ColourAlpha,
              .hint = "R,G,B[,A]",
              .help = "background colour; opacity A below 1 writes an RGBA PNG (straight alpha)",
              .access = backgroundColourAlpha()},
    // Data images beside the image, from the same frame (render/data_images.h). The
    // viewer saves the colour image only, so its script and panel leave them out.
    Parameter{.table = "output",
              .key = "depth",
              .flag = "--depth",
              .type = T::Path,
              .hint = "FILE",
              .help = "also write the planar eye-space depth: .npy float32, or 16-bit PNG",
              .access = scenePath<&Scene::depthOutput>(),
              .viewer = false},
    Parameter{.table = "output",
              .key = "normal",
              .flag = "--normal",
              .type = T::Path,
              .hint = "FILE",
              .help = "also write the eye-space shading normals: .npy float32, or PNG",
              .access = scenePath<&Scene::normalOutput>(),
              .viewer = false},
    Parameter{.table = "output",
              .key = "object_id",
              .flag = "--object-id",
              .type = T::Path,
              .hint = "FILE",
              .help = "also write each pixel's object index: .npy int32, or 16-bit PNG",
              .access = scenePath<&Scene::objectIdOutput>(),
              .viewer = false},
    // The viewer saves PNG whatever these say, so its script and panel leave them out.
    Parameter{.table = "output",
              .key = "format",
              .flag = "--format",
              .type = T::Choice,
              .hint = "auto|png|ppm|jpeg",
              .help = "image file format; auto takes it from the file's extension (PNG for -o -)",
              .choices = kImageFormatChoices,
              .access = choiceOption<&RenderOptions::format, kImageFormatNames>(),
              .viewer = false},
    Parameter{.table = "output",
              .key = "quality",
              .flag = "--quality",
              .type = T::WholeNumber,
              .hint = "Q",
              .help = "JPEG quality",
              .rule = kJpegQualityRule,
              .access = option<&RenderOptions::jpegQuality>(),
              .viewer = false},

    Parameter{.table = "render",
              .key = "shading",
              .flag = "--shading",
              .type = T::Choice,
              .hint = "flat|gouraud|phong",
              .help = "shading per face, vertex or pixel",
              .choices = kShadingChoices,
              .access = choiceOption<&RenderOptions::shading, kShadingNames>()},
    Parameter{.table = "render",
              .key = "interpolation",
              .flag = "--interpolation",
              .type = T::Choice,
              .hint = "perspective|screen",
              .help = "interpolation of vertex attributes",
              .choices = kInterpolationChoices,
              .access = choiceOption<&RenderOptions::interpolation, kInterpolationNames>()},
    Parameter{.table = "render",
              .key = "normals",
              .flag = "--normals",
              .type = T::Choice,
              .hint = "auto|mean|area|angle",
              .help = "vertex normals; auto = the file's if it has them, else mean",
              .choices = kNormalMethodChoices,
              .access = choiceOption<&RenderOptions::normals, kNormalMethodNames>()},
    Parameter{.table = "render",
              .key = "crease",
              .flag = "--crease",
              .type = T::Number,
              .hint = "DEG",
              .help = "split normals across edges sharper than DEG (180 = never; STL: 30 with "
                      "normals auto)",
              .rule = kCreaseRule,
              .slider = {0, 180, 1},
              .access = option<&RenderOptions::creaseDeg>()},
    Parameter{.table = "render",
              .key = "specular",
              .flag = "--specular",
              .type = T::Choice,
              .hint = "phong|blinn",
              .help = "specular term (R.V)^n or (N.H)^n",
              .choices = kSpecularModelChoices,
              .access = choiceOption<&RenderOptions::specular, kSpecularModelNames>()},
    Parameter{.table = "render",
              .key = "two_sided",
              .flag = "--two-sided",
              .type = T::OnOff,
              .hint = "on|off",
              .help = "light back faces by the flipped normal",
              .access = option<&RenderOptions::twoSided>()},
    Parameter{.table = "render",
              .key = "cull",
              .flag = "--cull",
              .type = T::Choice,
              .hint = "none|back|front",
              .help = "face culling",
              .choices = kCullModeChoices,
              .access = choiceOption<&RenderOptions::cull, kCullModeNames>()},
    Parameter{.table = "render",
              .key = "rasterizer",
              .flag = "--rasterizer",
              .type = T::Choice,
              .hint = "tiled|reference",
              .help = "the fast tiled rasterizer, or the reference it is tested against",
              .choices = kRasterizerChoices,
              .access = choiceOption<&RenderOptions::rasterizer, kRasterizerNames>()},
    Parameter{.table = "render",
              .key = "terms",
              .flag = "--terms",
              .type = T::Terms,
              .hint = "LIST",
              .help = "the illumination terms that reach the image",
              .access = option<&RenderOptions::terms>()},
    Parameter{.table = "render",
              .key = "threads",
              .flag = "--threads",
              .type = T::WholeNumber,
              .hint = "N",
              .help = "worker threads, 0 = all cores",
              .rule = kThreadsRule,
              .access = option<&RenderOptions::threads>()},
    // The mesh files' own materials and colours.
    Parameter{.table = "render",
              .key = "file_colors",
              .flag = "--file-colors",
              .type = T::OnOff,
              .hint = "on|off",
              .help = "use the mesh files' materials (OBJ .mtl) and vertex or face colours",
              .access = option<&RenderOptions::fileColors>()},

    Parameter{.table = "camera",
              .key = "eye",
              .flag = "--eye",
              .type = T::Vector,
              .hint = "X,Y,Z",
              .help = "camera position; with target, replaces the framing",
              .defaultNote = "framed",
              .access = field<&Camera::eye>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "target",
              .flag = "--target",
              .type = T::Vector,
              .hint = "X,Y,Z",
              .help = "the point the camera looks at",
              .defaultNote = "framed",
              .access = field<&Camera::target>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "up",
              .flag = "--up",
              .type = T::Vector,
              .hint = "X,Y,Z",
              .help = "the camera's up direction",
              .access = field<&Camera::up>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "fov",
              .flag = "--fov",
              .type = T::Number,
              .hint = "DEG",
              .help = "vertical field of view",
              .rule = kFovRule,
              .access = fieldOfView(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "near",
              .flag = "--near",
              .type = T::Number,
              .hint = "N",
              .help = "near clip plane distance; 0 = fitted to the objects",
              .rule = kNearRule,
              .defaultNote = "fitted",
              .access = field<&Camera::nearPlane>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "far",
              .flag = "--far",
              .type = T::Number,
              .hint = "F",
              .help = "far clip plane distance, beyond near; 0 = fitted to the objects",
              .rule = kNearRule,
              .defaultNote = "fitted",
              .access = field<&Camera::farPlane>(),
              .viewer = false},
    // Projection of any camera, and the automatic camera's orbit (framing.h).
    Parameter{.table = "camera",
              .key = "projection",
              .flag = "--projection",
              .type = T::Choice,
              .hint = "perspective|orthographic",
              .help = "perspective, or parallel (orthographic) for CAD views and figures",
              .choices = kProjectionChoices,
              .access = projectionAccess(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "ortho_height",
              .flag = "--ortho-height",
              .type = T::Number,
              .hint = "H",
              .help = "orthographic view height, world units; 0 = framed (or fov's at the target)",
              .rule = kNearRule,
              .defaultNote = "framed",
              .access = orthoHeightAccess(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "azimuth",
              .flag = "--azimuth",
              .type = T::Number,
              .hint = "DEG",
              .help = "automatic camera: degrees about the up axis from the front to the right",
              .rule = kAzimuthRule,
              .access = framingField<&Framing::azimuthDeg>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "elevation",
              .flag = "--elevation",
              .type = T::Number,
              .hint = "DEG",
              .help = "automatic camera: degrees above the horizontal (turned off a flat mesh)",
              .rule = kElevationRule,
              .access = framingField<&Framing::elevationDeg>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "distance",
              .flag = "--distance",
              .type = T::Number,
              .hint = "D",
              .help = "automatic camera: eye to target, world units; 0 = fitted to the objects",
              .rule = kNearRule,
              .defaultNote = "fitted",
              .access = framingField<&Framing::distance>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "zoom",
              .flag = "--zoom",
              .type = T::Number,
              .hint = "F",
              .help = "automatic camera: magnify the fitted view F times",
              .rule = kZoomRule,
              .access = framingField<&Framing::zoom>(),
              .viewer = false},
    Parameter{.table = "camera",
              .key = "up_axis",
              .flag = "--up-axis",
              .type = T::Choice,
              .hint = "x|y|z|-x|-y|-z",
              .help = "automatic camera: the world axis shown up (z for most CAD files)",
              .choices = kUpAxisChoices,
              .access = upAxisAccess(),
              .viewer = false},

    Parameter{.table = "light",
              .key = "type",
              .type = T::Choice,
              .hint = "point|directional|spot",
              .help = "the kind of light",
              .choices = kLightKindChoices,
              .access = choiceField<&Light::kind, kLightKindNames>()},
    Parameter{.table = "light",
              .key = "position",
              .type = T::Vector,
              .hint = "X,Y,Z",
              .help = "where a point or spot light is",
              .defaultNote = "required",
              .access = field<&Light::position>()},
    Parameter{.table = "light",
              .key = "direction",
              .type = T::Direction,
              .hint = "X,Y,Z",
              .help = "the way a directional or spot light travels",
              .defaultNote = "required",
              .access = field<&Light::direction>()},
    Parameter{.table = "light",
              .key = "intensity",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "sets diffuse and specular together",
              .access = lightIntensity(),
              .shorthand = true},
    Parameter{.table = "light",
              .key = "diffuse",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "diffuse intensity I_d",
              .access = field<&Light::diffuse>()},
    Parameter{.table = "light",
              .key = "specular",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "specular intensity I_s",
              .access = field<&Light::specular>()},
    Parameter{.table = "light",
              .key = "attenuation",
              .type = T::Attenuation,
              .hint = "A,B,C",
              .help = "f_att = min(1, 1 / (A + B d + C d^2)); point and spot lights",
              .slider = {0, 1000, 0.005f},
              .access = field<&Light::attenuation>()},
    Parameter{.table = "light",
              .key = "cutoff",
              .type = T::Number,
              .hint = "DEG",
              .help = "spot cone half-angle",
              .rule = kSpotCutoffRule,
              .slider = {0, 90, 0},
              .access = field<&Light::spotCutoffDeg>()},
    Parameter{.table = "light",
              .key = "exponent",
              .type = T::Number,
              .hint = "E",
              .help = "spot falloff exponent",
              .rule = kSpotExponentRule,
              .slider = {0, 128, 0},
              .access = field<&Light::spotExponent>()},
    // A headlight: the light's position and direction in eye space.
    Parameter{.table = "light",
              .key = "space",
              .type = T::Choice,
              .hint = "world|camera",
              .help = "where position and direction are: world, or camera (eye space, a headlight)",
              .choices = kLightSpaceChoices,
              .access = choiceField<&Light::space, kLightSpaceNames>()},

    Parameter{.table = "material",
              .key = "ka",
              .flag = "--ka",
              .type = T::Number,
              .hint = "K",
              .help = "ambient reflection coefficient k_a",
              .rule = kCoefficientRule,
              .slider = {0, 1, 0},
              .access = field<&Material::ka>()},
    Parameter{.table = "material",
              .key = "kd",
              .flag = "--kd",
              .type = T::Number,
              .hint = "K",
              .help = "diffuse reflection coefficient k_d",
              .rule = kCoefficientRule,
              .slider = {0, 1, 0},
              .access = field<&Material::kd>()},
    Parameter{.table = "material",
              .key = "ks",
              .flag = "--ks",
              .type = T::Number,
              .hint = "K",
              .help = "specular reflection coefficient k_s",
              .rule = kCoefficientRule,
              .slider = {0, 1, 0},
              .access = field<&Material::ks>()},
    Parameter{.table = "material",
              .key = "shininess",
              .flag = "--shininess",
              .type = T::Number,
              .hint = "N",
              .help = "specular exponent n",
              .rule = kShininessRule,
              .slider = {1, 512, 0, true},
              .access = field<&Material::shininess>()},
    Parameter{.table = "material",
              .key = "color",
              .flag = "--color",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "object colour O_d",
              .access = field<&Material::color>()},
    Parameter{.table = "material",
              .key = "specular_color",
              .flag = "--specular-color",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "specular colour O_s",
              .access = field<&Material::specularColor>()},
    Parameter{.table = "material",
              .key = "emission",
              .flag = "--emission",
              .type = T::Colour,
              .hint = "R,G,B",
              .help = "emitted colour, added unlit",
              .access = field<&Material::emission>()},
};

}  // namespace

std::span<const Parameter> parameterTable() { return kParameters; }

const Parameter* findParameter(std::string_view table, std::string_view key) {
    for (const Parameter& parameter : kParameters)
        if (parameter.table == table && parameter.key == key) return &parameter;
    return nullptr;
}

const Parameter* findParameterByFlag(std::string_view flag) {
    if (flag.empty()) return nullptr;
    for (const Parameter& parameter : kParameters)
        if (parameter.flag == flag) return &parameter;
    return nullptr;
}

std::vector<const Parameter*> parametersOfTable(std::string_view table) {
    std::vector<const Parameter*> rows;
    for (const Parameter& parameter : kParameters)
        if (parameter.table == table) rows.push_back(&parameter);
    return rows;
}

std::string_view scriptName(const Parameter& parameter) {
    return parameter.flag.empty() ? parameter.key : parameter.flag.substr(2);
}

}  // namespace shadelab
