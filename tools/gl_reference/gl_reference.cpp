// OpenGL reference renderer: a display-less EGL context (Mesa's surfaceless or device platform),
// desktop GL 3.3 core (GLES 3.0 as a fallback), one framebuffer per uploaded scene, and the
// illumination model in GLSL. With a float framebuffer the final resolve (box filter, sRGB,
// 8-bit rounding) is done on the CPU exactly as Shadelab specifies it, so that only
// rasterization and shading are compared.
#include "gl_reference/gl_reference.h"

// libglvnd's libOpenGL exports every core entry point, so prototypes link directly and no loader
// is needed; the same dispatch serves a GLES context.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/render/renderer.h"

namespace shadelab {
namespace {

constexpr int kMaxLights = 16;  // the size of the GLSL light arrays (MAX_LIGHTS there)

// One context for the whole process: creating a context and compiling shaders costs more than a
// small render, and a test binary draws dozens of scenes.
struct GlContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;  // a 1x1 pbuffer only where surfaceless is unsupported
    bool gles = false;
    bool hasNoperspective = true;  // GLES needs GL_NV_shader_noperspective_interpolation
    std::string description;
    std::string error;                       // non-empty: the context could not be started
    std::map<std::string, GLuint> programs;  // by programKey()
};

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        bool startsWord = p == list || p[-1] == ' ';
        bool endsWord = p[n] == ' ' || p[n] == '\0';
        if (startsWord && endsWord) return true;
    }
    return false;
}

std::string eglErrorText(const char* what) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s failed (EGL error 0x%04X)", what,
                  static_cast<unsigned>(eglGetError()));
    return buffer;
}

// Creates a context on an initialised display: desktop GL 3.3 core first (it has noperspective
// varyings), then GLES 3.0.
bool createContext(GlContext& c, std::string& why) {
    const char* displayExtensions = eglQueryString(c.display, EGL_EXTENSIONS);
    bool configless = hasExtension(displayExtensions, "EGL_KHR_no_config_context") ||
                      hasExtension(displayExtensions, "EGL_MESA_configless_context");
    bool surfaceless = hasExtension(displayExtensions, "EGL_KHR_surfaceless_context");

    struct Attempt {
        EGLenum api;
        EGLint renderableBit;
        std::vector<EGLint> attributes;
    };
    const Attempt attempts[] = {
        {EGL_OPENGL_API,
         EGL_OPENGL_BIT,
         {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE}},
        {EGL_OPENGL_ES_API,
         EGL_OPENGL_ES3_BIT,
         {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE}},
    };
    for (const Attempt& attempt : attempts) {
        if (!eglBindAPI(attempt.api)) continue;
        EGLConfig config = nullptr;
        if (!configless || !surfaceless) {
            const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     attempt.renderableBit, EGL_NONE};
            EGLint count = 0;
            if (!eglChooseConfig(c.display, wanted, &config, 1, &count) || count == 0) {
                why = "no EGL config for the API";
                continue;
            }
        }
        c.context = eglCreateContext(c.display, config, EGL_NO_CONTEXT, attempt.attributes.data());
        if (c.context == EGL_NO_CONTEXT) {
            why = eglErrorText("eglCreateContext");
            continue;
        }
        if (!surfaceless) {
            const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            c.surface = eglCreatePbufferSurface(c.display, config, size);
        }
        if (eglMakeCurrent(c.display, c.surface, c.surface, c.context)) {
            c.gles = attempt.api == EGL_OPENGL_ES_API;
            return true;
        }
        why = eglErrorText("eglMakeCurrent");
        if (c.surface != EGL_NO_SURFACE) eglDestroySurface(c.display, c.surface);
        eglDestroyContext(c.display, c.context);
        c.surface = EGL_NO_SURFACE;
        c.context = EGL_NO_CONTEXT;
    }
    return false;
}

