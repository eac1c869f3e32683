// Names, ranges and light-key rules shared by the scene file and the command line
// (scene_schema.h).
#include "shadelab/scene/scene_schema.h"

#include <cmath>

#include "shadelab/core/text_parse.h"

namespace shadelab {

namespace {

// Bounds are mostly whole numbers, which read better as "100000" than as "1e+05".
std::string formatBound(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    return formatFloat(static_cast<float>(v));
}

bool* termFlag(TermMask& mask, std::string_view name) {
    if (name == "ambient") return &mask.ambient;
    if (name == "diffuse") return &mask.diffuse;
    if (name == "specular") return &mask.specular;
    if (name == "emission") return &mask.emission;
    return nullptr;
}

}  // namespace

std::string choiceList(const std::vector<std::string_view>& names) {
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) text += (i + 1 == names.size()) ? " or " : ", ";
        text += names[i];
    }
    return text;
}

bool enableTerm(TermMask& mask, std::string_view name) {
    bool* flag = termFlag(mask, name);
    if (flag) *flag = true;
    return flag != nullptr;
}

std::vector<std::string_view> enabledTerms(const TermMask& mask) {
    std::vector<std::string_view> names;
    TermMask copy = mask;
    for (std::string_view name : kTermNames)
        if (*termFlag(copy, name)) names.push_back(name);
    return names;
}

bool lightKindUsesKey(LightKind kind, std::string_view key) {
    if (key == "position" || key == "attenuation") return kind != LightKind::Directional;
    if (key == "direction") return kind != LightKind::Point;
    if (key == "cutoff" || key == "exponent") return kind == LightKind::Spot;
    return true;
}

std::string lightKindsUsingKey(std::string_view key) {
    std::vector<std::string_view> kinds;
    for (const NamedValue<LightKind>& entry : kLightKindNames)
        if (lightKindUsesKey(entry.value, key)) kinds.push_back(entry.name);
    std::string text;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i > 0) text += (i + 1 == kinds.size()) ? " and " : ", ";
        text += kinds[i];
    }
    return text + " lights";
}

std::vector<std::string_view> requiredLightKeys(LightKind kind) {
    switch (kind) {
        case LightKind::Point:
            return {"position"};
        case LightKind::Directional:
            return {"direction"};
        case LightKind::Spot:
            return {"position", "direction"};
    }
    return {};
}

std::string ruleViolation(double value, const NumberRule& rule) {
    bool belowMin = rule.minExclusive ? !(value > rule.min) : !(value >= rule.min);
    bool aboveMax = rule.maxExclusive ? !(value < rule.max) : !(value <= rule.max);
    if (!belowMin && !aboveMax) return "";
    bool hasMin = std::isfinite(rule.min), hasMax = std::isfinite(rule.max);
    if (hasMin && hasMax) {
        if (!rule.minExclusive && !rule.maxExclusive)
            return "must be from " + formatBound(rule.min) + " to " + formatBound(rule.max);
        return std::string("must be ") + (rule.minExclusive ? "greater than " : "at least ") +
               formatBound(rule.min) + (rule.maxExclusive ? " and less than " : " and at most ") +
               formatBound(rule.max);
    }
    if (hasMin)
        return std::string("must be ") + (rule.minExclusive ? "greater than " : "at least ") +
               formatBound(rule.min);
    if (hasMax)
        return std::string("must be ") + (rule.maxExclusive ? "less than " : "at most ") +
               formatBound(rule.max);
    return std::isnan(value) ? "must be a number" : "";
}

std::string colourViolation(Vec3 colour) {
    for (int i = 0; i < 3; ++i)
        if (!(colour[i] >= 0.0f)) return "must not have a negative component";
    return "";
}

std::string attenuationViolation(Vec3 attenuation) {
    if (!colourViolation(attenuation).empty() ||
        !(attenuation.x + attenuation.y + attenuation.z > 0))
        return "must have no negative coefficient and not all zero (1 / (a + b d + c d^2))";
    return "";
}

std::string directionViolation(Vec3 direction) {
    if (!(length(direction) > 0.0f)) return "must not be the zero vector";
    return "";
}

std::string imageSamplesViolation(int width, int height, int ssaa) {
    // Sides and ssaa are range-checked already, so the product fits in 64 bits (2^14 * 2^14 *
    // 16^2 = 2^36).
    long long samples = static_cast<long long>(width) * height * ssaa * ssaa;
    if (samples <= kMaxImageSamples) return "";
    return std::to_string(width) + "x" + std::to_string(height) + " pixels with ssaa " +
           std::to_string(ssaa) + " are " + std::to_string(samples) +
           " samples, over the limit of " + std::to_string(kMaxImageSamples);
}

}  // namespace shadelab
