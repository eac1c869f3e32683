// The viewer's script player (script_player.h).
#include "viewer/script_player.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shadelab/core/error.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

void printMeasurement(const Measurement& m, const ViewerState& state, const FrameTimes& times) {
    std::vector<double> sorted = m.renderMs;
    std::sort(sorted.begin(), sorted.end());
    double renderMedian = median(m.renderMs), frameMedian = median(m.frameMs);
    // render: the CPU renderer; overlay: the overlays over it (both on the worker); upload:
    // the texture update; frame: from one new
    // image on screen to the next (rendering overlaps drawing and presenting the window).
    std::printf(
        "{\"frames\": %zu, \"shading\": \"%s\", \"width\": %d, \"height\": %d, "
        "\"triangles\": %llu, \"render_median_ms\": %.3f, \"render_min_ms\": %.3f, "
        "\"render_max_ms\": %.3f, \"overlay_median_ms\": %.3f, \"upload_median_ms\": %.3f, "
        "\"frame_median_ms\": %.3f, "
        "\"fps\": %.1f}\n",
        m.renderMs.size(), std::string(nameOf(kShadingNames, state.scene.options.shading)).c_str(),
        times.renderedWidth, times.renderedHeight, static_cast<unsigned long long>(times.triangles),
        renderMedian, sorted.empty() ? 0.0 : sorted.front(), sorted.empty() ? 0.0 : sorted.back(),
        median(m.overlayMs), median(m.uploadMs), frameMedian,
        frameMedian > 0 ? 1000.0 / frameMedian : 0.0);
    std::fflush(stdout);
}

// Runs steps until one needs the window (a screenshot of it, frames to wait or measure);
// returns true when the script has ended and the window should close.
bool ScriptPlayer::runUntilFrame() {
    while (nextStep_ < script_.steps.size()) {
        const ScriptStep& step = script_.steps[nextStep_++];
        WindowRequest request = applyScriptStep(state_, renderer_, step, script_.path,
                                                InputDelivery::ToWindow, exercise_);
        switch (request.kind) {
            case WindowRequest::Kind::None:
                continue;
            case WindowRequest::Kind::ScreenshotWindow:
                pendingScreenshot_ = request.path;
                return false;
            case WindowRequest::Kind::WaitFrames:
                waitFrames_ = request.frames;
                return false;
            case WindowRequest::Kind::MeasureFrames:
                measurement_ = Measurement{};
                measurement_.framesLeft = request.frames;
                measurement_.divisor = request.divisor;
                return false;
            case WindowRequest::Kind::Quit:
                return true;
            case WindowRequest::Kind::Pointer:
                pushGesture(request.gesture);
                return false;  // the events are handled at the start of the next frame
            case WindowRequest::Kind::Wheel:
                pushWheel(request.wheelSteps);
                return false;
            case WindowRequest::Kind::Key:
                pushKey(request.key);
                return false;
            case WindowRequest::Kind::Drop:
                pushDrop(request.path, step.line);
                return false;
        }
    }
    return true;
}

// Script input as SDL events, so that it takes the path of the real mouse: the pointer is
// warped to where the gesture ends (ImGui reads the pointer's position from the system,
// and must see it over the image, not the panel), then the button and motion events are
// queued for handleEvents.
void ScriptPlayer::pushGesture(const PointerGesture& gesture) {
    int x = static_cast<int>(std::floor(gesture.x)), y = static_cast<int>(std::floor(gesture.y));
    int dx = static_cast<int>(std::lround(gesture.by.x));
    int dy = static_cast<int>(std::lround(gesture.by.y));
    SDL_WarpMouseInWindow(window_, x + dx, y + dy);
    scriptDragsLight_ = gesture.lightWithoutMarker;
    Uint8 button = gesture.button == PointerButton::Left     ? SDL_BUTTON_LEFT
                   : gesture.button == PointerButton::Middle ? SDL_BUTTON_MIDDLE
                                                             : SDL_BUTTON_RIGHT;
    Uint32 windowId = SDL_GetWindowID(window_);
    SDL_Event event{};
    event.type = SDL_MOUSEBUTTONDOWN;
    event.button = SDL_MouseButtonEvent{
        SDL_MOUSEBUTTONDOWN, SDL_GetTicks(), windowId, 0, button, SDL_PRESSED, 1, 0, x, y};
    SDL_PushEvent(&event);
    int lastX = x, lastY = y;
    for (int i = 1; i <= kGestureMoves; ++i) {
        int mx = x + dx * i / kGestureMoves, my = y + dy * i / kGestureMoves;
        SDL_Event motion{};
        motion.motion = SDL_MouseMotionEvent{SDL_MOUSEMOTION,
                                             SDL_GetTicks(),
                                             windowId,
                                             0,
                                             static_cast<Uint32>(SDL_BUTTON(button)),
                                             mx,
                                             my,
                                             mx - lastX,
                                             my - lastY};
        SDL_PushEvent(&motion);
        lastX = mx;
        lastY = my;
    }
    SDL_Event up{};
    up.button = SDL_MouseButtonEvent{
        SDL_MOUSEBUTTONUP, SDL_GetTicks(), windowId, 0, button, SDL_RELEASED, 1, 0, x + dx, y + dy};
    SDL_PushEvent(&up);
}

void ScriptPlayer::pushWheel(float steps) {
    SDL_WarpMouseInWindow(window_, state_.imageWidth() / 2, state_.imageHeight() / 2);
    SDL_Event event{};
    event.wheel.type = SDL_MOUSEWHEEL;
    event.wheel.windowID = SDL_GetWindowID(window_);
    event.wheel.y = static_cast<Sint32>(std::lround(steps));
    event.wheel.preciseY = steps;
    event.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
    SDL_PushEvent(&event);
}

void ScriptPlayer::pushDrop(const std::string& path, int scriptLine) {
    SDL_Event event{};
    event.drop.type = SDL_DROPFILE;
    event.drop.windowID = SDL_GetWindowID(window_);
    event.drop.file = SDL_strdup(path.c_str());  // handleEvents frees it, as SDL's own
    droppedByScriptLine_ = scriptLine;
    SDL_PushEvent(&event);
}

void ScriptPlayer::pushKey(char key) {
    SDL_Event event{};
    event.key.type = SDL_KEYDOWN;
    event.key.windowID = SDL_GetWindowID(window_);
    event.key.state = SDL_PRESSED;
    event.key.keysym.sym = static_cast<SDL_Keycode>(key);
    SDL_PushEvent(&event);
    event.key.type = SDL_KEYUP;
    event.key.state = SDL_RELEASED;
    SDL_PushEvent(&event);
}

void ScriptPlayer::dropHandled(bool opened) {
    if (!opened && droppedByScriptLine_ > 0)
        std::fprintf(stderr, "shadelab view: %s\n",
                     locate(script_.path, droppedByScriptLine_, state_.status).c_str());
    droppedByScriptLine_ = 0;
}

}  // namespace shadelab