GlContext startContext(const OpenGLStartOptions& options) {
    GlContext c;
    // A reference must be the same everywhere: ask Mesa for llvmpipe even where a GPU exists
    // (without overriding a user who chose otherwise).
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    // An explicit thread count wins over the environment: the benchmark states what it ran.
    if (options.llvmpipeThreads > 0)
        setenv("LP_NUM_THREADS", std::to_string(options.llvmpipeThreads).c_str(), 1);

    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay == nullptr) {
        c.error = "EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)";
        return c;
    }

    // Candidate displays, none of which needs a window system: Mesa's surfaceless platform, then
    // each EGL device.
    std::vector<EGLDisplay> candidates;
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        candidates.push_back(
            getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (hasExtension(clientExtensions, "EGL_EXT_platform_device") && queryDevices != nullptr) {
        EGLDeviceEXT devices[8];
        EGLint deviceCount = 0;
        if (queryDevices(8, devices, &deviceCount))
            for (EGLint i = 0; i < deviceCount; ++i)
                candidates.push_back(
                    getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
    }

    std::string why =
        "no display-less EGL platform (EGL_MESA_platform_surfaceless or "
        "EGL_EXT_platform_device)";
    for (EGLDisplay display : candidates) {
        if (display == EGL_NO_DISPLAY) continue;
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            why = eglErrorText("eglInitialize");
            continue;
        }
        c.display = display;
        if (createContext(c, why)) {
            if (c.gles) {
                // Core GL has no single extension string (asking sets GL_INVALID_ENUM); GLES 3
                // still does.
                c.hasNoperspective =
                    hasExtension(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)),
                                 "GL_NV_shader_noperspective_interpolation");
            }
            c.description = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) +
                            ", " + reinterpret_cast<const char*>(glGetString(GL_RENDERER));
            return c;
        }
        eglTerminate(display);
        c.display = EGL_NO_DISPLAY;
    }
    c.error = "cannot start OpenGL through EGL: " + why;
    return c;
}

// The process's context, started at its first use with startOpenGL's options or the defaults.
struct ContextRegistry {
    bool started = false;
    OpenGLStartOptions options;
    GlContext context;
};

ContextRegistry& contextRegistry() {
    static ContextRegistry registry;
    return registry;
}

GlContext& glContext() {
    ContextRegistry& r = contextRegistry();
    if (!r.started) {
        r.context = startContext(r.options);
        r.started = true;
    }
    return r.context;
}

// The classic local illumination model, in eye space (viewer at the origin), per RGB channel:
//   I = emission + I_a k_a O_d
//       + sum_i f_att,i spot_i (I_d,i k_d O_d max(N.L, 0) + I_s,i k_s O_s S),
// S = max(R.V, 0)^n with R = 2 (N.L) N - L, or max(N.H, 0)^n (Blinn), and S = 0 where N.L <= 0.
// Written from the equations, not from Shadelab's code, so that the two can disagree.
constexpr const char* kLightingGlsl = R"glsl(
const int kMaxLights = MAX_LIGHTS;
const int kPoint = 0;
const int kDirectional = 1;
const int kSpot = 2;

// LIGHT_COUNT and LIGHT_KINDS (kPoint, kDirectional or kSpot per light) are compiled in, so
// that the light loop unrolls and each light's kind is known, as a renderer's shader generator
// would make it: no loop or branch on uniforms in the hot per-pixel code.
#if LIGHT_COUNT > 0
const int kLightKinds[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_KINDS);
#endif
uniform vec3 uLightPosition[kMaxLights];     // eye space
uniform vec3 uLightDirection[kMaxLights];    // eye space, unit, the way the light travels
uniform vec3 uLightDiffuse[kMaxLights];
uniform vec3 uLightSpecular[kMaxLights];
uniform vec3 uLightAttenuation[kMaxLights];  // (a, b, c)
uniform float uSpotCosCutoff[kMaxLights];
uniform float uSpotExponent[kMaxLights];

uniform vec3 uAmbient;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;
uniform vec3 uColor;
uniform vec3 uSpecularColor;
uniform vec3 uEmission;
uniform vec4 uTerms;  // emission, ambient, diffuse, specular: 1 on, 0 off
uniform bool uBlinn;
uniform bool uTwoSided;

