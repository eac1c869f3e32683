// The viewer's script mode (viewer_script.h). One interpreter serves both reading (state is
// null: the arguments are only checked) and running, so the two cannot disagree on a step.
#include "shadelab/viewer/viewer_script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/image/png_io.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_schema.h"
#include "shadelab/viewer/viewer_exercise.h"

namespace shadelab {
namespace {

// The words of one step, read left to right; every mistake names the script's line.
class Words {
public:
    Words(const ScriptStep& step, const std::string& path) : step_(step), path_(path) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw Error(ErrorKind::Input, locate(path_, step_.line, message));
    }
    std::string command() const {
        std::string text;
        for (std::size_t i = 0; i < step_.words.size() && i < next_; ++i)
            text += (i ? " " : "") + step_.words[i];
        return "'" + text + "'";
    }
    bool done() const { return next_ >= step_.words.size(); }
    std::string word(std::string_view what) {
        if (done()) fail(command() + ": missing " + std::string(what));
        return step_.words[next_++];
    }
    void expect(const char* keyword) {
        std::string w = word(keyword);
        if (w != keyword) fail(command() + ": expected '" + keyword + "'");
    }
    void end() {
        if (!done()) fail("unexpected '" + step_.words[next_] + "' after " + command());
    }
    float number(const char* what, const NumberRule& rule = NumberRule{}) {
        std::string w = word(what);
        std::optional<float> value = parseFloat(w);
        if (!value) fail(command() + ": expected a number for " + what);
        std::string violation = ruleViolation(static_cast<double>(*value), rule);
        if (!violation.empty()) fail(command() + ": " + what + " " + violation);
        return *value;
    }
    int integer(const char* what, const NumberRule& rule) {
        std::string w = word(what);
        std::optional<long long> value = parseInteger(w);
        if (!value) fail(command() + ": expected a whole number for " + what);
        std::string violation = ruleViolation(static_cast<double>(*value), rule);
        if (!violation.empty()) fail(command() + ": " + what + " " + violation);
        return static_cast<int>(*value);
    }
    // The value of parameter: one word as on the command line, or for a vector or colour also
    // three words "X Y Z" (and a colour with opacity a fourth, "R G B A").
    ParamValue value(const Parameter& parameter) {
        std::string w = word(parameter.hint.empty() ? "the value" : parameter.hint);
        bool vector = parameter.type == ParamType::Colour || parameter.type == ParamType::Vector ||
                      parameter.type == ParamType::Direction ||
                      parameter.type == ParamType::Attenuation ||
                      parameter.type == ParamType::ColourAlpha;
        if (vector && parseFloat(w) && next_ + 1 < step_.words.size() &&
            parseFloat(step_.words[next_]) && parseFloat(step_.words[next_ + 1])) {
            w += "," + step_.words[next_] + "," + step_.words[next_ + 1];
            next_ += 2;
            if (parameter.type == ParamType::ColourAlpha && next_ < step_.words.size() &&
                parseFloat(step_.words[next_]))
                w += "," + step_.words[next_++];
        }
        ParsedValue parsed = parseParamValue(parameter, w);
        if (!parsed.value) fail(command() + ": " + parsed.problem);
        return *parsed.value;
    }
    // "DX,DY" in pixels.
    Vec2 pixels() {
        std::string w = word("DX,DY");
        std::vector<std::string_view> parts = splitList(w, ',');
        std::optional<float> x, y;
        if (parts.size() == 2) {
            x = parseFloat(parts[0]);
            y = parseFloat(parts[1]);
        }
        if (!x || !y) fail(command() + ": expected DX,DY (two numbers of pixels), got '" + w + "'");
        return {*x, *y};
    }
    template <class E, std::size_t N>
    E name(const char* what, const std::array<NamedValue<E>, N>& names) {
        std::string w = word(what);
        if (std::optional<E> value = valueFromName(names, w)) return *value;
        fail(command() + ": expected " + choiceList(names) + ", got '" + w + "'" +
             suggestion(w, namesOf(names)));
    }

private:
    const ScriptStep& step_;
    const std::string& path_;
    std::size_t next_ = 0;
};

Light& lightAt(ViewerState& state, Words& words, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= state.scene.lights.size())
        words.fail(words.command() + ": there are " + std::to_string(state.scene.lights.size()) +
                   " lights (numbered from 0)");
    return state.scene.lights[static_cast<std::size_t>(index)];
}

