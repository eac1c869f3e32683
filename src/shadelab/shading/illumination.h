// The classic local illumination model, evaluated at one point in eye space (viewer at the
// origin). Per RGB channel:
//   I = E + I_a k_a O_d + sum_i f_att,i spot_i (I_d,i k_d O_d max(N.L,0) + I_s,i k_s O_s S_i)
// with S_i = max(R.V,0)^n, R = 2(N.L)N - L (or Blinn's max(N.H,0)^n), S_i = 0 where N.L <= 0,
// and f_att = min(1, 1/(a + b d + c d^2)). The result is clamped to [0,1] per channel.
// Written once over a lane type (lanes.h) and instantiated for one lane and for 4, 8 and 16, so
// the SIMD paths equal the scalar one.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/scene/light.h"
#include "shadelab/scene/material.h"
#include "shadelab/scene/scene.h"
#include "shadelab/shading/lanes.h"

namespace shadelab {

// A light moved to eye space, with what the model needs precomputed.
struct EyeLight {
    LightKind kind = LightKind::Point;
    Vec3 positionView;       // point and spot
    Vec3 towardLightView;    // directional: unit vector from the surface toward the light
    Vec3 spotDirectionView;  // spot: unit direction the light travels
    Vec3 diffuse, specular;
    Vec3 attenuation{1, 0, 0};
    float cosSpotCutoff = 0.0f;
    float spotExponent = 0.0f;
};

EyeLight toEyeSpace(const Light& light, const Mat4& viewFromWorld);

// Everything the model needs besides the surface point: fixed for a whole draw.
struct LightingSetup {
    Vec3 ambient;  // I_a
    std::vector<EyeLight> lights;
    SpecularModel specularModel = SpecularModel::Phong;
    TermMask terms;
};

// How a point or spot light's attenuation is evaluated: Constant for the default (1, 0, 0), the
// same factor for every point, without the distance and a division per lane; Usual for a > 0 and
// b, c >= 0, whose denominator is positive (with a >= 1 its inverse is at most 1, so the tests of
// attenuationFactorLanes fall away; ClampedUsual keeps the min for a < 1); General otherwise.
enum class Falloff : std::uint8_t { Constant, Usual, ClampedUsual, General };

// One light with the material's colours folded in, and its attenuation classified.
struct PreparedLight {
    LightKind kind = LightKind::Point;
    Falloff falloff = Falloff::Constant;
    Vec3 positionView;       // point and spot
    Vec3 towardLightView;    // directional
    Vec3 spotDirectionView;  // spot
    Vec3 attenuation{1, 0, 0};
    float constantFactor = 1.0f;  // Falloff::Constant's f_att
    float cosSpotCutoff = 0.0f;
    float spotExponent = 0.0f;
    Vec3 diffuse, specular;  // I_d O_d and I_s O_s
};

// A LightingSetup and a Material as the model evaluates them: everything that does not depend on
// the point, computed once per draw, so that no product, test or conversion is redone for every
// group of lanes and every light.
struct PreparedLighting {
    Vec3 base;  // E + I_a k_a O_d, as the terms ask
    float kd = 0, ks = 0, shininess = 0;
    int wholeShininess = -1;  // the shininess when lanes::isSquaringExponent holds, else -1
    bool diffuse = true, specular = true, phongSpecular = true;
    std::vector<PreparedLight> lights;
};

PreparedLighting prepareLighting(const LightingSetup& setup, const Material& m);

// f_att = min(1, 1/(a + b d + c d^2)); a non-positive denominator means no attenuation.
template <class F>
inline F attenuationFactorLanes(Vec3 abc, F distance) {
    using namespace lanes;
    F denom = splat<F>(abc.x) + splat<F>(abc.y) * distance + splat<F>(abc.z) * distance * distance;
    return select(denom > splat<F>(0.0f), minOf(splat<F>(1.0f), splat<F>(1.0f) / denom),
                  splat<F>(1.0f));
}

inline float attenuationFactor(Vec3 abc, float distance) {
    return attenuationFactorLanes<float>(abc, distance);
}

// A point, vector or colour in one lane or eight.
template <class F>
struct Vec3Lanes {
    F x, y, z;
};

namespace detail {

template <class F>
inline Vec3Lanes<F> splat3(Vec3 v) {
    return {lanes::splat<F>(v.x), lanes::splat<F>(v.y), lanes::splat<F>(v.z)};
}
template <class F>
inline F dotLanes(const Vec3Lanes<F>& a, const Vec3Lanes<F>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class F>
inline Vec3Lanes<F> addLanes(const Vec3Lanes<F>& a, const Vec3Lanes<F>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class F>
inline Vec3Lanes<F> scaleLanes(const Vec3Lanes<F>& a, F s) {
    return {a.x * s, a.y * s, a.z * s};
}

}  // namespace detail

// 1 / sqrt(sq) for sq = |a|^2, or zero where the vector is unusable: |a| zero, below 2^-63
// (sq subnormal) or not finite. Three Newton steps from the classic integer estimate, in
// multiplications and subtractions only, which every instruction set rounds alike, as it would a
// square root and a division; but those two are slow in sixteen lanes, where multiplications
// cost no more than in eight. As accurate as a square root and a division: within 2^-22 of each
// component of the unit vector, and exact for easy ones such as (0, 0, 2) (the test in
// tests/shading/illumination_test.cpp).
template <class F>
inline F inverseLengthOrZeroLanes(F sq) {
    using namespace lanes;
    const auto usable = both(sq >= splat<F>(0x1p-126f), sq <= splat<F>(3.40282347e38f));
    const F halfSq = splat<F>(0.5f) * sq, half = splat<F>(0.5f), threeHalves = splat<F>(1.5f);
    F y = floatFromBits(IntOf<F>{} + 0x5f375a86 - (bitsOf(sq) >> 1));
    y = y * (threeHalves - halfSq * y * y);
    y = y * (threeHalves - halfSq * y * y);
    // The last step as a small correction added to y: 1.5 - halfSq y^2 is a float near 1, whose
    // rounding would leave y a unit in the last place off (a unit vector of 0.99999994).
    y = y + y * (half - halfSq * y * y);
    return select(usable, y, splat<F>(0.0f));
}

// a / |a|, or zero where inverseLengthOrZeroLanes finds a unusable.
template <class F>
inline Vec3Lanes<F> normalizeOrZeroLanes(const Vec3Lanes<F>& a) {
    using namespace lanes;
    const F inverse = inverseLengthOrZeroLanes(detail::dotLanes(a, a));
    // (Multiplied, then selected: a component may be infinite where its square overflowed.)
    const auto usable = inverse > splat<F>(0.0f);
    const F zero = splat<F>(0.0f);
    return {select(usable, a.x * inverse, zero), select(usable, a.y * inverse, zero),
            select(usable, a.z * inverse, zero)};
}

// The normal the shaders light, from an unnormalised one: the same operations as the SIMD
// kernel's own normalisation, so that the scalar and batched paths agree bit for bit.
inline Vec3 normalizeForShading(Vec3 a) {
    Vec3Lanes<float> n = normalizeOrZeroLanes<float>({a.x, a.y, a.z});
    return {n.x, n.y, n.z};
}

namespace detail {

template <LightKind kKind>
using LightKindTag = std::integral_constant<LightKind, kKind>;
template <Falloff kFalloff>
using FalloffTag = std::integral_constant<Falloff, kFalloff>;

// body(kind, falloff) with the light's kind and attenuation class as compile-time tags (a
// directional light has no attenuation: Constant, with f_att 1).
template <class Body>
__attribute__((always_inline)) inline void withLightClass(const PreparedLight& light, Body&& body) {
    auto withFalloff = [&](auto kind) {
        switch (light.falloff) {
            case Falloff::Constant:
                return body(kind, FalloffTag<Falloff::Constant>{});
            case Falloff::Usual:
                return body(kind, FalloffTag<Falloff::Usual>{});
            case Falloff::ClampedUsual:
                return body(kind, FalloffTag<Falloff::ClampedUsual>{});
            case Falloff::General:
                break;
        }
        return body(kind, FalloffTag<Falloff::General>{});
    };
    switch (light.kind) {
        case LightKind::Directional:
            return body(LightKindTag<LightKind::Directional>{}, FalloffTag<Falloff::Constant>{});
        case LightKind::Spot:
            return withFalloff(LightKindTag<LightKind::Spot>{});
        case LightKind::Point:
            break;
    }
    return withFalloff(LightKindTag<LightKind::Point>{});
}

// body(power) with power(x) = x^n for the shininess, chosen once per light rather than once per
// group of lanes (lanes::withWholeExponent for a whole shininess).
template <class F, class Body>
__attribute__((always_inline)) inline void withSpecularPower(const PreparedLighting& prepared,
                                                             Body&& body) {
    if (prepared.wholeShininess >= 0)
        return lanes::withWholeExponent<F>(static_cast<unsigned>(prepared.wholeShininess), body);
    const F exponent = lanes::splat<F>(prepared.shininess);
    return body([exponent](F x) { return lanes::powNonNegative(x, exponent); });
}

}  // namespace detail

// Radiance leaving each positionView[g] along -positionView[g], for G groups of one lane or
// several. normalView must be unit length, or zero for "no usable normal" (then only the
// emission and ambient terms remain). Every lane computes every term; lanes a term does not reach
// add nothing.
//
// Light by light over all G groups: each light's kind, attenuation class and power are decided
// once for the G groups (the group loops have no tests), its constants broadcast once, and the G
// groups are independent chains of long-latency operations that the CPU overlaps. Each lane's
// operations, and the order its lights are added in, are the same for every G, so every G gives
// the same bits.
//
// kObjectColour: the object colour O_d per point (objectColour[g]), for a mesh with colours;
// prepared is then the material's with O_d = 1 and no emission (its base the ambient term
// alone), and emission the emission term (coloured_shaders.h).
template <class F, int G, bool kObjectColour = false>
inline void evaluateIlluminationGroups(const PreparedLighting& prepared,
                                       const Vec3Lanes<F> (&positionView)[G],
                                       const Vec3Lanes<F> (&normalView)[G],
                                       Vec3Lanes<F> (&colour)[G],
                                       const Vec3Lanes<F>* objectColour = nullptr,
                                       Vec3 emission = {}) {
    using namespace lanes;
    using detail::dotLanes;
    using Mask = MaskOf<F>;
    const F zero = splat<F>(0.0f);
    const bool phongSpecular = prepared.phongSpecular;
    Vec3Lanes<F> toViewer[G];
    F nDotV[G];
    for (int g = 0; g < G; ++g) {
        if constexpr (kObjectColour) {
            const Vec3Lanes<F> e = detail::splat3<F>(emission),
                               a = detail::splat3<F>(prepared.base);
            const Vec3Lanes<F>& od = objectColour[g];
            colour[g] = {e.x + a.x * od.x, e.y + a.y * od.y, e.z + a.z * od.z};
        } else {
            colour[g] = detail::splat3<F>(prepared.base);
        }
        toViewer[g] = normalizeOrZeroLanes(
            Vec3Lanes<F>{-positionView[g].x, -positionView[g].y, -positionView[g].z});
        // R.V = (2 (N.L) N - L).V = 2 (N.L) (N.V) - L.V: N.V once per point instead of R per
        // light.
        nDotV[g] = phongSpecular ? dotLanes(normalView[g], toViewer[g]) : zero;
    }
    // One light's weights of its diffuse and specular colours, (k_d N.L f_att, k_s S f_att), zero
    // in lanes the light does not reach; the specular's power is taken in a pass of its own.
    F diffuseWeight[G], attenuation[G], cosAlpha[G];
    Mask active[G];
    for (const PreparedLight& light : prepared.lights) {
        detail::withLightClass(light, [&](auto kindTag, auto falloffTag) {
            constexpr LightKind kKind = decltype(kindTag)::value;
            constexpr Falloff kFalloff = decltype(falloffTag)::value;
            const Vec3Lanes<F> position = detail::splat3<F>(light.positionView);
            const Vec3 abc = light.attenuation;
            for (int g = 0; g < G; ++g) {
                // N.L and L.V, L the unit vector toward the light; L itself only where Blinn's
                // half vector or a spot's cone needs it.
                F nDotL, lDotV = zero;
                Vec3Lanes<F> toLight;
                F fatt = splat<F>(1.0f);
                Mask reached = zero == zero;
                if constexpr (kKind == LightKind::Directional) {
                    toLight = detail::splat3<F>(light.towardLightView);
                    nDotL = dotLanes(normalView[g], toLight);
                    if (phongSpecular) lDotV = dotLanes(toLight, toViewer[g]);
                } else {
                    const Vec3Lanes<F> d{position.x - positionView[g].x,
                                         position.y - positionView[g].y,
                                         position.z - positionView[g].z};
                    const F squaredDistance = dotLanes(d, d);
                    const F inverseDistance = inverseLengthOrZeroLanes(squaredDistance);
                    // The dot products with d itself, each scaled once: fewer multiplications
                    // than normalising d first. Where d is unusable (the point at the light),
                    // N.L is zero and the light does not reach it.
                    nDotL = dotLanes(normalView[g], d) * inverseDistance;
                    if (phongSpecular) lDotV = dotLanes(d, toViewer[g]) * inverseDistance;
                    if (!phongSpecular || kKind == LightKind::Spot)
                        toLight = detail::scaleLanes(d, inverseDistance);
                    const F distance = squaredDistance * inverseDistance;
                    if constexpr (kFalloff == Falloff::Constant) {
                        fatt = splat<F>(light.constantFactor);
                    } else if constexpr (kFalloff != Falloff::General) {
                        // a > 0 and b, c >= 0: a positive denominator (see Falloff).
                        F denom = splat<F>(abc.x) + splat<F>(abc.y) * distance +
                                  splat<F>(abc.z) * distance * distance;
                        fatt = splat<F>(1.0f) / denom;
                        if constexpr (kFalloff == Falloff::ClampedUsual)
                            fatt = minOf(splat<F>(1.0f), fatt);
                    } else {
                        fatt = attenuationFactorLanes(abc, distance);
                    }
                    if constexpr (kKind == LightKind::Spot) {
                        // OpenGL's spot: full cone test on the angle, then a power falloff.
                        F cosAngle = dotLanes(Vec3Lanes<F>{-toLight.x, -toLight.y, -toLight.z},
                                              detail::splat3<F>(light.spotDirectionView));
                        reached = cosAngle >= splat<F>(light.cosSpotCutoff);
                        if (light.spotExponent != 0.0f)
                            fatt = fatt * powOfExponent(maxOf(cosAngle, zero), light.spotExponent);
                    }
                }
                // Light behind the surface: no diffuse, no specular.
                active[g] = both(reached, nDotL > zero);
                attenuation[g] = fatt;
                diffuseWeight[g] =
                    prepared.diffuse ? select(active[g], splat<F>(prepared.kd) * nDotL * fatt, zero)
                                     : zero;
                if (!prepared.specular) continue;
                F c;
                if (phongSpecular)
                    c = splat<F>(2.0f) * nDotL * nDotV[g] - lDotV;
                else
                    c = dotLanes(normalView[g],
                                 normalizeOrZeroLanes(detail::addLanes(toLight, toViewer[g])));
                cosAlpha[g] = maxOf(c, zero);
            }
        });
        F specularWeight[G];
        for (int g = 0; g < G; ++g) specularWeight[g] = zero;
        if (prepared.specular)
            detail::withSpecularPower<F>(prepared, [&](auto power) {
                const F ks = splat<F>(prepared.ks);
                for (int g = 0; g < G; ++g)
                    specularWeight[g] =
                        select(active[g], ks * power(cosAlpha[g]) * attenuation[g], zero);
            });
        const Vec3 d = light.diffuse, sp = light.specular;
        const Vec3Lanes<F> diffuse = detail::splat3<F>(d), specular = detail::splat3<F>(sp);
        for (int g = 0; g < G; ++g) {
            Vec3Lanes<F>& c = colour[g];
            if constexpr (kObjectColour) {
                const Vec3Lanes<F>& od = objectColour[g];
                c.x = c.x + diffuse.x * od.x * diffuseWeight[g] + specular.x * specularWeight[g];
                c.y = c.y + diffuse.y * od.y * diffuseWeight[g] + specular.y * specularWeight[g];
                c.z = c.z + diffuse.z * od.z * diffuseWeight[g] + specular.z * specularWeight[g];
                continue;
            }
            c.x = c.x + diffuse.x * diffuseWeight[g] + specular.x * specularWeight[g];
            c.y = c.y + diffuse.y * diffuseWeight[g] + specular.y * specularWeight[g];
            c.z = c.z + diffuse.z * diffuseWeight[g] + specular.z * specularWeight[g];
        }
    }
    auto clamp01 = [&](F v) {
        return select(v < zero, zero, select(splat<F>(1.0f) < v, splat<F>(1.0f), v));
    };
    for (int g = 0; g < G; ++g)
        colour[g] = {clamp01(colour[g].x), clamp01(colour[g].y), clamp01(colour[g].z)};
}

// The model at one point: evaluateIlluminationGroups' one-group, one-lane case (the scalar path
// the reference pipeline and the shaders' own stages use).
inline Vec3 evaluateIllumination(const PreparedLighting& prepared, Vec3 positionView,
                                 Vec3 normalView) {
    const Vec3Lanes<float> position[1] = {{positionView.x, positionView.y, positionView.z}};
    const Vec3Lanes<float> normal[1] = {{normalView.x, normalView.y, normalView.z}};
    Vec3Lanes<float> colour[1];
    evaluateIlluminationGroups<float, 1>(prepared, position, normal, colour);
    return {colour[0].x, colour[0].y, colour[0].z};
}

// The model at one point with its own object colour: prepared has O_d = 1 and no emission,
// emission is the emission term (coloured_shaders.h's ColouredLighting).
inline Vec3 evaluateIlluminationWithColour(const PreparedLighting& prepared, Vec3 emission,
                                           Vec3 objectColour, Vec3 positionView, Vec3 normalView) {
    const Vec3Lanes<float> position[1] = {{positionView.x, positionView.y, positionView.z}};
    const Vec3Lanes<float> normal[1] = {{normalView.x, normalView.y, normalView.z}};
    const Vec3Lanes<float> od[1] = {{objectColour.x, objectColour.y, objectColour.z}};
    Vec3Lanes<float> colour[1];
    evaluateIlluminationGroups<float, 1, true>(prepared, position, normal, colour, od, emission);
    return {colour[0].x, colour[0].y, colour[0].z};
}

// The same from the setup and material themselves (prepared for this one point).
inline Vec3 evaluateIllumination(const LightingSetup& setup, const Material& m, Vec3 positionView,
                                 Vec3 normalView) {
    return evaluateIllumination(prepareLighting(setup, m), positionView, normalView);
}

}  // namespace shadelab