// The zero vector stays zero (a degenerate normal must not become NaN).
vec3 normalizeOrZero(vec3 v) {
    float len = length(v);
    return len > 0.0 ? v / len : vec3(0.0);
}

// x^e with C's conventions: x^0 = 1 for every x (GLSL leaves pow(0, 0) undefined, and
// pow(x, e) for x <= 0).
float powSafe(float x, float e) {
    if (e == 0.0) return 1.0;
    return x > 0.0 ? pow(x, e) : 0.0;
}

vec3 shade(vec3 P, vec3 N) {
    vec3 colour = uTerms.x * uEmission + uTerms.y * uAmbient * uKa * uColor;
    vec3 V = normalizeOrZero(-P);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 L;
        float factor = 1.0;  // f_att * spot
        if (kLightKinds[i] == kDirectional) {
            L = -uLightDirection[i];
        } else {
            vec3 toLight = uLightPosition[i] - P;
            float d = length(toLight);
            L = normalizeOrZero(toLight);
            vec3 k = uLightAttenuation[i];
            // A non-positive denominator is no physical attenuation: treat it as none.
            float denominator = k.x + k.y * d + k.z * d * d;
            factor = denominator > 0.0 ? min(1.0, 1.0 / denominator) : 1.0;
            if (kLightKinds[i] == kSpot) {
                float cosAngle = dot(-L, uLightDirection[i]);
                factor *= cosAngle >= uSpotCosCutoff[i]
                              ? powSafe(max(cosAngle, 0.0), uSpotExponent[i]) : 0.0;
            }
        }
        float nDotL = dot(N, L);
        vec3 diffuse = uLightDiffuse[i] * uKd * uColor * max(nDotL, 0.0);
        float s = 0.0;
        if (nDotL > 0.0) {
            if (uBlinn) {
                vec3 H = normalizeOrZero(L + V);
                s = powSafe(max(dot(N, H), 0.0), uShininess);
            } else {
                vec3 R = 2.0 * nDotL * N - L;
                s = powSafe(max(dot(R, V), 0.0), uShininess);
            }
        }
        vec3 specular = uLightSpecular[i] * uKs * uSpecularColor * s;
        colour += factor * (uTerms.z * diffuse + uTerms.w * specular);
    }
    return clamp(colour, 0.0, 1.0);
}
)glsl";

// SHADING is 0 flat, 1 Gouraud, 2 Phong; INTERP is the qualifier of the interpolated varyings.
constexpr const char* kVertexGlsl = R"glsl(
layout(location = 0) in vec3 aPosition;    // object space
#if SHADING == 0
layout(location = 2) in vec3 aFaceNormal;  // object space, this triangle's unit face normal
layout(location = 3) in vec3 aCentroid;    // object space, this triangle's centroid
#else
layout(location = 1) in vec3 aNormal;      // object space, vertex normal
#endif

uniform mat4 uViewFromObject;
uniform mat3 uNormalViewFromObject;  // normalMatrix(viewFromObject)
uniform mat4 uClipFromView;

#if SHADING == 0
flat out vec3 vFront;
flat out vec3 vBack;
#elif SHADING == 1
INTERP out vec3 vFront;
INTERP out vec3 vBack;
#else
INTERP out vec3 vPositionView;
INTERP out vec3 vNormalView;
#endif

void main() {
    vec4 positionView = uViewFromObject * vec4(aPosition, 1.0);
    gl_Position = uClipFromView * positionView;
#if SHADING == 0
    // Once per triangle: every vertex of it carries the same centroid and face normal, so the
    // three evaluations are identical and the flat varyings hold the triangle's colour.
    vec3 P = (uViewFromObject * vec4(aCentroid, 1.0)).xyz;
    vec3 N = normalizeOrZero(uNormalViewFromObject * aFaceNormal);
    vFront = shade(P, N);
    vBack = uTwoSided ? shade(P, -N) : vFront;
#elif SHADING == 1
    vec3 N = normalizeOrZero(uNormalViewFromObject * aNormal);
    vFront = shade(positionView.xyz, N);
    vBack = uTwoSided ? shade(positionView.xyz, -N) : vFront;
#else
    vPositionView = positionView.xyz;
    vNormalView = normalizeOrZero(uNormalViewFromObject * aNormal);
#endif
}
)glsl";

