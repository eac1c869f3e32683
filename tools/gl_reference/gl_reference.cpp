// OpenGL reference renderer: a scene uploaded to the process's context (gl_context.cpp) with one
// framebuffer, drawn by the GLSL programs of gl_program.cpp. With a float framebuffer the final
// resolve (box filter, sRGB, 8-bit rounding) is done on the CPU exactly as Shadelab specifies
// it, so that only rasterization and shading are compared.
#include "gl_reference/gl_reference.h"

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

#include "gl_reference/gl_context.h"
#include "gl_reference/gl_program.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/crease_default.h"

namespace shadelab {
namespace {

using detail::buildProgram;
using detail::eglErrorText;
using detail::GlContext;
using detail::glContext;
using detail::kMaxLights;
using detail::setLightUniforms;
using detail::setMaterialUniforms;
using detail::setMatrixUniforms;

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
        ShadingMesh mesh = buildShadingMesh(meshes[i], options.normals,
                                            objectCreaseDeg(scene.objects[i], options));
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
