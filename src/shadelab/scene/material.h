// Material: the reflection coefficients of the classic local illumination model.
#pragma once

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
};

}  // namespace shadelab