constexpr const char* kFragmentGlsl = R"glsl(
#if SHADING == 0
flat in vec3 vFront;
flat in vec3 vBack;
#elif SHADING == 1
INTERP in vec3 vFront;
INTERP in vec3 vBack;
#else
INTERP in vec3 vPositionView;
INTERP in vec3 vNormalView;
#endif

layout(location = 0) out vec4 fragColour;

void main() {
#if SHADING == 2
    vec3 N = normalizeOrZero(vNormalView);
    if (uTwoSided && !gl_FrontFacing) N = -N;
    fragColour = vec4(shade(vPositionView, N), 1.0);
#else
    fragColour = vec4(gl_FrontFacing ? vFront : vBack, 1.0);
#endif
}
)glsl";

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

// Vertex layouts. Gouraud and Phong: shared vertices (position, vertex normal) drawn with the
// shading mesh's indices. Flat: three unshared vertices per triangle (position, face normal,
// centroid), so that every vertex of a triangle carries that triangle's values.
constexpr int kSmoothFloatsPerVertex = 6;
constexpr int kFlatFloatsPerVertex = 9;

std::vector<float> smoothVertices(const ShadingMesh& mesh) {
    std::vector<float> data;
    data.reserve(mesh.positions.size() * kSmoothFloatsPerVertex);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        Vec3 p = mesh.positions[v], n = v < mesh.normals.size() ? mesh.normals[v] : Vec3{};
        data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    return data;
}

std::vector<float> flatVertices(const ShadingMesh& mesh) {
    std::vector<float> data;
    data.reserve(mesh.triangles.size() * 3 * kFlatFloatsPerVertex);
    auto push = [&data](Vec3 v) { data.insert(data.end(), {v.x, v.y, v.z}); };
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        Vec3 a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
        Vec3 centroid = (a + b + c) / 3.0f;
        Vec3 faceNormal = t < mesh.faceNormals.size() ? mesh.faceNormals[t] : Vec3{};
        for (int k = 0; k < 3; ++k) {
            push(mesh.positions[tri[k]]);
            push(faceNormal);
            push(centroid);
        }
    }
    return data;
}

