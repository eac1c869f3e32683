// The OpenGL reference renderer: the same scene drawn by OpenGL (Mesa's llvmpipe, through an EGL
// context that needs no display), with the illumination model written a second time in GLSL. It
// shares only its inputs with Shadelab (the shading mesh, the resolved camera, the matrices), so
// a bug in Shadelab's rasterizer, clipper or shaders shows up as a difference. The Mesa tests
// compare images with it (renderWithOpenGL); the benchmark (bench/compare_llvmpipe.cpp) uploads
// a scene once and times its frames (OpenGLScene).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// How the one process-wide reference context is started.
struct OpenGLStartOptions {
    // llvmpipe's rasterizer threads (LP_NUM_THREADS, set with setenv before EGL starts: Mesa
    // reads it once, when the screen is created). 0 leaves Mesa's default, one per core, or the
    // caller's LP_NUM_THREADS. Vertex processing and binning run on the thread that draws.
    int llvmpipeThreads = 0;
};

// Starts the reference context with options. Only the first start has an effect; a later call
// with different options fails (the context cannot change its thread count). Called implicitly,
// with default options, by the first use of anything below. False with the reason in *whyNot
// (when given) when the context cannot start.
bool startOpenGL(const OpenGLStartOptions& options, std::string* whyNot);

// Renders scene as Shadelab's render() would; meshes[i] is the mesh of scene.objects[i].
// Honoured: every object, material and light kind, shading mode, interpolation, specular model,
// two-sided lighting, culling, term mask, background, ssaa and srgb. Not reproduced: the default
// light Shadelab adds to a scene without lights (such a scene is drawn with no light at all),
// and options.threads. Returns nullopt with the reason in *whyNot (when given) when no OpenGL
// context can be created or the draw fails. Not thread-safe: one process-wide context is made
// current on the calling thread.
std::optional<Image> renderWithOpenGL(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                      std::string* whyNot);

// "GL_VERSION, GL_RENDERER" of the reference context ("" when it could not be started), so that
// a test log says which implementation the comparison was made against.
std::string openGLDescription();

// The colour buffer an OpenGLScene draws into.
enum class OpenGLColourFormat {
    // RGBA32F: the shader's value stays unrounded and the CPU resolves it (box filter, sRGB,
    // 8-bit rounding) exactly as Shadelab specifies, so only rasterization and shading differ.
    // What renderWithOpenGL uses.
    Float32,
    // RGBA8, as an application would draw: GL rounds to 8 bits itself. Needs ssaa 1 and linear
    // output (srgb off).
    Unorm8,
};

// A scene uploaded once to the reference context (shading meshes built, vertex and index buffers
// and a framebuffer of the scene's size made) and then drawn any number of times, for timing
// frames. Gouraud and Phong draw indexed triangles of shared vertices, as an application would;
// flat draws unshared vertices, each carrying its triangle's face normal and centroid. The
// shaders are compiled for the scene's number and kinds of lights, so that the light loop is
// unrolled as an application's shader generator would make it. Uses the process-wide context:
// not thread-safe, and at most a few alive at a time (each holds its buffers in GL memory).
class OpenGLScene {
public:
    // nullptr with the reason in *whyNot when the context cannot start, the scene
    // has more lights than the shaders hold, the size is beyond the framebuffer's, or the format
    // cannot represent the options.
    static std::unique_ptr<OpenGLScene> upload(const Scene& scene,
                                               const std::vector<TriangleMesh>& meshes,
                                               OpenGLColourFormat format, std::string* whyNot);
    ~OpenGLScene();
    OpenGLScene(const OpenGLScene&) = delete;
    OpenGLScene& operator=(const OpenGLScene&) = delete;

    // Queues a clear and the draw of every object and returns: llvmpipe bins the triangles on
    // the calling thread and rasterizes them when the queue is flushed (finish, readPixels).
    void draw();
    // glFinish: returns when everything queued is in the framebuffer. draw() + finish() is one
    // complete frame.
    void finish();
    // glReadPixels of the whole framebuffer into this object (waits for the draw as finish()
    // does). False with the GL error in *whyNot when a GL call since the last check failed.
    bool readPixels(std::string* whyNot);
    // The image of the last readPixels, resolved to 8 bits as Shadelab's render() does.
    Image image() const;

    std::size_t triangleCount() const;  // triangles submitted per frame, before culling

private:
    struct State;
    explicit OpenGLScene(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

}  // namespace shadelab
