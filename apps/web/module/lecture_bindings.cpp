// The lecture's part of the web module's JavaScript interface (embind), beside bindings.cpp:
// exercises (scene/exercise_file.h), their score and difference image (image/image_score.h),
// and the URL fragment <-> render arguments (scene/render_fragment.h), so the page uses the
// same readers and the same score as the viewer and the tests. Every C++ error reaches
// JavaScript as an Error with its message.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "shadelab/image/image_score.h"
#include "shadelab/scene/exercise_file.h"
#include "shadelab/scene/render_fragment.h"

namespace shadelab {
namespace {

using emscripten::val;

template <class Body>
auto asJsError(Body&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const std::exception& e) {
        val::global("Error").new_(std::string(e.what())).throw_();
        std::terminate();  // throw_ does not return
    }
}

// The exercise file at path (in the module's file system, e.g. /files/exercises/01_a.toml) as
// exerciseJson's object.
std::string exerciseFileJson(const std::string& path) {
    return asJsError([&] { return exerciseJson(loadExerciseFile(path)); });
}

// The same for the file's text (fetched by the page); path names it in errors.
std::string exerciseTextJson(const std::string& text, const std::string& path) {
    return asJsError([&] { return exerciseJson(parseExerciseToml(text, path)); });
}

// {score: imageScoreJson's object as text, difference: Uint8Array RGBA (a copy)} for two RGBA8
// frames (Uint8Array or Uint8ClampedArray) of width x height.
val scoreFrames(const val& target, const val& attempt, int width, int height) {
    return asJsError([&] {
        std::vector<std::uint8_t> a =
            emscripten::convertJSArrayToNumberVector<std::uint8_t>(target);
        std::vector<std::uint8_t> b =
            emscripten::convertJSArrayToNumberVector<std::uint8_t>(attempt);
        ImageScore score = scoreRgba(a.data(), a.size(), b.data(), b.size(), width, height);
        val out = val::object();
        out.set("score", imageScoreJson(score));
        val view(emscripten::typed_memory_view(score.difference.size(), score.difference.data()));
        out.set("difference", val::global("Uint8Array").new_(view));
        return out;
    });
}

val argsFromFragment(const std::string& fragment) {
    return asJsError([&] {
        val out = val::array();
        for (const std::string& arg : renderArgsFromFragment(fragment)) out.call<void>("push", arg);
        return out;
    });
}

std::string fragmentFromArgs(const val& args) {
    return asJsError(
        [&] { return fragmentFromRenderArgs(emscripten::vecFromJSArray<std::string>(args)); });
}

}  // namespace
}  // namespace shadelab

EMSCRIPTEN_BINDINGS(shadelab_lecture) {
    emscripten::function("exerciseJson", &shadelab::exerciseFileJson);
    emscripten::function("exerciseTextJson", &shadelab::exerciseTextJson);
    emscripten::function("scoreFrames", &shadelab::scoreFrames);
    emscripten::function("renderArgsFromFragment", &shadelab::argsFromFragment);
    emscripten::function("fragmentFromRenderArgs", &shadelab::fragmentFromArgs);
}