GLint uniform(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

void setLightUniforms(GLuint program, const Scene& scene, const Mat4& viewFromWorld) {
    int count = static_cast<int>(scene.lights.size());
    for (int i = 0; i < count; ++i) {
        const Light& light = scene.lights[static_cast<std::size_t>(i)];
        auto name = [i](const char* array) {
            return std::string(array) + "[" + std::to_string(i) + "]";
        };
        // Lights are given in world space; the model is evaluated in eye space, so positions
        // move as points (w = 1) and directions as directions (w = 0).
        Vec3 positionView = transformPoint(viewFromWorld, light.position);
        Vec3 directionView = normalizeOrZero(transformDirection(viewFromWorld, light.direction));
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

// IEC 61966-2-1 sRGB encoding of a linear value in [0, 1].
float encodeSrgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

std::uint8_t quantise(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return static_cast<std::uint8_t>(std::floor(v * 255.0f + 0.5f));
}

// Box-filters ssaa x ssaa samples of the bottom-up float RGBA readback into a top-down 8-bit
// image: clamp each sample, average in linear, encode, round.
Image resolve(const std::vector<float>& rgba, int width, int height, int ssaa, bool srgb) {
    Image image(width, height);
    int sampleWidth = width * ssaa, sampleHeight = height * ssaa;
    float weight = 1.0f / static_cast<float>(ssaa * ssaa);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float sum[3] = {0, 0, 0};
            for (int sy = 0; sy < ssaa; ++sy)
                for (int sx = 0; sx < ssaa; ++sx) {
                    // GL's row 0 is the bottom; the image's row 0 is the top.
                    int row = sampleHeight - 1 - (y * ssaa + sy);
                    std::size_t i =
                        (static_cast<std::size_t>(row) * sampleWidth + x * ssaa + sx) * 4;
                    for (int ch = 0; ch < 3; ++ch) sum[ch] += std::clamp(rgba[i + ch], 0.0f, 1.0f);
                }
            std::uint8_t* out = image.at(x, y);
            for (int ch = 0; ch < 3; ++ch) {
                float v = std::clamp(sum[ch] * weight, 0.0f, 1.0f);
                out[ch] = quantise(srgb ? encodeSrgb(v) : v);
            }
        }
    return image;
}

// Flips the bottom-up RGBA8 readback into a top-down RGB image: GL has rounded already.
Image resolveUnorm8(const std::vector<std::uint8_t>& rgba, int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = &rgba[static_cast<std::size_t>(height - 1 - y) * width * 4];
        for (int x = 0; x < width; ++x) {
            std::uint8_t* out = image.at(x, y);
            for (int ch = 0; ch < 3; ++ch) out[ch] = row[x * 4 + ch];
        }
    }
    return image;
}

std::string glErrorText(GLenum error, const char* when) {
    char text[96];
    std::snprintf(text, sizeof text, "GL error 0x%04X %s", error, when);
    return text;
}

void fail(std::string* whyNot, std::string why) {
    if (whyNot != nullptr) *whyNot = std::move(why);
}

// fail() for a function that returns a pointer.
std::nullptr_t refuse(std::string* whyNot, std::string why) {
    fail(whyNot, std::move(why));
    return nullptr;
}

// The buffers of one object, and what its draw call needs.
struct DrawnObject {
    GLuint vertexArray = 0, vertexBuffer = 0, indexBuffer = 0;
    GLsizei count = 0;     // indices (indexed) or vertices (flat) to draw
    bool indexed = false;  // Gouraud and Phong
    Mat4 viewFromObject;
    Material material;
};

}  // namespace

struct OpenGLScene::State {
    Scene scene;  // lights, ambient, options and materials, read at every draw
    OpenGLColourFormat format = OpenGLColourFormat::Float32;
    int ssaa = 1, sampleWidth = 0, sampleHeight = 0;
    GLuint program = 0;  // owned by the context's program cache
    GLuint framebuffer = 0, colour = 0, depth = 0;
    Mat4 viewFromWorld, clipFromView;
    std::vector<DrawnObject> objects;
    std::size_t triangles = 0;
    std::vector<float> pixelsFloat;         // Float32 readback, bottom-up RGBA
    std::vector<std::uint8_t> pixelsUnorm;  // Unorm8 readback, bottom-up RGBA

    ~State() {
        for (DrawnObject& o : objects) {
            glDeleteBuffers(1, &o.indexBuffer);
            glDeleteBuffers(1, &o.vertexBuffer);
            glDeleteVertexArrays(1, &o.vertexArray);
        }
        glDeleteRenderbuffers(1, &depth);
        glDeleteRenderbuffers(1, &colour);
        glDeleteFramebuffers(1, &framebuffer);
    }
};

OpenGLScene::OpenGLScene(std::unique_ptr<State> state) : state_(std::move(state)) {}
OpenGLScene::~OpenGLScene() = default;

