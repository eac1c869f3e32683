// The web module's JavaScript interface (embind): the class Session (web_session.h) and the
// parameter table and the thread count. Arguments arrive as JavaScript arrays of strings; a frame's
// pixels are a Uint8Array view of the session's own memory (no copy), valid until the next render;
// every error reaches JavaScript as an Error whose message is the CLI's.
#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <sys/stat.h>
#include <unistd.h>

#include <exception>
#include <string>
#include <vector>

#include "shadelab/core/parallel.h"
#include "web/module/web_session.h"

namespace shadelab {
namespace {

using emscripten::val;

// The folder the page's files are written to (Module.FS.writeFile) and relative paths are read
// from, as `shadelab render` reads them from its working directory.
constexpr const char* kFilesDir = "/files";

[[noreturn]] void throwJsError(const std::string& message) {
    val::global("Error").new_(message).throw_();
    std::terminate();  // throw_ does not return
}

// Runs body, turning a C++ exception into a JavaScript Error with its message.
template <class Body>
auto translated(Body&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const std::exception& e) {
        throwJsError(e.what());
    }
}

std::vector<std::string> argsOf(const val& array) {
    if (!array.isArray()) throwJsError("args: expected an array of strings");
    return emscripten::vecFromJSArray<std::string>(array);
}

class JsSession {
public:
    JsSession() {
        ::mkdir(kFilesDir, 0777);
        if (::chdir(kFilesDir) != 0) throwJsError(std::string("cannot enter ") + kFilesDir);
    }

    // {width, height, pixels: Uint8Array (RGBA8, a view of module memory), ms}
    val render(const val& args) {
        return translated([&] {
            const WebFrame& frame = session_.render(argsOf(args));
            val out = val::object();
            out.set("width", frame.width);
            out.set("height", frame.height);
            out.set("pixels",
                    val(emscripten::typed_memory_view(frame.rgba.size(), frame.rgba.data())));
            out.set("ms", frame.ms);
            return out;
        });
    }

    // The explanation of pixel (x, y) as JSON text (the page parses it).
    std::string explain(const val& args, int x, int y) {
        return translated([&] { return session_.explainJson(argsOf(args), x, y); });
    }

    std::string sceneText(const val& args) {
        return translated([&] { return session_.sceneText(argsOf(args)); });
    }

    std::string moveCamera(const val& args, const std::string& op, float dx, float dy,
                           int imageHeight) {
        return translated(
            [&] { return session_.moveCamera(argsOf(args), op, dx, dy, imageHeight); });
    }

private:
    WebSession session_;
};

}  // namespace
}  // namespace shadelab

EMSCRIPTEN_BINDINGS(shadelab) {
    using shadelab::JsSession;
    emscripten::class_<JsSession>("Session")
        .constructor<>()
        .function("render", &JsSession::render)
        .function("explain", &JsSession::explain)
        .function("sceneText", &JsSession::sceneText)
        .function("moveCamera", &JsSession::moveCamera);
    emscripten::function("parameterTable", &shadelab::WebSession::parameterTableJson);
    // The threads a frame is drawn on (--threads 0): 1 in the single-threaded build.
    emscripten::function("threads", &shadelab::hardwareThreads);
}
