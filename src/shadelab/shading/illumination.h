// The classic local illumination model, evaluated at one point in eye space (viewer at the
// origin). Per RGB channel:
//   I = E + I_a k_a O_d + sum_i f_att,i spot_i (I_d,i k_d O_d max(N.L,0) + I_s,i k_s O_s S_i)
// with S_i = max(R.V,0)^n, R = 2(N.L)N - L (or Blinn's max(N.H,0)^n), S_i = 0 where N.L <= 0,
// and f_att = min(1, 1/(a + b d + c d^2)). The result is clamped to [0,1] per channel.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/scene/light.h"
#include "shadelab/scene/material.h"
#include "shadelab/scene/scene.h"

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

// f_att = min(1, 1/(a + b d + c d^2)); a non-positive denominator means no attenuation.
inline float attenuationFactor(Vec3 abc, float distance) {
    float denom = abc.x + abc.y * distance + abc.z * distance * distance;
    if (!(denom > 0.0f)) return 1.0f;
    return std::min(1.0f, 1.0f / denom);
}

// Radiance leaving positionView along -positionView. normalView must be unit length, or zero
// for "no usable normal" (then only the emission and ambient terms remain).
inline Vec3 evaluateIllumination(const LightingSetup& setup, const Material& m, Vec3 positionView,
                                 Vec3 normalView) {
    Vec3 result{};
    if (setup.terms.emission) result += m.emission;
    if (setup.terms.ambient) result += setup.ambient * m.color * m.ka;
    Vec3 toViewer = normalizeOrZero(-positionView);
    for (const EyeLight& light : setup.lights) {
        Vec3 toLight;
        float fatt = 1.0f;
        if (light.kind == LightKind::Directional) {
            toLight = light.towardLightView;
        } else {
            Vec3 d = light.positionView - positionView;
            float distance = length(d);
            toLight = normalizeOrZero(d);
            fatt = attenuationFactor(light.attenuation, distance);
            if (light.kind == LightKind::Spot) {
                // OpenGL's spot: full cone test on the angle, then a power falloff.
                float cosAngle = dot(-toLight, light.spotDirectionView);
                if (cosAngle < light.cosSpotCutoff) continue;
                fatt *= light.spotExponent == 0.0f
                            ? 1.0f
                            : std::pow(std::max(cosAngle, 0.0f), light.spotExponent);
            }
        }
        float nDotL = dot(normalView, toLight);
        if (!(nDotL > 0.0f)) continue;  // light behind the surface: no diffuse, no specular
        Vec3 contribution{};
        if (setup.terms.diffuse) contribution += light.diffuse * m.color * (m.kd * nDotL);
        if (setup.terms.specular) {
            float cosAlpha;
            if (setup.specularModel == SpecularModel::Blinn) {
                cosAlpha = dot(normalView, normalizeOrZero(toLight + toViewer));
            } else {
                Vec3 reflected = normalView * (2.0f * nDotL) - toLight;
                cosAlpha = dot(reflected, toViewer);
            }
            float s = std::pow(std::max(cosAlpha, 0.0f), m.shininess);
            contribution += light.specular * m.specularColor * (m.ks * s);
        }
        result += contribution * fatt;
    }
    return {std::clamp(result.x, 0.0f, 1.0f), std::clamp(result.y, 0.0f, 1.0f),
            std::clamp(result.z, 0.0f, 1.0f)};
}

}  // namespace shadelab
