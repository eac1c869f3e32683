// The OpenGL reference renderer's one process-wide context: a display-less EGL context (Mesa's
// surfaceless or device platform), desktop GL 3.3 core with GLES 3.0 as a fallback, started at
// its first use. Internal to tools/gl_reference/.
#pragma once

// libglvnd's libOpenGL exports every core entry point, so prototypes link directly and no loader
// is needed; the same dispatch serves a GLES context.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <map>
#include <string>

namespace shadelab::detail {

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
    std::map<std::string, GLuint> programs;  // by buildProgram's key
};

// The process's context, started at its first use with startOpenGL's options or the defaults;
// its error is non-empty when it could not be started.
GlContext& glContext();

// "WHAT failed (EGL error 0x....)" with eglGetError's code.
std::string eglErrorText(const char* what);

}  // namespace shadelab::detail
