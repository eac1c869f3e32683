// Material: the reflection coefficients of the classic local illumination model.
#pragma once

#include <cstdint>
#include <string_view>

#include "shadelab/core/vec_math.h"

namespace shadelab {

struct Material {
    float ka = 0.1f;              // ambient reflection coefficient k_a
    float kd = 0.7f;              // diffuse reflection coefficient k_d
    float ks = 0.5f;              // specular reflection coefficient k_s
    float shininess = 32.0f;      // specular exponent n
    Vec3 color{1, 1, 1};          // object (diffuse) colour O_d, linear RGB
    Vec3 specularColor{1, 1, 1};  // specular colour O_s, linear RGB
    Vec3 emission{0, 0, 0};       // emitted radiance, added unlit (OpenGL's GL_EMISSION)

    // Which fields the command line, scene file or viewer set (setParam marks them): those win
    // over a mesh file's own materials and colours (render/material_groups.h).
    static constexpr std::uint8_t kGivenKd = 1, kGivenKs = 2, kGivenShininess = 4, kGivenColor = 8,
                                  kGivenSpecularColor = 16, kGivenEmission = 32;
    std::uint8_t given = 0;
};

// The kGiven bit of a material row's scene-file key, 0 for one a file's material has no value
// for (ka).
constexpr std::uint8_t givenBitOfKey(std::string_view key) {
    return key == "kd"               ? Material::kGivenKd
           : key == "ks"             ? Material::kGivenKs
           : key == "shininess"      ? Material::kGivenShininess
           : key == "color"          ? Material::kGivenColor
           : key == "specular_color" ? Material::kGivenSpecularColor
           : key == "emission"       ? Material::kGivenEmission
                                     : 0;
}

}  // namespace shadelab
