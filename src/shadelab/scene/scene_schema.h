// The vocabulary that the scene file and the command line share: the name of every enum value,
// the allowed range of every number, and which keys each kind of light takes. One copy means
// `--shading` and `render.shading` accept the same words and refuse the same values.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/scene/scene.h"

namespace shadelab {

template <class E>
struct NamedValue {
    std::string_view name;
    E value;
};

inline constexpr std::array<NamedValue<ShadingMode>, 3> kShadingNames{{
    {"flat", ShadingMode::Flat},
    {"gouraud", ShadingMode::Gouraud},
    {"phong", ShadingMode::Phong},
}};
inline constexpr std::array<NamedValue<Interpolation>, 2> kInterpolationNames{{
    {"perspective", Interpolation::Perspective},
    {"screen", Interpolation::Screen},
}};
inline constexpr std::array<NamedValue<NormalMethod>, 4> kNormalMethodNames{{
    {"auto", NormalMethod::Auto},
    {"mean", NormalMethod::Mean},
    {"area", NormalMethod::Area},
    {"angle", NormalMethod::Angle},
}};
inline constexpr std::array<NamedValue<SpecularModel>, 2> kSpecularModelNames{{
    {"phong", SpecularModel::Phong},
    {"blinn", SpecularModel::Blinn},
}};
inline constexpr std::array<NamedValue<CullMode>, 3> kCullModeNames{{
    {"none", CullMode::None},
    {"back", CullMode::Back},
    {"front", CullMode::Front},
}};
inline constexpr std::array<NamedValue<RasterizerKind>, 2> kRasterizerNames{{
    {"tiled", RasterizerKind::Tiled},
    {"reference", RasterizerKind::Reference},
}};
inline constexpr std::array<NamedValue<ImageFormat>, 4> kImageFormatNames{{
    {"auto", ImageFormat::Auto},
    {"png", ImageFormat::Png},
    {"ppm", ImageFormat::Ppm},
    {"jpeg", ImageFormat::Jpeg},
}};
inline constexpr std::array<NamedValue<Projection>, 2> kProjectionNames{{
    {"perspective", Projection::Perspective},
    {"orthographic", Projection::Orthographic},
}};
inline constexpr std::array<NamedValue<UpAxis>, 6> kUpAxisNames{{
    {"x", UpAxis::PosX},
    {"y", UpAxis::PosY},
    {"z", UpAxis::PosZ},
    {"-x", UpAxis::NegX},
    {"-y", UpAxis::NegY},
    {"-z", UpAxis::NegZ},
}};
inline constexpr std::array<NamedValue<LightSpace>, 2> kLightSpaceNames{{
    {"world", LightSpace::World},
    {"camera", LightSpace::Camera},
}};
inline constexpr std::array<NamedValue<LightKind>, 3> kLightKindNames{{
    {"point", LightKind::Point},
    {"directional", LightKind::Directional},
    {"spot", LightKind::Spot},
}};

template <class E, std::size_t N>
std::optional<E> valueFromName(const std::array<NamedValue<E>, N>& table, std::string_view name) {
    for (const NamedValue<E>& entry : table)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

template <class E, std::size_t N>
std::string_view nameOf(const std::array<NamedValue<E>, N>& table, E value) {
    for (const NamedValue<E>& entry : table)
        if (entry.value == value) return entry.name;
    return "?";
}

template <class E, std::size_t N>
constexpr std::array<std::string_view, N> namesOf(const std::array<NamedValue<E>, N>& table) {
    std::array<std::string_view, N> names{};
    for (std::size_t i = 0; i < N; ++i) names[i] = table[i].name;
    return names;
}

// "a, b or c": the choices, for messages.
std::string choiceList(const std::vector<std::string_view>& names);

template <class E, std::size_t N>
std::string choiceList(const std::array<NamedValue<E>, N>& table) {
    std::array<std::string_view, N> names = namesOf(table);
    return choiceList(std::vector<std::string_view>(names.begin(), names.end()));
}

// The illumination terms of TermMask, by the names `--terms` and `render.terms` use.
inline constexpr std::array<std::string_view, 4> kTermNames{"ambient", "diffuse", "specular",
                                                            "emission"};
// Switches on the term called name; false (mask untouched) when no term has that name.
bool enableTerm(TermMask& mask, std::string_view name);
// The names of the terms that mask switches on, in kTermNames order.
std::vector<std::string_view> enabledTerms(const TermMask& mask);

// Whether key has any effect on a light of this kind: position on point and spot lights,
// direction on directional and spot lights, attenuation on point and spot lights (a directional
// light has no distance), cutoff and exponent on spot lights; the other keys on every light.
bool lightKindUsesKey(LightKind kind, std::string_view key);
// "spot lights", "point and spot lights", ...: which kinds use key, for messages.
std::string lightKindsUsingKey(std::string_view key);
// The keys a light of this kind must be given: a light at the origin or pointing down -Z by
// default is never what was meant, so position and direction have no silent defaults.
std::vector<std::string_view> requiredLightKeys(LightKind kind);

// An allowed range of a number. Bounds are inclusive unless marked exclusive.
struct NumberRule {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minExclusive = false;
    bool maxExclusive = false;
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();
inline constexpr NumberRule kCoefficientRule{0, kUnbounded};  // ka, kd, ks, colour components
inline constexpr NumberRule kShininessRule{0, kUnbounded};
inline constexpr NumberRule kCreaseRule{0, 180};
inline constexpr NumberRule kSpotCutoffRule{0, 90};
inline constexpr NumberRule kSpotExponentRule{0, kUnbounded};
inline constexpr NumberRule kFovRule{0, 180, true, true};
inline constexpr NumberRule kNearRule{0, kUnbounded};  // near and far; 0 = fitted
inline constexpr NumberRule kAzimuthRule{-360, 360};
inline constexpr NumberRule kElevationRule{-90, 90};
inline constexpr NumberRule kZoomRule{0, kUnbounded, true};
inline constexpr NumberRule kImageSideRule{1, kMaxImageSide};
constexpr int kMaxSsaa = 16;
inline constexpr NumberRule kSsaaRule{1, kMaxSsaa};
constexpr int kMaxThreads = 1024;
inline constexpr NumberRule kThreadsRule{0, kMaxThreads};
inline constexpr NumberRule kJpegQualityRule{1, 100};

// The rule as the end of a sentence ("must be from 1 to 16", "must be at least 0", "must be
// greater than 0 and less than 180") when value breaks it (NaN breaks every rule), else "".
std::string ruleViolation(double value, const NumberRule& rule);
// The same for each component of a colour or intensity (which must not be negative).
std::string colourViolation(Vec3 colour);
// Attenuation (a, b, c) of 1 / (a + b d + c d^2): no negative coefficient and not all zero,
// so the denominator is positive at every distance.
std::string attenuationViolation(Vec3 attenuation);
// A direction must not be the zero vector.
std::string directionViolation(Vec3 direction);

// width x height pixels, each ssaa x ssaa samples, against kMaxImageSamples: "" when within,
// else "800x600 pixels with ssaa 32 are 491520000 samples, over the limit of 268435456".
// Sides are assumed already within kImageSideRule and ssaa within kSsaaRule.
std::string imageSamplesViolation(int width, int height, int ssaa);

}  // namespace shadelab