// The keys ViewerState::key knows.
constexpr const char* kViewerKeys = "rwfnl123t";  // t: with --exercise, the image shown
constexpr NumberRule kLightIndexRule{0, 1e6};
constexpr NumberRule kFramesRule{1, 100000};
constexpr NumberRule kPixelRule{0, 1e6};

[[noreturn]] void failPixel(Words& words) {
    words.fail(words.command() + ": expected a pixel X Y (whole numbers from 0) or off");
}

// The rows that `set WHAT` offers for table: "material" and "light" are under `set material`
// and `set light N`, every other viewer row directly.
std::vector<const Parameter*> settableRows(std::string_view table) {
    std::vector<const Parameter*> rows;
    for (const Parameter& parameter : parameterTable()) {
        if (!parameter.viewer || parameter.type == ParamType::Light) continue;
        bool nested = parameter.table == "material" || parameter.table == "light";
        if (table.empty() ? !nested : parameter.table == table) rows.push_back(&parameter);
    }
    return rows;
}

const Parameter* settableRow(Words& words, std::string_view table, const std::string& name,
                             std::string_view extra = "") {
    std::vector<std::string_view> names;
    for (const Parameter* parameter : settableRows(table)) {
        if (scriptName(*parameter) == name) return parameter;
        names.push_back(scriptName(*parameter));
    }
    if (!extra.empty()) {
        names.push_back(extra);
        names.push_back("light");
    }
    words.fail(words.command() + ": expected " + choiceList(names) + suggestion(name, names));
}

void setOption(ViewerState* state, Words& words) {
    std::string what = words.word("what to set");
    if (what == "material") {
        const Parameter& parameter =
            *settableRow(words, "material", words.word("the material key"));
        ParamValue value = words.value(parameter);
        if (state && state->selectedObject < state->scene.objects.size())
            setParam(parameter, state->scene.objects[state->selectedObject].material, value);
    } else if (what == "light") {
        int index = words.integer("the light number", kLightIndexRule);
        Light scratch;
        Light& light = state ? lightAt(*state, words, index) : scratch;
        const Parameter& parameter = *settableRow(words, "light", words.word("the light key"));
        setParam(parameter, light, words.value(parameter));
    } else {
        const Parameter& parameter = *settableRow(words, "", what, "material");
        ParamValue value = words.value(parameter);
        if (state) setParam(parameter, state->scene, value);
    }
}