std::unique_ptr<OpenGLScene> OpenGLScene::upload(const Scene& scene,
                                                 const std::vector<TriangleMesh>& meshes,
                                                 OpenGLColourFormat format, std::string* whyNot) {
    GlContext& c = glContext();
    if (!c.error.empty()) return refuse(whyNot, c.error);
    if (!eglMakeCurrent(c.display, c.surface, c.surface, c.context))
        return refuse(whyNot, eglErrorText("eglMakeCurrent"));
    if (meshes.size() != scene.objects.size())
        return refuse(whyNot, "meshes.size() differs from scene.objects.size()");
    if (scene.lights.size() > static_cast<std::size_t>(kMaxLights))
        return refuse(whyNot, "more than " + std::to_string(kMaxLights) + " lights");

    const RenderOptions& options = scene.options;
    auto s = std::make_unique<State>();
    s->scene = scene;
    s->format = format;
    s->ssaa = std::max(1, options.ssaa);
    s->sampleWidth = options.width * s->ssaa;
    s->sampleHeight = options.height * s->ssaa;
    if (format == OpenGLColourFormat::Unorm8 && (s->ssaa != 1 || options.srgb))
        return refuse(whyNot, "an RGBA8 framebuffer needs ssaa 1 and linear output");
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (options.width <= 0 || options.height <= 0 || s->sampleWidth > maxSize ||
        s->sampleHeight > maxSize)
        return refuse(whyNot, "image size outside what the GL framebuffer allows");
    while (glGetError() != GL_NO_ERROR) {
    }

    std::string why;
    s->program = buildProgram(c, options.shading, options.interpolation, scene.lights, why);
    if (s->program == 0) return refuse(whyNot, why);

    glGenFramebuffers(1, &s->framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, s->framebuffer);
    // A float colour buffer keeps the shader's value unrounded, so the resolve rounds exactly
    // once, as Shadelab does; 32-bit float depth is as fine as a CPU float z-buffer.
    glGenRenderbuffers(1, &s->colour);
    glBindRenderbuffer(GL_RENDERBUFFER, s->colour);
    glRenderbufferStorage(GL_RENDERBUFFER,
                          format == OpenGLColourFormat::Float32 ? GL_RGBA32F : GL_RGBA8,
                          s->sampleWidth, s->sampleHeight);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->colour);
    glGenRenderbuffers(1, &s->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, s->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, s->sampleWidth, s->sampleHeight);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s->depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return refuse(whyNot, "colour + DEPTH32F framebuffer is incomplete");

    Camera camera = resolveCamera(scene, meshes);
    s->viewFromWorld = camera.viewFromWorld();
    s->clipFromView =
        camera.clipFromView(static_cast<float>(options.width) / static_cast<float>(options.height));

    bool flat = options.shading == ShadingMode::Flat;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        ShadingMesh mesh = buildShadingMesh(meshes[i], options.normals, options.creaseDeg);
        if (mesh.triangles.empty()) continue;
        DrawnObject o;
        o.viewFromObject = s->viewFromWorld * scene.objects[i].worldFromObject;
        o.material = scene.objects[i].material;
        o.indexed = !flat;
        glGenVertexArrays(1, &o.vertexArray);
        glBindVertexArray(o.vertexArray);
        glGenBuffers(1, &o.vertexBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, o.vertexBuffer);
        // Pushed first, so that the destructor frees whatever was made when a call fails.
        s->objects.push_back(o);
        DrawnObject& kept = s->objects.back();
        std::vector<float> vertices = flat ? flatVertices(mesh) : smoothVertices(mesh);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                     vertices.data(), GL_STATIC_DRAW);
        int stride = flat ? kFlatFloatsPerVertex : kSmoothFloatsPerVertex;
        const GLuint flatAttributes[] = {0, 2, 3}, smoothAttributes[] = {0, 1};
        const GLuint* attributes = flat ? flatAttributes : smoothAttributes;
        int attributeCount = flat ? 3 : 2;
        for (int a = 0; a < attributeCount; ++a) {
            glEnableVertexAttribArray(attributes[a]);
            glVertexAttribPointer(attributes[a], 3, GL_FLOAT, GL_FALSE,
                                  static_cast<GLsizei>(stride * sizeof(float)),
                                  reinterpret_cast<const void*>(a * 3 * sizeof(float)));
        }
        if (flat) {
            kept.count = static_cast<GLsizei>(vertices.size() / kFlatFloatsPerVertex);
        } else {
            glGenBuffers(1, &kept.indexBuffer);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, kept.indexBuffer);
            // Triangle is three uint32 indices, tightly packed: the index buffer as it is.
            glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                         static_cast<GLsizeiptr>(mesh.triangles.size() * sizeof(Triangle)),
                         mesh.triangles.data(), GL_STATIC_DRAW);
            kept.count = static_cast<GLsizei>(mesh.triangles.size() * 3);
        }
        s->triangles += mesh.triangles.size();
    }
    glBindVertexArray(0);
    if (GLenum error = glGetError(); error != GL_NO_ERROR)
        return refuse(whyNot, glErrorText(error, "while uploading"));
    if (format == OpenGLColourFormat::Float32)
        s->pixelsFloat.resize(static_cast<std::size_t>(s->sampleWidth) * s->sampleHeight * 4);
    else
        s->pixelsUnorm.resize(static_cast<std::size_t>(s->sampleWidth) * s->sampleHeight * 4);
    return std::unique_ptr<OpenGLScene>(new OpenGLScene(std::move(s)));
}

