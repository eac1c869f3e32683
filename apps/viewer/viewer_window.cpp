// The viewer's window (viewer_window.h): SDL2 for the window, input and an SDL_Renderer (which
// works without OpenGL, e.g. on Xvfb, where SDL picks its software renderer), Dear ImGui for
// the panel. The CPU renderer's image goes to a streaming texture. The image is rendered on a
// RenderWorker thread, only when the scene, the size or the meshes changed, while this thread
// handles input and presents: a new image then costs the longer of the two, not their sum. A
// script's steps run on this thread; before each screenshot the image of the current state
// is waited for.
#include "viewer/viewer_window.h"

#include <SDL.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "imgui.h"
#include "imgui_impl_sdl.h"
#include "imgui_impl_sdlrenderer.h"
#include "imgui_stdlib.h"
#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/scene_schema.h"
#include "shadelab/viewer/render_worker.h"

namespace shadelab {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr int kPanelWidth = 380;
// The image renders at 1/kDragDivisor of each side while the mouse drags or a slider moves,
// and at full size once input stops for kRefineAfterMs.
constexpr int kDragDivisor = 2;
constexpr double kRefineAfterMs = 150;

// Owns SDL, the window, the SDL_Renderer and ImGui; tears them down in reverse order whatever
// way the window loop ends (a script error throws through it).
struct WindowResources {
    SDL_Window* window = nullptr;
    SDL_Renderer* renderer = nullptr;
    bool sdl = false, imgui = false, imguiSdl = false, imguiRenderer = false;
    ~WindowResources() {
        if (imguiRenderer) ImGui_ImplSDLRenderer_Shutdown();
        if (imguiSdl) ImGui_ImplSDL2_Shutdown();
        if (imgui) ImGui::DestroyContext();
        if (renderer) SDL_DestroyRenderer(renderer);
        if (window) SDL_DestroyWindow(window);
        if (sdl) SDL_Quit();
    }
};

// A streaming RGB texture of one size, recreated when the size changes.
struct ImageTexture {
    SDL_Texture* texture = nullptr;
    int width = 0, height = 0;
    ~ImageTexture() {
        if (texture) SDL_DestroyTexture(texture);
    }
    void upload(SDL_Renderer* renderer, const Image& image) {
        if (!texture || width != image.width || height != image.height) {
            if (texture) SDL_DestroyTexture(texture);
            texture = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGB24,
                                        SDL_TEXTUREACCESS_STREAMING, image.width, image.height);
            width = image.width;
            height = image.height;
        }
        if (texture) SDL_UpdateTexture(texture, nullptr, image.pixels.data(), image.width * 3);
    }
};

