// The reference renderer's EGL context: the display-less platforms tried in turn, the context
// made current once, and the public startOpenGL and openGLDescription.
#include "gl_reference/gl_context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gl_reference/gl_reference.h"

namespace shadelab {
namespace detail {
namespace {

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

// The context and the options it is (or will be) started with.
struct ContextRegistry {
    bool started = false;
    OpenGLStartOptions options;
    GlContext context;
};

ContextRegistry& contextRegistry() {
    static ContextRegistry registry;
    return registry;
}

}  // namespace

std::string eglErrorText(const char* what) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s failed (EGL error 0x%04X)", what,
                  static_cast<unsigned>(eglGetError()));
    return buffer;
}

GlContext& glContext() {
    ContextRegistry& r = contextRegistry();
    if (!r.started) {
        r.context = startContext(r.options);
        r.started = true;
    }
    return r.context;
}

}  // namespace detail

bool startOpenGL(const OpenGLStartOptions& options, std::string* whyNot) {
    auto refuse = [whyNot](const std::string& why) {
        if (whyNot != nullptr) *whyNot = why;
        return false;
    };
    detail::ContextRegistry& r = detail::contextRegistry();
    if (r.started && r.options.llvmpipeThreads != options.llvmpipeThreads)
        return refuse("the OpenGL context has already been started with another thread count");
    if (!r.started) r.options = options;
    detail::GlContext& c = detail::glContext();
    if (!c.error.empty()) return refuse(c.error);
    return true;
}

std::string openGLDescription() { return detail::glContext().description; }

}  // namespace shadelab