void OpenGLScene::draw() {
    State& s = *state_;
    const RenderOptions& options = s.scene.options;
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glViewport(0, 0, s.sampleWidth, s.sampleHeight);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glFrontFace(GL_CCW);
    if (options.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(options.cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    glClearColor(options.background.x, options.background.y, options.background.z, 1.0f);
    // glClearDepthf is core only from GL 4.1, glClearDepth is absent from GLES.
    if (glContext().gles)
        glClearDepthf(1.0f);
    else
        glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // Uniforms are set at every draw: the program is shared with other scenes of the same mode.
    glUseProgram(s.program);
    setLightUniforms(s.program, s.scene, s.viewFromWorld);
    for (const DrawnObject& o : s.objects) {
        setMatrixUniforms(s.program, o.viewFromObject, s.clipFromView);
        setMaterialUniforms(s.program, s.scene, o.material);
        glBindVertexArray(o.vertexArray);
        if (o.indexed)
            glDrawElements(GL_TRIANGLES, o.count, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, o.count);
    }
    glBindVertexArray(0);
}

void OpenGLScene::finish() { glFinish(); }

bool OpenGLScene::readPixels(std::string* whyNot) {
    State& s = *state_;
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (s.format == OpenGLColourFormat::Float32)
        glReadPixels(0, 0, s.sampleWidth, s.sampleHeight, GL_RGBA, GL_FLOAT, s.pixelsFloat.data());
    else
        glReadPixels(0, 0, s.sampleWidth, s.sampleHeight, GL_RGBA, GL_UNSIGNED_BYTE,
                     s.pixelsUnorm.data());
    if (GLenum error = glGetError(); error != GL_NO_ERROR) {
        fail(whyNot, glErrorText(error, "while drawing"));
        return false;
    }
    return true;
}

Image OpenGLScene::image() const {
    const State& s = *state_;
    const RenderOptions& options = s.scene.options;
    if (s.format == OpenGLColourFormat::Unorm8)
        return resolveUnorm8(s.pixelsUnorm, options.width, options.height);
    return resolve(s.pixelsFloat, options.width, options.height, s.ssaa, options.srgb);
}

std::size_t OpenGLScene::triangleCount() const { return state_->triangles; }

bool startOpenGL(const OpenGLStartOptions& options, std::string* whyNot) {
    ContextRegistry& r = contextRegistry();
    if (r.started && r.options.llvmpipeThreads != options.llvmpipeThreads) {
        fail(whyNot, "the OpenGL context has already been started with another thread count");
        return false;
    }
    if (!r.started) r.options = options;
    GlContext& c = glContext();
    if (!c.error.empty()) {
        fail(whyNot, c.error);
        return false;
    }
    return true;
}

std::string openGLDescription() { return glContext().description; }

std::optional<Image> renderWithOpenGL(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                      std::string* whyNot) {
    std::unique_ptr<OpenGLScene> gl =
        OpenGLScene::upload(scene, meshes, OpenGLColourFormat::Float32, whyNot);
    if (!gl) return std::nullopt;
    gl->draw();
    if (!gl->readPixels(whyNot)) return std::nullopt;
    return gl->image();
}

}  // namespace shadelab