bool colourEdit(const char* label, Vec3& colour) {
    return ImGui::ColorEdit3(label, &colour.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
}

// The widget of a parameter, made from its row: a combo for a choice, a slider with the row's
// range and step for a number, a colour editor for a colour, a checkbox for on/off, a drag for a
// vector (by dragStep when the row has no step). A value that breaks the row's rule is not
// taken. Returns whether owner changed.
template <class Owner>
bool parameterWidget(const Parameter& parameter, Owner& owner, float dragStep = 0.01f) {
    ParamValue value = getParam(parameter, owner);
    std::string label(scriptName(parameter));
    const Slider& slider = parameter.slider;
    bool changed = false;
    switch (parameter.type) {
        case ParamType::Choice: {
            auto current = std::get<std::string_view>(value);
            if (ImGui::BeginCombo(label.c_str(), std::string(current).c_str())) {
                for (std::string_view choice : parameter.choices)
                    if (ImGui::Selectable(std::string(choice).c_str(), choice == current)) {
                        value = choice;
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case ParamType::Number: {
            auto& v = std::get<float>(value);
            if (slider.max > slider.min)
                changed = ImGui::SliderFloat(label.c_str(), &v, slider.min, slider.max,
                                             slider.step >= 1 ? "%.0f" : "%.3f",
                                             slider.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
            else
                changed = ImGui::DragFloat(label.c_str(), &v, dragStep);
            break;
        }
        case ParamType::WholeNumber: {
            if (!(slider.max > slider.min)) break;
            changed = ImGui::SliderInt(label.c_str(), &std::get<int>(value),
                                       static_cast<int>(slider.min), static_cast<int>(slider.max));
            break;
        }
        case ParamType::OnOff:
            changed = ImGui::Checkbox(label.c_str(), &std::get<bool>(value));
            break;
        case ParamType::Colour:
            changed = colourEdit(label.c_str(), std::get<Vec3>(value));
            break;
        case ParamType::Vector:
        case ParamType::Direction:
        case ParamType::Attenuation: {
            float step = slider.step > 0 ? slider.step : dragStep;
            changed = ImGui::DragFloat3(label.c_str(), &std::get<Vec3>(value).x, step, slider.min,
                                        slider.max, "%.3f");
            break;
        }
        case ParamType::Terms: {
            auto& terms = std::get<TermMask>(value);
            ImGui::Text("terms");
            const std::pair<const char*, bool*> boxes[] = {{"ambient##term", &terms.ambient},
                                                           {"diffuse##term", &terms.diffuse},
                                                           {"specular##term", &terms.specular},
                                                           {"emission##term", &terms.emission}};
            for (const auto& [name, flag] : boxes) {
                ImGui::SameLine();
                changed |= ImGui::Checkbox(name, flag);
            }
            break;
        }
        case ParamType::Size:
        case ParamType::Light:
            break;  // the window's size is the image size; lights have their own section
    }
    if (!changed || !paramViolation(parameter, value).empty()) return false;
    setParam(parameter, owner, value);
    return true;
}

// The widgets of every viewer row of table whose owner is kind.
template <class Owner>
void parameterWidgets(std::string_view table, Owner& owner, ParamOwner kind) {
    for (const Parameter* parameter : parametersOfTable(table))
        if (parameter->viewer && !parameter->shorthand && parameter->type != ParamType::Light &&
            parameter->access.owner == kind)
            parameterWidget(*parameter, owner);
}

// Frame-time figures for the panel.
struct FrameTimes {
    double renderMs = 0;   // the last render (the CPU renderer alone, on the worker)
    double overlayMs = 0;  // its overlays, drawn on the worker after it
    double uploadMs = 0;   // the texture updated with the image
    double windowMs = 0;   // drawing the panel and presenting the window, last frame
    std::uint64_t triangles = 0;
    int renderedWidth = 0, renderedHeight = 0;

    // Rendering overlaps drawing the window, so a new image comes every
    // max(render + overlays, upload + window) milliseconds while the scene keeps changing.
    double framesPerSecond() const {
        double ms = std::max(renderMs + overlayMs, uploadMs + windowMs);
        return ms > 0 ? 1000.0 / ms : 0.0;
    }
};

// `measure frames N`: N new images, rendered back to back on the worker while the window
// keeps presenting. frameMs holds the intervals between new images (what a user sees as the
// frame rate), renderMs each image's render time.
struct Measurement {
    int framesLeft = 0;
    int divisor = 1;
    std::vector<double> renderMs, overlayMs, uploadMs, frameMs;
    Clock::time_point lastImage;
};

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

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

// Writes the renderer's current target (the whole window, panel included) as a PNG. Must run
// before SDL_RenderPresent, after which the back buffer's contents are undefined.
void writeWindowScreenshot(SDL_Renderer* renderer, const std::string& path) {
    int width = 0, height = 0;
    SDL_GetRendererOutputSize(renderer, &width, &height);
    Image image(width, height);
    if (SDL_RenderReadPixels(renderer, nullptr, SDL_PIXELFORMAT_RGB24, image.pixels.data(),
                             width * 3) != 0)
        throw Error(ErrorKind::Output,
                    path + ": cannot read the window's pixels: " + SDL_GetError());
    writePng(image, path);
}

class ViewerWindow {
public:
    ViewerWindow(ViewerState& state, const Script* script, WindowResources& resources)
        : state_(state),
          script_(script),
          sdl_(resources),
          // A finished image wakes the event loop (SDL_PushEvent may be called from any thread).
          worker_([] {
              SDL_Event event{};
              event.type = SDL_USEREVENT;
              SDL_PushEvent(&event);
          }) {
        scenePath_ = "view.toml";
        screenshotPath_ = "screenshot.png";
        if (!state_.scene.objects.empty()) openPath_ = state_.scene.objects.front().mesh;
    }

    void run() {
        bool done = false;
        int framesDrawn = 0;
        while (!done) {
            done = handleEvents();
            // The script starts once the panel has been laid out (ImGui sizes new windows over
            // their first frames).
            if (script_ && framesDrawn >= 2) done = runScriptUntilFrame() || done;
            bool interacting = isInteracting();
            updateImage(interacting);
            auto drawStart = Clock::now();
            drawFrame();
            if (!pendingScreenshot_.empty()) {
                writeWindowScreenshot(sdl_.renderer, pendingScreenshot_);
                pendingScreenshot_.clear();
            }
            SDL_RenderPresent(sdl_.renderer);
            ++framesDrawn;
            times_.windowMs = millisecondsSince(drawStart);
            if (waitFrames_ > 0) --waitFrames_;
            // Nothing to draw until an event comes: sleep instead of spinning (the machine is
            // shared, and drawing the panel again would take time from the renderer). The
            // worker's "done" event wakes the loop; so does the refine after a drag, within
            // kRefineAfterMs.
            bool scriptRunning = script_ && measurement_.framesLeft == 0;
            if (!scriptRunning && (worker_.busy() || !needsNewImage(interacting)))
                SDL_WaitEventTimeout(nullptr, static_cast<int>(kRefineAfterMs));
        }
        worker_.wait();
    }

private:
    // --- input ---------------------------------------------------------------------------

    bool handleEvents() {
        bool quit = false;
        SDL_Event event;
        ImGuiIO& io = ImGui::GetIO();
        while (SDL_PollEvent(&event)) {
            ImGui_ImplSDL2_ProcessEvent(&event);
            switch (event.type) {
                case SDL_QUIT:
                    quit = true;
                    break;
                case SDL_WINDOWEVENT:
                    if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) fitImageToWindow();
                    break;
                case SDL_DROPFILE:
                    if (event.drop.file) {
                        openPath_ = event.drop.file;
                        SDL_free(event.drop.file);
                        bool opened = openFile(openPath_);
                        // A script's `open` arrives as a drop: report a failure with its line
                        // (the window, as for a user, keeps the previous scene and goes on).
                        if (!opened && droppedByScriptLine_ > 0)
                            std::fprintf(
                                stderr, "shadelab view: %s\n",
                                locate(script_->path, droppedByScriptLine_, state_.status).c_str());
                        droppedByScriptLine_ = 0;
                    }
                    break;
                case SDL_MOUSEBUTTONDOWN:
                    if (!io.WantCaptureMouse && event.button.x < state_.imageWidth()) {
                        PointerButton button =
                            event.button.button == SDL_BUTTON_LEFT     ? PointerButton::Left
                            : event.button.button == SDL_BUTTON_MIDDLE ? PointerButton::Middle
                                                                       : PointerButton::Right;
                        bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
                        float x = static_cast<float>(event.button.x) + 0.5f;
                        float y = static_cast<float>(event.button.y) + 0.5f;
                        int light = scriptDragsLight_ >= 0 ? scriptDragsLight_ : leftDragsLight_;
                        if (button == PointerButton::Left && !shift && light >= 0)
                            state_.pointerDownOnLight(static_cast<std::size_t>(light), x, y);
                        else
                            state_.pointerDown(button, x, y, shift);
                    }
                    break;
                case SDL_MOUSEMOTION:
                    if (state_.dragMode() != DragMode::None) {
                        state_.pointerMove(static_cast<float>(event.motion.x) + 0.5f,
                                           static_cast<float>(event.motion.y) + 0.5f);
                        lastInput_ = Clock::now();
                    } else if (ImGui::IsAnyItemActive()) {
                        lastInput_ = Clock::now();  // a slider being dragged
                    }
                    break;
                case SDL_MOUSEBUTTONUP:
                    state_.pointerUp();
                    scriptDragsLight_ = -1;
                    break;
                case SDL_MOUSEWHEEL:
                    if (!io.WantCaptureMouse) {
                        int mx = 0, my = 0;
                        SDL_GetMouseState(&mx, &my);
                        if (mx < state_.imageWidth()) {
                            state_.wheel(event.wheel.preciseY);
                            lastInput_ = Clock::now();
                        }
                    }
                    break;
                case SDL_KEYDOWN:
                    if (io.WantCaptureKeyboard) break;
                    if (event.key.keysym.sym == SDLK_ESCAPE) {
                        quit = true;
                    } else if (event.key.keysym.sym < 128) {
                        state_.key(static_cast<char>(event.key.keysym.sym));
                    }
                    break;
                default:
                    break;
            }
        }
        return quit;
    }

    void fitImageToWindow() {
        int width = 0, height = 0;
        SDL_GetWindowSize(sdl_.window, &width, &height);
        state_.setImageSize(std::max(1, width - kPanelWidth), std::max(1, height));
    }

    // The mouse moved (dragging on the image or a slider) or the wheel turned within the last
    // kRefineAfterMs: the image renders at reduced size until the mouse stops.
    bool isInteracting() const { return millisecondsSince(lastInput_) < kRefineAfterMs; }

    // --- the script ------------------------------------------------------------------------

    // Runs steps until one needs the window (a screenshot of it, frames to wait or measure);
    // returns true when the script has ended and the window should close.
    bool runScriptUntilFrame() {
        if (waitFrames_ > 0 || measurement_.framesLeft > 0 || !pendingScreenshot_.empty())
            return false;
        worker_.wait();  // a step may open a file, replacing the meshes the worker reads
        while (nextStep_ < script_->steps.size()) {
            const ScriptStep& step = script_->steps[nextStep_++];
            WindowRequest request =
                applyScriptStep(state_, renderer_, step, script_->path, InputDelivery::ToWindow);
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
    void pushGesture(const PointerGesture& gesture) {
        int x = static_cast<int>(std::floor(gesture.x)),
            y = static_cast<int>(std::floor(gesture.y));
        int dx = static_cast<int>(std::lround(gesture.by.x));
        int dy = static_cast<int>(std::lround(gesture.by.y));
        SDL_WarpMouseInWindow(sdl_.window, x + dx, y + dy);
        scriptDragsLight_ = gesture.lightWithoutMarker;
        Uint8 button = gesture.button == PointerButton::Left     ? SDL_BUTTON_LEFT
                       : gesture.button == PointerButton::Middle ? SDL_BUTTON_MIDDLE
                                                                 : SDL_BUTTON_RIGHT;
        Uint32 windowId = SDL_GetWindowID(sdl_.window);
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
        up.button = SDL_MouseButtonEvent{SDL_MOUSEBUTTONUP,
                                         SDL_GetTicks(),
                                         windowId,
                                         0,
                                         button,
                                         SDL_RELEASED,
                                         1,
                                         0,
                                         x + dx,
                                         y + dy};
        SDL_PushEvent(&up);
    }

    void pushWheel(float steps) {
        SDL_WarpMouseInWindow(sdl_.window, state_.imageWidth() / 2, state_.imageHeight() / 2);
        SDL_Event event{};
        event.wheel.type = SDL_MOUSEWHEEL;
        event.wheel.windowID = SDL_GetWindowID(sdl_.window);
        event.wheel.y = static_cast<Sint32>(std::lround(steps));
        event.wheel.preciseY = steps;
        event.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
        SDL_PushEvent(&event);
    }

    void pushDrop(const std::string& path, int scriptLine) {
        SDL_Event event{};
        event.drop.type = SDL_DROPFILE;
        event.drop.windowID = SDL_GetWindowID(sdl_.window);
        event.drop.file = SDL_strdup(path.c_str());  // handleEvents frees it, as SDL's own
        droppedByScriptLine_ = scriptLine;
        SDL_PushEvent(&event);
    }

    void pushKey(char key) {
        SDL_Event event{};
        event.key.type = SDL_KEYDOWN;
        event.key.windowID = SDL_GetWindowID(sdl_.window);
        event.key.state = SDL_PRESSED;
        event.key.keysym.sym = static_cast<SDL_Keycode>(key);
        SDL_PushEvent(&event);
        event.key.type = SDL_KEYUP;
        event.key.state = SDL_RELEASED;
        SDL_PushEvent(&event);
    }

    // --- rendering ---------------------------------------------------------------------------

    // What the image depends on: the scene's text (exact: floats are written to round trip,
    // and it holds the resolution), the meshes' generation, and the overlays.
    std::string renderKey(int divisor) const {
        const OverlayFlags& o = state_.overlays;
        return sceneToToml(state_.toScene(divisor)) + "\n#" +
               std::to_string(state_.meshGeneration) + " " + std::to_string(o.wireframe) +
               std::to_string(o.faceNormals) + std::to_string(o.vertexNormals) +
               std::to_string(o.lightMarkers) + " " + std::to_string(state_.draggedLight());
    }

    int divisorFor(bool interacting) const {
        if (measurement_.framesLeft > 0) return measurement_.divisor;
        // In a script every step is instantaneous: full resolution.
        return interacting && !script_ ? kDragDivisor : 1;
    }

    bool needsNewImage(bool interacting) const {
        return renderKey(divisorFor(interacting)) != submittedKey_;
    }

    // Starts rendering the current state, overlays included: the worker draws them over the
    // image it rendered, with the same camera, and off this thread (the wireframe of a large
    // mesh takes as long as the render).
    void submit(const std::string& key, int divisor) {
        RenderJob job{state_.toScene(divisor), &state_.meshes, state_.meshGeneration, key, {}};
        job.overlay = [snapshot = state_.overlaySnapshot(divisor), meshes = &state_.meshes,
                       cache = &depthCache_](Image& image) {
            drawOverlays(image, snapshot, *meshes, cache);
        };
        worker_.submit(std::move(job));
        submittedKey_ = key;
    }

    // Takes the worker's finished image, if any; returns whether there was one.
    bool collectResult() {
        std::optional<RenderResult> result = worker_.take();
        if (!result) return false;
        if (!result->error.empty()) {
            // An impossible camera or an over-limit size: say so, keep the last image.
            state_.status = result->error;
            state_.statusIsError = renderFailed_ = true;
        } else {
            lastRender_ = std::move(result->image);
            times_.renderMs = result->renderMs;
            times_.overlayMs = result->overlayMs;
            times_.triangles = result->stats.trianglesIn;
            times_.renderedWidth = lastRender_.width;
            times_.renderedHeight = lastRender_.height;
            if (renderFailed_) {
                state_.status.clear();
                state_.statusIsError = renderFailed_ = false;
            }
        }
        textureStale_ = true;
        if (measurement_.framesLeft > 0) {
            auto now = Clock::now();
            if (!measurement_.renderMs.empty())
                measurement_.frameMs.push_back(
                    std::chrono::duration<double, std::milli>(now - measurement_.lastImage)
                        .count());
            measurement_.lastImage = now;
            measurement_.renderMs.push_back(result->renderMs);
            measurement_.overlayMs.push_back(result->overlayMs);
            if (--measurement_.framesLeft == 0) printMeasurement(measurement_, state_, times_);
        }
        return true;
    }

    // Shows the newest image: collects the worker's result, starts the next render when the
    // scene changed (or always, while measuring) and the worker is idle, and redraws the
    // overlays and the texture when either changed.
    void updateImage(bool interacting) {
        collectResult();
        bool measuring = measurement_.framesLeft > 0;
        int divisor = divisorFor(interacting);
        std::string key = renderKey(divisor);
        if (script_ && !measuring) {
            // A step after this one (a screenshot) must see this state: render it now.
            if (key != submittedKey_) {
                submit(key, divisor);
                worker_.wait();
                collectResult();
            }
        } else if (!worker_.busy() && (key != submittedKey_ || measuring)) {
            submit(key, divisor);
        }
        if (!textureStale_) return;
        auto start = Clock::now();
        texture_.upload(sdl_.renderer, lastRender_);
        times_.uploadMs = millisecondsSince(start);
        if (measuring) measurement_.uploadMs.push_back(times_.uploadMs);
        textureStale_ = false;
    }

    // Opens a file once the worker no longer reads the meshes that opening replaces.
    bool openFile(const std::string& path) {
        worker_.wait();
        return state_.open(path);
    }

    // --- drawing -------------------------------------------------------------------------------

    void drawFrame() {
        ImGui_ImplSDLRenderer_NewFrame();
        ImGui_ImplSDL2_NewFrame(sdl_.window);
        ImGui::NewFrame();
        drawPanel();
        ImGui::Render();
        SDL_SetRenderDrawColor(sdl_.renderer, 30, 30, 30, 255);
        SDL_RenderClear(sdl_.renderer);
        if (texture_.texture) {
            SDL_Rect target{0, 0, state_.imageWidth(), state_.imageHeight()};
            SDL_RenderCopy(sdl_.renderer, texture_.texture, nullptr, &target);
        }
        ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
    }

    void drawPanel() {
        int windowWidth = 0, windowHeight = 0;
        SDL_GetWindowSize(sdl_.window, &windowWidth, &windowHeight);
        ImGui::SetNextWindowPos(ImVec2(static_cast<float>(windowWidth - kPanelWidth), 0));
        ImGui::SetNextWindowSize(
            ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(windowHeight)));
        ImGui::Begin(
            "Shadelab", nullptr,
            ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
        ImGui::PushItemWidth(200);
        drawStatsSection();
        drawFileSection();
        drawShadingSection();
        drawMaterialSection();
        drawLightsSection();
        drawViewSection();
        ImGui::PopItemWidth();
        ImGui::End();
    }

    void drawStatsSection() {
        ImGui::Text("render %.1f ms   window %.1f ms   %.0f fps",
                    times_.renderMs + times_.overlayMs, times_.uploadMs + times_.windowMs,
                    times_.framesPerSecond());
        ImGui::Text("%llu triangles   %dx%d%s", static_cast<unsigned long long>(times_.triangles),
                    times_.renderedWidth, times_.renderedHeight,
                    times_.renderedWidth < state_.imageWidth() ? " (dragging: half size)" : "");
        if (!state_.status.empty()) {
            ImVec4 colour = state_.statusIsError ? ImVec4(1.0f, 0.35f, 0.3f, 1.0f)
                                                 : ImVec4(0.6f, 0.9f, 0.6f, 1.0f);
            ImGui::PushStyleColor(ImGuiCol_Text, colour);
            ImGui::TextWrapped("%s", state_.status.c_str());
            ImGui::PopStyleColor();
        }
    }

    void drawFileSection() {
        if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;
        ImGui::InputTextWithHint("##open", "mesh or scene file", &openPath_);
        ImGui::SameLine();
        if (ImGui::Button("Open")) openFile(openPath_);
        ImGui::InputText("##scene", &scenePath_);
        ImGui::SameLine();
        if (ImGui::Button("Save scene")) {
            try {
                state_.saveScene(scenePath_);
                state_.status = "saved " + scenePath_;
                state_.statusIsError = false;
            } catch (const Error& e) {
                state_.status = e.what();
                state_.statusIsError = true;
            }
        }
        ImGui::InputText("##png", &screenshotPath_);
        ImGui::SameLine();
        if (ImGui::Button("Save PNG")) {
            try {
                writePng(state_.render(renderer_), screenshotPath_);
                state_.status = "saved " + screenshotPath_ + " (the full-size render)";
                state_.statusIsError = false;
            } catch (const Error& e) {
                state_.status = e.what();
                state_.statusIsError = true;
            }
        }
    }

    void drawShadingSection() {
        if (!ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) return;
        parameterWidgets("render", state_.scene, ParamOwner::Scene);
        RenderOptions& o = state_.scene.options;
        ImGui::Text("alone:");
        const char* alone[] = {"ambient##alone", "diffuse##alone", "specular##alone", "all"};
        for (int i = 0; i < 4; ++i) {
            ImGui::SameLine();
            if (ImGui::SmallButton(alone[i])) {
                bool all = i == 3;
                o.terms = TermMask{o.terms.emission, all || i == 0, all || i == 1, all || i == 2};
            }
        }
    }

    void drawMaterialSection() {
        if (!ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) return;
        if (state_.scene.objects.empty()) {
            ImGui::TextDisabled("no object: open a mesh or a scene");
            return;
        }
        if (state_.scene.objects.size() > 1) {
            int selected = static_cast<int>(state_.selectedObject);
            if (ImGui::SliderInt("object", &selected, 0,
                                 static_cast<int>(state_.scene.objects.size()) - 1))
                state_.selectedObject = static_cast<std::size_t>(selected);
        }
        state_.selectedObject = std::min(state_.selectedObject, state_.scene.objects.size() - 1);
        Material& m = state_.scene.objects[state_.selectedObject].material;
        parameterWidgets("material", m, ParamOwner::Material);
        parameterWidgets("", state_.scene, ParamOwner::Scene);  // ambient
    }

    void drawLightsSection() {
        if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
        std::vector<Light>& lights = state_.scene.lights;
        if (ImGui::SmallButton("+ point")) state_.addLight(LightKind::Point);
        ImGui::SameLine();
        if (ImGui::SmallButton("+ directional")) state_.addLight(LightKind::Directional);
        ImGui::SameLine();
        if (ImGui::SmallButton("+ spot")) state_.addLight(LightKind::Spot);
        if (lights.empty()) ImGui::TextDisabled("none: the renderer adds one near the camera");
        // Left drag on the image: orbit (or the light whose marker is under the mouse), or
        // always one light (for a light without a marker on screen).
        std::string current = leftDragsLight_ < 0 ? std::string("orbit / marker")
                                                  : "light " + std::to_string(leftDragsLight_);
        if (leftDragsLight_ >= static_cast<int>(lights.size())) leftDragsLight_ = -1;
        if (ImGui::BeginCombo("left drag", current.c_str())) {
            if (ImGui::Selectable("orbit / marker", leftDragsLight_ < 0)) leftDragsLight_ = -1;
            for (std::size_t i = 0; i < lights.size(); ++i) {
                std::string label = "light " + std::to_string(i);
                if (ImGui::Selectable(label.c_str(), leftDragsLight_ == static_cast<int>(i)))
                    leftDragsLight_ = static_cast<int>(i);
            }
            ImGui::EndCombo();
        }
        int remove = -1;
        for (std::size_t i = 0; i < lights.size(); ++i) {
            Light& light = lights[i];
            ImGui::PushID(static_cast<int>(i));
            std::string title = "light " + std::to_string(i) + " (" +
                                std::string(nameOf(kLightKindNames, light.kind)) + ")";
            if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
                // The keys its kind uses; positions drag by a hundredth of the scene's size.
                float positionStep = state_.sceneRadius() * 0.01f;
                for (const Parameter* parameter : parametersOfTable("light"))
                    if (!parameter->shorthand && lightKindUsesKey(light.kind, parameter->key))
                        parameterWidget(*parameter, light,
                                        parameter->key == "position" ? positionStep : 0.01f);
                if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
        if (remove >= 0) state_.removeLight(static_cast<std::size_t>(remove));
    }

    void drawViewSection() {
        if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
        OverlayFlags& o = state_.overlays;
        ImGui::Checkbox("wireframe", &o.wireframe);
        ImGui::SameLine();
        ImGui::Checkbox("light markers", &o.lightMarkers);
        ImGui::Checkbox("face normals", &o.faceNormals);
        ImGui::SameLine();
        ImGui::Checkbox("vertex normals", &o.vertexNormals);
        parameterWidgets("output", state_.scene, ParamOwner::Scene);
        ImGui::SliderFloat("fov (deg)", &state_.orbit.fovYDeg, 5.0f, 120.0f, "%.0f");
        if (ImGui::Button("Reframe (r)")) state_.reframe();
        ImGui::TextWrapped(
            "Left drag: orbit, or move the light under the mouse. Right / middle / shift-drag: "
            "pan. Wheel: zoom. Keys: r reframe, w wireframe, f n normals, l markers, 1 2 3 "
            "shading. Drop a mesh or a .toml scene on the window.");
    }

    ViewerState& state_;
    const Script* script_;
    WindowResources& sdl_;
    Renderer renderer_;  // this thread's, for `screenshot image` and "Save PNG"
    RenderWorker worker_;
    ImageTexture texture_;
    Image lastRender_;
    OverlayDepthCache depthCache_;  // used by the worker only (one job at a time)
    std::string submittedKey_;
    bool textureStale_ = false;
    bool renderFailed_ = false;
    FrameTimes times_;
    Measurement measurement_;
    Clock::time_point lastInput_{};
    std::size_t nextStep_ = 0;
    int waitFrames_ = 0;
    std::string pendingScreenshot_;
    int leftDragsLight_ = -1;
    int scriptDragsLight_ = -1;    // a script's drag of a light without a marker on screen
    int droppedByScriptLine_ = 0;  // the script line whose `open` is the pending drop
    std::string openPath_, scenePath_, screenshotPath_;
};

void reportNoWindow(const std::string& reason) {
    std::fprintf(stderr,
                 "shadelab view: cannot open a window: %s; set DISPLAY or use `shadelab render`\n",
                 reason.c_str());
}

bool environmentSet(const char* name) {
    const char* value = std::getenv(name);
    return value && *value;
}

}  // namespace

int runViewerWindow(ViewerState& state, const Script* script) {
    WindowResources resources;
    // Without any display SDL would fall back to its offscreen driver (a window nobody sees,
    // which never closes) after libwayland has printed its own complaint: say it at once. An
    // explicit SDL_VIDEODRIVER (offscreen included) is the user's choice and is respected.
    const bool driverChosen = environmentSet("SDL_VIDEODRIVER");
    if (!driverChosen && !environmentSet("DISPLAY") && !environmentSet("WAYLAND_DISPLAY")) {
        reportNoWindow("no display (neither DISPLAY nor WAYLAND_DISPLAY is set)");
        return kExitNoDisplay;
    }
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        reportNoWindow(SDL_GetError());
        return kExitNoDisplay;
    }
    resources.sdl = true;
    std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
    if (!driverChosen && (driver == "offscreen" || driver == "dummy")) {
        reportNoWindow("no display (SDL found only its " + driver + " video driver)");
        return kExitNoDisplay;
    }
    resources.window = SDL_CreateWindow("Shadelab", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                        state.imageWidth() + kPanelWidth, state.imageHeight(),
                                        SDL_WINDOW_RESIZABLE);
    if (resources.window) resources.renderer = SDL_CreateRenderer(resources.window, -1, 0);
    if (!resources.window || !resources.renderer) {
        std::fprintf(stderr,
                     "shadelab view: cannot open a window: %s; set DISPLAY or use `shadelab "
                     "render`\n",
                     SDL_GetError());
        return kExitNoDisplay;
    }
    // Drop events are on by default in SDL 2, but say so: the viewer opens dropped files.
    SDL_EventState(SDL_DROPFILE, SDL_ENABLE);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    resources.imgui = true;
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    resources.imguiSdl = ImGui_ImplSDL2_InitForSDLRenderer(resources.window);
    resources.imguiRenderer = ImGui_ImplSDLRenderer_Init(resources.renderer);

    ViewerWindow window(state, script, resources);
    // The window may have come out smaller than asked (a small screen): fit the image to it.
    int width = 0, height = 0;
    SDL_GetWindowSize(resources.window, &width, &height);
    if (width != state.imageWidth() + kPanelWidth || height != state.imageHeight())
        state.setImageSize(std::max(1, width - kPanelWidth), std::max(1, height));
    window.run();
    return 0;
}

}  // namespace shadelab
