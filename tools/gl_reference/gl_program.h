// The reference renderer's shader programs: the GLSL of shaders/ compiled for a shading mode,
// an interpolation and the scene's light kinds, and the uniforms a draw sets. Internal to
// tools/gl_reference/.
#pragma once

#include <string>
#include <vector>

#include "gl_reference/gl_context.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/scene/scene.h"

namespace shadelab::detail {

constexpr int kMaxLights = 16;  // the size of the GLSL light arrays (MAX_LIGHTS there)

// The program for a shading mode, an interpolation and a list of light kinds (compiled in),
// built once and kept in c.programs. 0 with the reason in why when it cannot be built.
GLuint buildProgram(GlContext& c, ShadingMode mode, Interpolation interpolation,
                    const std::vector<Light>& lights, std::string& why);

// The scene's lights (at most kMaxLights), moved into eye space by viewFromWorld.
void setLightUniforms(GLuint program, const Scene& scene, const Mat4& viewFromWorld);
// The material, the scene's ambient light, term mask, specular model and two-sided lighting.
void setMaterialUniforms(GLuint program, const Scene& scene, const Material& m);
// The object's matrices and its normal matrix.
void setMatrixUniforms(GLuint program, const Mat4& viewFromObject, const Mat4& clipFromView);

}  // namespace shadelab::detail
