// The classic local illumination model, evaluated at one point in eye space (viewer at the
// origin). Per RGB channel:
//   I = E + I_a k_a O_d + sum_i f_att,i spot_i (I_d,i k_d O_d max(N.L,0) + I_s,i k_s O_s S_i)
// with S_i = max(R.V,0)^n, R = 2(N.L)N - L (or Blinn's max(N.H,0)^n), S_i = 0 where N.L <= 0,
// and f_att = min(1, 1/(a + b d + c d^2)). The result is clamped to [0,1] per channel.
// Written once for one lane and for eight (lanes.h), so the SIMD path equals the scalar one.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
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
// the point, computed once per draw. Evaluating from it instead of from the setup and material
// (their products, tests and conversions redone for every group of lanes and every light) cut the
// batch kernel's instructions by a fifth.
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

// a / |a|, or zero where |a| is zero or not finite, lane by lane. One division and three
// multiplications rather than three divisions: the model normalises six vectors per pixel with
// four lights, and divisions are its slowest instructions.
template <class F>
inline Vec3Lanes<F> normalizeOrZeroLanes(const Vec3Lanes<F>& a) {
    using namespace lanes;
    F len = squareRoot(detail::dotLanes(a, a));
    auto usable = both(len > splat<F>(0.0f), len <= splat<F>(3.40282347e38f));
    const F zero = splat<F>(0.0f);
    F inverse = splat<F>(1.0f) / len;
    return {select(usable, a.x * inverse, zero), select(usable, a.y * inverse, zero),
            select(usable, a.z * inverse, zero)};
}

// The normal the shaders light, from an unnormalised one: the same operations as the SIMD
// kernel's own normalisation, so that the scalar and batched paths agree bit for bit.
inline Vec3 normalizeForShading(Vec3 a) {
    Vec3Lanes<float> n = normalizeOrZeroLanes<float>({a.x, a.y, a.z});
    return {n.x, n.y, n.z};
}