// Runs (state non-null) or checks (state null) one step.
WindowRequest interpret(ViewerState* state, Renderer* renderer, const ScriptStep& step,
                        const std::string& path, InputDelivery input, ViewerExercise* exercise) {
    Words words(step, path);
    WindowRequest request;
    std::string verb = words.word("a step");
    if (verb == "set") {
        setOption(state, words);
    } else if (verb == "add") {
        words.expect("light");
        LightKind kind = words.name("the light type", kLightKindNames);
        if (state) state->addLight(kind);
    } else if (verb == "remove") {
        words.expect("light");
        int index = words.integer("the light number", kLightIndexRule);
        if (state) {
            lightAt(*state, words, index);
            state->removeLight(static_cast<std::size_t>(index));
        }
    } else if (verb == "drag" || verb == "orbit" || verb == "pan") {
        int index = -1;
        if (verb == "drag") {
            words.expect("light");
            index = words.integer("the light number", kLightIndexRule);
        }
        words.expect("by");
        PointerGesture gesture;
        gesture.by = words.pixels();
        if (state) {
            if (verb == "drag") {
                lightAt(*state, words, index);
                // Press on the light's marker when it is on screen, as a user would (at the
                // centre of the pixel under it); a light with no marker in view (behind the
                // eye) is grabbed from the image centre instead.
                float x = 0, y = 0;
                if (state->overlays.lightMarkers &&
                    state->lightMarkerPixel(static_cast<std::size_t>(index), x, y)) {
                    gesture.x = std::floor(x) + 0.5f;
                    gesture.y = std::floor(y) + 0.5f;
                    if (state->pickLight(gesture.x, gesture.y) != index)
                        words.fail(words.command() + ": another light's marker covers light " +
                                   std::to_string(index) + "'s");
                } else {
                    gesture.x = std::floor(0.5f * static_cast<float>(state->imageWidth())) + 0.5f;
                    gesture.y = std::floor(0.5f * static_cast<float>(state->imageHeight())) + 0.5f;
                    gesture.lightWithoutMarker = index;
                }
            } else {
                // From the image's top-left pixel, where a light marker is unlikely.
                gesture.button = verb == "orbit" ? PointerButton::Left : PointerButton::Right;
                if (verb == "orbit" && state->overlays.lightMarkers &&
                    state->pickLight(gesture.x, gesture.y) >= 0)
                    words.fail(words.command() + ": a light marker is under the pointer");
            }
            if (input == InputDelivery::ToState) {
                performGesture(*state, gesture);
            } else {
                request.kind = WindowRequest::Kind::Pointer;
                request.gesture = gesture;
            }
        }
    } else if (verb == "explain") {
        // A click (press and release, no drag) on pixel X Y, or `explain off`.
        std::string first = words.word("X Y or off");
        if (first == "off") {
            if (state) state->clearExplanation();
        } else {
            std::optional<long long> x = parseInteger(first);
            if (!x || *x < 0) failPixel(words);
            int y = words.integer("Y", kPixelRule);
            if (state) {
                if (*x >= state->imageWidth() || y >= state->imageHeight())
                    words.fail(words.command() + ": pixel outside the " +
                               std::to_string(state->imageWidth()) + "x" +
                               std::to_string(state->imageHeight()) + " image");
                PointerGesture gesture;
                gesture.x = static_cast<float>(*x) + 0.5f;
                gesture.y = static_cast<float>(y) + 0.5f;
                if (state->overlays.lightMarkers && state->pickLight(gesture.x, gesture.y) >= 0)
                    words.fail(words.command() + ": a light marker is under the pointer");
                if (input == InputDelivery::ToState) {
                    performGesture(*state, gesture);
                } else {
                    request.kind = WindowRequest::Kind::Pointer;
                    request.gesture = gesture;
                }
            }
        }
    } else if (verb == "zoom") {
        words.expect("by");
        float steps = words.number("the wheel steps");
        if (state && input == InputDelivery::ToState) state->wheel(steps);
        request.kind = input == InputDelivery::ToWindow ? WindowRequest::Kind::Wheel
                                                        : WindowRequest::Kind::None;
        request.wheelSteps = steps;
    } else if (verb == "key") {
        std::string key = words.word("the key");
        if (key.size() != 1 || std::string_view(kViewerKeys).find(key[0]) == std::string_view::npos)
            words.fail(words.command() + ": not a viewer key (r, w, f, n, l, 1, 2, 3, t)");
        if (key[0] == 't' && state && !exercise)
            words.fail(words.command() + ": no exercise (shadelab view --exercise FILE)");
        if (state && input == InputDelivery::ToState) {
            if (key[0] == 't')
                exercise->showNext();
            else
                state->key(key[0]);
        }
        request.kind =
            input == InputDelivery::ToWindow ? WindowRequest::Kind::Key : WindowRequest::Kind::None;
        request.key = key[0];
    } else if (verb == "toggle") {
        std::string what = words.word("the overlay");
        OverlayFlags scratch;
        OverlayFlags& o = state ? state->overlays : scratch;
        if (what == "wireframe")
            o.wireframe = !o.wireframe;
        else if (what == "face-normals")
            o.faceNormals = !o.faceNormals;
        else if (what == "vertex-normals")
            o.vertexNormals = !o.vertexNormals;
        else if (what == "light-markers")
            o.lightMarkers = !o.lightMarkers;
        else
            words.fail(words.command() +
                       ": expected wireframe, face-normals, vertex-normals or light-markers");
    } else if (verb == "open") {
        std::string file = words.word("the file");
        if (state && input == InputDelivery::ToState) state->open(file);
        if (input == InputDelivery::ToWindow) {
            request.kind = WindowRequest::Kind::Drop;
            request.path = file;
        }
    } else if (verb == "exercise") {
        std::string what = words.word("show, hint or reveal");
        ExerciseShow show = ExerciseShow::Mine;
        if (what == "show")
            show = words.name("what to show", kExerciseShowNames);
        else if (what != "hint" && what != "reveal")
            words.fail(words.command() + ": expected show, hint or reveal");
        if (state && !exercise)
            words.fail(words.command() + ": no exercise (shadelab view --exercise FILE)");
        if (exercise) {
            if (what == "show") exercise->show = show;
            if (what == "hint") exercise->hintShown = true;
            if (what == "reveal") exercise->revealed = true;
        }
    } else if (verb == "save") {
        std::string what = words.word("scene, explanation or score");
        if (what != "scene" && what != "explanation" && what != "score")
            words.fail(words.command() + ": expected scene, explanation or score");
        std::string file = words.word("the file");
        if (state && what == "score") {
            if (!exercise)
                words.fail(words.command() + ": no exercise (shadelab view --exercise FILE)");
            exercise->update(*state, *renderer);
            std::ofstream out(file, std::ios::binary);
            out << exercise->statusJson() << "\n";
            if (!out.flush()) words.fail(words.command() + ": cannot write " + file);
        } else if (state && what == "scene") {
            try {
                state->saveScene(file);
            } catch (const Error& e) {
                words.fail(e.what());
            }
        } else if (state) {
            // What the explanation window shows (FILE.json: the same as `explain --json`).
            if (!state->explanation())
                words.fail(words.command() + ": no pixel is explained (explain X Y first)");
            bool json = file.size() >= 5 && file.compare(file.size() - 5, 5, ".json") == 0;
            std::ofstream out(file, std::ios::binary);
            out << (json ? state->explanationJson() + "\n" : state->explanationText());
            if (!out.flush()) words.fail(words.command() + ": cannot write " + file);
        }
    } else if (verb == "screenshot") {
        std::string what = words.word("image or window");
        if (what != "image" && what != "window")
            words.fail(words.command() + ": expected image or window");
        std::string file = words.word("the file");
        if (what == "window") {
            request.kind = WindowRequest::Kind::ScreenshotWindow;
            request.path = file;
        } else if (state && renderer) {
            try {
                writePng(state->render(*renderer), file);
            } catch (const Error& e) {
                words.fail(e.what());
            }
        }
    } else if (verb == "wait" || verb == "measure") {
        words.expect("frames");
        request.frames = words.integer("the frame count", kFramesRule);
        request.kind =
            verb == "wait" ? WindowRequest::Kind::WaitFrames : WindowRequest::Kind::MeasureFrames;
        if (verb == "measure" && !words.done()) {
            words.expect("half");
            request.divisor = 2;
        }
    } else if (verb == "quit") {
        request.kind = WindowRequest::Kind::Quit;
    } else {
        static constexpr std::array<std::string_view, 18> kVerbs{
            "set",  "add",     "remove", "drag",    "orbit",    "pan",
            "zoom", "key",     "toggle", "open",    "save",     "screenshot",
            "wait", "measure", "quit",   "explain", "exercise", "#"};
        words.fail("unknown step '" + verb + "'" + suggestion(verb, kVerbs));
    }
    words.end();
    return request;
}

}  // namespace

