// The reference renderer's shader programs and uniforms. The GLSL lives in shaders/*.glsl and is
// embedded at build time (embed_glsl.cmake writes gl_reference/glsl_sources.h), so that the
// programs never read the source tree.
#include "gl_reference/gl_program.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gl_reference/glsl_sources.h"

namespace shadelab::detail {
namespace {

GLuint compileShader(GLenum stage, const std::string& source, std::string& why) {
    GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    why = std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
          " shader does not compile: " + log;
    glDeleteShader(shader);
    return 0;
}

int lightKindCode(LightKind kind) {  // kPoint, kDirectional, kSpot of the GLSL
    return kind == LightKind::Point ? 0 : kind == LightKind::Directional ? 1 : 2;
}

GLint uniform(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

}  // namespace

// The program for a shading mode, an interpolation and a list of light kinds (compiled in).
GLuint buildProgram(GlContext& c, ShadingMode mode, Interpolation interpolation,
                    const std::vector<Light>& lights, std::string& why) {
    std::string kinds;
    for (const Light& light : lights)
        kinds += (kinds.empty() ? "" : ",") + std::to_string(lightKindCode(light.kind));
    std::string key = std::to_string(static_cast<int>(mode)) + " " +
                      std::to_string(static_cast<int>(interpolation)) + " " + kinds;
    if (auto found = c.programs.find(key); found != c.programs.end()) return found->second;

    bool screen = interpolation == Interpolation::Screen && mode != ShadingMode::Flat;
    if (screen && !c.hasNoperspective) {
        why = "screen-space interpolation needs noperspective varyings, which this GLES lacks";
        return 0;
    }
    std::string prelude = c.gles ? "#version 300 es\n" : "#version 330 core\n";
    if (c.gles && screen)
        prelude += "#extension GL_NV_shader_noperspective_interpolation : require\n";
    if (c.gles) prelude += "precision highp float;\nprecision highp int;\n";
    prelude += "#define MAX_LIGHTS " + std::to_string(kMaxLights) + "\n";
    prelude += "#define SHADING " + std::to_string(static_cast<int>(mode)) + "\n";
    prelude += std::string("#define INTERP ") + (screen ? "noperspective" : "smooth") + "\n";
    prelude += "#define LIGHT_COUNT " + std::to_string(lights.size()) + "\n";
    prelude += "#define LIGHT_KINDS " + kinds + "\n";

    GLuint vertex = compileShader(GL_VERTEX_SHADER, prelude + kLightingGlsl + kVertexGlsl, why);
    if (vertex == 0) return 0;
    GLuint fragment =
        compileShader(GL_FRAGMENT_SHADER, prelude + kLightingGlsl + kFragmentGlsl, why);
    if (fragment == 0) {
        glDeleteShader(vertex);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        why = std::string("shader program does not link: ") + log;
        glDeleteProgram(program);
        return 0;
    }
    c.programs[key] = program;
    return program;
}

void setLightUniforms(GLuint program, const Scene& scene, const Mat4& viewFromWorld) {
    int count = static_cast<int>(scene.lights.size());
    for (int i = 0; i < count; ++i) {
        const Light& light = scene.lights[static_cast<std::size_t>(i)];
        auto name = [i](const char* array) {
            return std::string(array) + "[" + std::to_string(i) + "]";
        };
        // Lights are given in world space; the model is evaluated in eye space, so positions
        // move as points (w = 1) and directions as directions (w = 0).
        // (space = camera: given in eye space already.)
        const Mat4 viewFromLight = light.space == LightSpace::Camera ? Mat4{} : viewFromWorld;
        Vec3 positionView = transformPoint(viewFromLight, light.position);
        Vec3 directionView = normalizeOrZero(transformDirection(viewFromLight, light.direction));
        glUniform3f(uniform(program, name("uLightPosition").c_str()), positionView.x,
                    positionView.y, positionView.z);
        glUniform3f(uniform(program, name("uLightDirection").c_str()), directionView.x,
                    directionView.y, directionView.z);
        glUniform3f(uniform(program, name("uLightDiffuse").c_str()), light.diffuse.x,
                    light.diffuse.y, light.diffuse.z);
        glUniform3f(uniform(program, name("uLightSpecular").c_str()), light.specular.x,
                    light.specular.y, light.specular.z);
        glUniform3f(uniform(program, name("uLightAttenuation").c_str()), light.attenuation.x,
                    light.attenuation.y, light.attenuation.z);
        glUniform1f(uniform(program, name("uSpotCosCutoff").c_str()),
                    std::cos(radians(light.spotCutoffDeg)));
        glUniform1f(uniform(program, name("uSpotExponent").c_str()), light.spotExponent);
    }
}

void setMaterialUniforms(GLuint program, const Scene& scene, const Material& m) {
    const TermMask& terms = scene.options.terms;
    auto on = [](bool b) { return b ? 1.0f : 0.0f; };
    glUniform3f(uniform(program, "uAmbient"), scene.ambient.x, scene.ambient.y, scene.ambient.z);
    glUniform1f(uniform(program, "uKa"), m.ka);
    glUniform1f(uniform(program, "uKd"), m.kd);
    glUniform1f(uniform(program, "uKs"), m.ks);
    glUniform1f(uniform(program, "uShininess"), m.shininess);
    glUniform3f(uniform(program, "uColor"), m.color.x, m.color.y, m.color.z);
    glUniform3f(uniform(program, "uSpecularColor"), m.specularColor.x, m.specularColor.y,
                m.specularColor.z);
    glUniform3f(uniform(program, "uEmission"), m.emission.x, m.emission.y, m.emission.z);
    glUniform4f(uniform(program, "uTerms"), on(terms.emission), on(terms.ambient),
                on(terms.diffuse), on(terms.specular));
    glUniform1i(uniform(program, "uBlinn"), scene.options.specular == SpecularModel::Blinn);
    glUniform1i(uniform(program, "uTwoSided"), scene.options.twoSided);
}

void setMatrixUniforms(GLuint program, const Mat4& viewFromObject, const Mat4& clipFromView) {
    Mat4 normal = normalMatrix(viewFromObject);
    float normal3[9];
    for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 3; ++row) normal3[column * 3 + row] = normal.at(row, column);
    // Mat4 is column-major like GL, so no transpose.
    glUniformMatrix4fv(uniform(program, "uViewFromObject"), 1, GL_FALSE, &viewFromObject.m[0][0]);
    glUniformMatrix4fv(uniform(program, "uClipFromView"), 1, GL_FALSE, &clipFromView.m[0][0]);
    glUniformMatrix3fv(uniform(program, "uNormalViewFromObject"), 1, GL_FALSE, normal3);
}

}  // namespace shadelab::detail
