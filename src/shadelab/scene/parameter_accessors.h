// The accessors of the parameter table's rows that are more than one field of their owner (an
// image size, the background's colour and opacity, the rows that set both the explicit camera and
// the framing), and the rows' choice lists. Only parameter_table.cpp includes this.
#pragma once

#include <string>

#include "shadelab/scene/parameter_table.h"

namespace shadelab::detail {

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

// The crease angle, marked as given when set (RenderOptions::creaseGiven).
constexpr ParamAccess creaseAccess() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(static_cast<const Scene*>(scene)->options.creaseDeg);
            },
            [](void* scene, const ParamValue& value) {
                RenderOptions& o = static_cast<Scene*>(scene)->options;
                o.creaseDeg = std::get<float>(value);
                o.creaseGiven = true;
            }};
}

}  // namespace shadelab::detail