// Radiance leaving positionView along -positionView, for one lane or eight. normalView must be
// unit length, or zero for "no usable normal" (then only the emission and ambient terms
// remain). Every lane computes every term; lanes a term does not reach add nothing.
template <class F>
inline Vec3Lanes<F> evaluateIlluminationLanes(const PreparedLighting& prepared,
                                              const Vec3Lanes<F>& positionView,
                                              const Vec3Lanes<F>& normalView) {
    using namespace lanes;
    using detail::dotLanes;
    const F zero = splat<F>(0.0f);
    Vec3Lanes<F> result = detail::splat3<F>(prepared.base);
    Vec3Lanes<F> toViewer =
        normalizeOrZeroLanes(Vec3Lanes<F>{-positionView.x, -positionView.y, -positionView.z});
    const bool phongSpecular = prepared.phongSpecular;
    // R.V = (2 (N.L) N - L).V = 2 (N.L) (N.V) - L.V: N.V once per point instead of R per light.
    const F nDotV = phongSpecular ? dotLanes(normalView, toViewer) : zero;
    // One light's weights of its diffuse and specular colours: (k_d N.L f_att, k_s S f_att), zero
    // in lanes the light does not reach.
    struct Weights {
        F diffuse, specular;
    };
    auto lightWeights = [&](const PreparedLight& light) {
        Vec3Lanes<F> toLight;
        F fatt = splat<F>(1.0f);
        MaskOf<F> active = zero == zero;
        if (light.kind == LightKind::Directional) {
            toLight = detail::splat3<F>(light.towardLightView);
        } else {
            Vec3Lanes<F> d{splat<F>(light.positionView.x) - positionView.x,
                           splat<F>(light.positionView.y) - positionView.y,
                           splat<F>(light.positionView.z) - positionView.z};
            const Vec3 abc = light.attenuation;
            toLight = normalizeOrZeroLanes(d);
            if (light.falloff == Falloff::Constant) {
                fatt = splat<F>(light.constantFactor);
            } else if (light.falloff != Falloff::General) {
                F distance = squareRoot(dotLanes(d, d));
                F denom = splat<F>(abc.x) + splat<F>(abc.y) * distance +
                          splat<F>(abc.z) * distance * distance;
                fatt = splat<F>(1.0f) / denom;
                if (light.falloff == Falloff::ClampedUsual) fatt = minOf(splat<F>(1.0f), fatt);
            } else {
                fatt = attenuationFactorLanes(abc, squareRoot(dotLanes(d, d)));
            }
            if (light.kind == LightKind::Spot) {
                // OpenGL's spot: full cone test on the angle, then a power falloff.
                F cosAngle = dotLanes(Vec3Lanes<F>{-toLight.x, -toLight.y, -toLight.z},
                                      detail::splat3<F>(light.spotDirectionView));
                active = cosAngle >= splat<F>(light.cosSpotCutoff);
                if (light.spotExponent != 0.0f)
                    fatt = fatt * powOfExponent(maxOf(cosAngle, zero), light.spotExponent);
            }
        }
        F nDotL = dotLanes(normalView, toLight);
        active = both(active, nDotL > zero);  // light behind the surface: no diffuse, no specular
        Weights w{zero, zero};
        if (prepared.diffuse)
            w.diffuse = select(active, splat<F>(prepared.kd) * nDotL * fatt, zero);
        if (prepared.specular) {
            F cosAlpha;
            if (phongSpecular)
                cosAlpha = splat<F>(2.0f) * nDotL * nDotV - dotLanes(toLight, toViewer);
            else
                cosAlpha =
                    dotLanes(normalView, normalizeOrZeroLanes(detail::addLanes(toLight, toViewer)));
            const F x = maxOf(cosAlpha, zero);
            F s = prepared.wholeShininess >= 0
                      ? powOfWholeExponent(x, static_cast<unsigned>(prepared.wholeShininess))
                      : powNonNegative(x, splat<F>(prepared.shininess));
            w.specular = select(active, splat<F>(prepared.ks) * s * fatt, zero);
        }
        return w;
    };
    auto addLight = [&](const PreparedLight& light, const Weights& w) {
        const Vec3 d = light.diffuse, sp = light.specular;
        result.x = result.x + splat<F>(d.x) * w.diffuse + splat<F>(sp.x) * w.specular;
        result.y = result.y + splat<F>(d.y) * w.diffuse + splat<F>(sp.y) * w.specular;
        result.z = result.z + splat<F>(d.z) * w.diffuse + splat<F>(sp.z) * w.specular;
    };
    // Four lights per step: their terms are independent chains of long-latency operations
    // (square roots, divisions, the power's multiplications) that the CPU can then overlap. They
    // are still added in the lights' order, so the sum rounds as one light at a time would.
    const PreparedLight* lights = prepared.lights.data();
    const std::size_t lightCount = prepared.lights.size();
    std::size_t next = 0;
    for (; next + 3 < lightCount; next += 4) {
        Weights w0 = lightWeights(lights[next]);
        Weights w1 = lightWeights(lights[next + 1]);
        Weights w2 = lightWeights(lights[next + 2]);
        Weights w3 = lightWeights(lights[next + 3]);
        addLight(lights[next], w0);
        addLight(lights[next + 1], w1);
        addLight(lights[next + 2], w2);
        addLight(lights[next + 3], w3);
    }
    for (; next + 1 < lightCount; next += 2) {
        Weights first = lightWeights(lights[next]);
        Weights second = lightWeights(lights[next + 1]);
        addLight(lights[next], first);
        addLight(lights[next + 1], second);
    }
    if (next < lightCount) addLight(lights[next], lightWeights(lights[next]));
    auto clamp01 = [&](F v) {
        return select(v < zero, zero, select(splat<F>(1.0f) < v, splat<F>(1.0f), v));
    };
    return {clamp01(result.x), clamp01(result.y), clamp01(result.z)};
}

inline Vec3 evaluateIllumination(const PreparedLighting& prepared, Vec3 positionView,
                                 Vec3 normalView) {
    Vec3Lanes<float> c =
        evaluateIlluminationLanes<float>(prepared, {positionView.x, positionView.y, positionView.z},
                                         {normalView.x, normalView.y, normalView.z});
    return {c.x, c.y, c.z};
}

// The same from the setup and material themselves (prepared for this one point).
inline Vec3 evaluateIllumination(const LightingSetup& setup, const Material& m, Vec3 positionView,
                                 Vec3 normalView) {
    return evaluateIllumination(prepareLighting(setup, m), positionView, normalView);
}

}  // namespace shadelab