Script parseScript(std::string_view text, const std::string& path) {
    Script script;
    script.path = path;
    int line = 0;
    std::size_t at = 0;
    while (at <= text.size()) {
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view row = text.substr(at, end - at);
        at = end + 1;
        ++line;
        if (std::size_t hash = row.find('#'); hash != std::string_view::npos)
            row = row.substr(0, hash);
        ScriptStep step;
        step.line = line;
        std::size_t i = 0;
        while (i < row.size()) {
            if (row[i] == ' ' || row[i] == '\t' || row[i] == '\r') {
                ++i;
                continue;
            }
            std::size_t j = row.find_first_of(" \t\r", i);
            if (j == std::string_view::npos) j = row.size();
            step.words.emplace_back(row.substr(i, j - i));
            i = j;
        }
        if (step.words.empty()) continue;
        interpret(nullptr, nullptr, step, path, InputDelivery::ToState, nullptr);
        script.steps.push_back(std::move(step));
        if (end == text.size()) break;
    }
    return script;
}

Script loadScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::Input, path + ": cannot read the script");
    std::stringstream text;
    text << in.rdbuf();
    return parseScript(text.str(), path);
}

void performGesture(ViewerState& state, const PointerGesture& gesture) {
    if (gesture.lightWithoutMarker >= 0)
        state.pointerDownOnLight(static_cast<std::size_t>(gesture.lightWithoutMarker), gesture.x,
                                 gesture.y);
    else
        state.pointerDown(gesture.button, gesture.x, gesture.y);
    // A few moves, as a mouse reports them.
    for (int i = 1; i <= kGestureMoves; ++i) {
        float t = static_cast<float>(i) / kGestureMoves;
        state.pointerMove(gesture.x + gesture.by.x * t, gesture.y + gesture.by.y * t);
    }
    state.pointerUp();
}

WindowRequest applyScriptStep(ViewerState& state, Renderer& renderer, const ScriptStep& step,
                              const std::string& scriptPath, InputDelivery input,
                              ViewerExercise* exercise) {
    WindowRequest request = interpret(&state, &renderer, step, scriptPath, input, exercise);
    state.touch();  // a step may have edited the scene or the overlays directly
    return request;
}

}  // namespace shadelab
