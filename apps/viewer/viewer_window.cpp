// The viewer's window (viewer_window.h): SDL2 for the window, input and an SDL_Renderer (which
// works without OpenGL, e.g. on Xvfb, where SDL picks its software renderer), Dear ImGui for
// the panel (viewer_panel.h). The CPU renderer's image goes to a streaming texture. The image is
// rendered on a RenderWorker thread, only when the scene, the size or the meshes changed, while
// this thread handles input and presents: a new image then costs the longer of the two, not
// their sum. A script (script_player.h) runs on this thread; before each screenshot the image of
// the current state is waited for.
#include "viewer/viewer_window.h"

#include <SDL.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "imgui.h"
#include "imgui_impl_sdl.h"
#include "imgui_impl_sdlrenderer.h"
#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"
#include "shadelab/viewer/render_worker.h"
#include "viewer/script_player.h"
#include "viewer/viewer_panel.h"

namespace shadelab {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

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
    ViewerWindow(ViewerState& state, const Script* script, ViewerExercise* exercise,
                 WindowResources& resources)
        : state_(state),
          exercise_(exercise),
          sdl_(resources),
          // A finished image wakes the event loop (SDL_PushEvent may be called from any thread).
          worker_([] {
              SDL_Event event{};
              event.type = SDL_USEREVENT;
              SDL_PushEvent(&event);
          }),
          panel_(state_, renderer_, times_,
                 [this](const std::string& path) { return openFile(path); }) {
        if (script) player_.emplace(*script, state_, renderer_, sdl_.window, exercise_);
        panel_.setExercise(exercise_);
    }

    void run() {
        bool done = false;
        int framesDrawn = 0;
        while (!done) {
            done = handleEvents();
            // The script starts once the panel has been laid out (ImGui sizes new windows over
            // their first frames).
            if (player_ && framesDrawn >= 2 && !player_->waiting()) {
                worker_.wait();  // a step may open a file, replacing the meshes the worker reads
                done = player_->runUntilFrame() || done;
            }
            bool interacting = isInteracting();
            updateImage(interacting);
            // The exercise's target and score follow once the mouse rests (they take renders
            // of their own, on this thread).
            if (exercise_ && (!interacting || player_)) updateExercise();
            auto drawStart = Clock::now();
            drawFrame();
            if (player_ && !player_->pendingScreenshot().empty()) {
                writeWindowScreenshot(sdl_.renderer, player_->pendingScreenshot());
                player_->screenshotTaken();
            }
            SDL_RenderPresent(sdl_.renderer);
            ++framesDrawn;
            times_.windowMs = millisecondsSince(drawStart);
            if (player_) player_->frameDrawn();
            // Nothing to draw until an event comes: sleep instead of spinning (the machine is
            // shared, and drawing the panel again would take time from the renderer). The
            // worker's "done" event wakes the loop; so does the refine after a drag, within
            // kRefineAfterMs.
            bool scriptRunning = player_ && !measuring();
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
                        panel_.setOpenPath(event.drop.file);
                        SDL_free(event.drop.file);
                        bool opened = openFile(panel_.openPath());
                        // A script's `open` arrives as a drop.
                        if (player_) player_->dropHandled(opened);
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
                        int light = player_ && player_->draggedLight() >= 0
                                        ? player_->draggedLight()
                                        : panel_.leftDragsLight();
                        if (button == PointerButton::Left && !shift && light >= 0)
                            state_.pointerDownOnLight(static_cast<std::size_t>(light), x, y);
                        else
                            state_.pointerDown(button, x, y, shift);
                    }
                    break;
                case SDL_MOUSEMOTION:
                    if (state_.dragMode() != DragMode::None) {
                        // A press that has not left the click's slop moves nothing: no
                        // half-size image for it.
                        std::uint64_t before = state_.revision();
                        state_.pointerMove(static_cast<float>(event.motion.x) + 0.5f,
                                           static_cast<float>(event.motion.y) + 0.5f);
                        if (state_.revision() != before) lastInput_ = Clock::now();
                    } else if (ImGui::IsAnyItemActive()) {
                        lastInput_ = Clock::now();  // a slider being dragged
                    }
                    break;
                case SDL_MOUSEBUTTONUP:
                    state_.pointerUp();
                    if (player_) player_->dragEnded();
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
                    } else if (exercise_ && event.key.keysym.sym == SDLK_t) {
                        exercise_->showNext();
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

    // --- rendering ---------------------------------------------------------------------------

    // What the image depends on: the state's revision (which every change to the scene, the
    // camera, the meshes or the overlays counts) and the size it is rendered at.
    std::string renderKey(int divisor) const {
        return std::to_string(state_.revision()) + "/" + std::to_string(divisor);
    }

    int divisorFor(bool interacting) const {
        if (measuring()) return player_->measurement().divisor;
        // In a script every step is instantaneous: full resolution.
        return interacting && !player_ ? kDragDivisor : 1;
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
        if (measuring()) {
            Measurement& m = player_->measurement();
            auto now = Clock::now();
            if (!m.renderMs.empty())
                m.frameMs.push_back(
                    std::chrono::duration<double, std::milli>(now - m.lastImage).count());
            m.lastImage = now;
            m.renderMs.push_back(result->renderMs);
            m.overlayMs.push_back(result->overlayMs);
            if (--m.framesLeft == 0) printMeasurement(m, state_, times_);
        }
        return true;
    }

    // Shows the newest image: collects the worker's result, starts the next render when the
    // scene changed (or always, while measuring) and the worker is idle, and redraws the
    // overlays and the texture when either changed.
    void updateImage(bool interacting) {
        collectResult();
        bool measuring = this->measuring();
        int divisor = divisorFor(interacting);
        std::string key = renderKey(divisor);
        if (player_ && !measuring) {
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
        if (measuring) player_->measurement().uploadMs.push_back(times_.uploadMs);
        textureStale_ = false;
    }

    void updateExercise() {
        exercise_->update(state_, renderer_);
        if (exercise_->generation() == exerciseGeneration_) return;
        targetTexture_.upload(sdl_.renderer, exercise_->target());
        differenceTexture_.upload(sdl_.renderer, exercise_->difference());
        panel_.setExerciseTextures(targetTexture_.texture, differenceTexture_.texture);
        exerciseGeneration_ = exercise_->generation();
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
        int windowWidth = 0, windowHeight = 0;
        SDL_GetWindowSize(sdl_.window, &windowWidth, &windowHeight);
        panel_.draw(windowWidth, windowHeight);
        ImGui::Render();
        SDL_SetRenderDrawColor(sdl_.renderer, 30, 30, 30, 255);
        SDL_RenderClear(sdl_.renderer);
        // The image area: the render, or in an exercise the target or the difference.
        SDL_Texture* shown = texture_.texture;
        if (exercise_ && exercise_->show == ExerciseShow::Target && targetTexture_.texture)
            shown = targetTexture_.texture;
        if (exercise_ && exercise_->show == ExerciseShow::Difference && differenceTexture_.texture)
            shown = differenceTexture_.texture;
        if (shown) {
            SDL_Rect target{0, 0, state_.imageWidth(), state_.imageHeight()};
            SDL_RenderCopy(sdl_.renderer, shown, nullptr, &target);
        }
        ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
    }

    // A script's `measure frames` is under way.
    bool measuring() const { return player_ && player_->measurement().framesLeft > 0; }

    ViewerState& state_;
    ViewerExercise* exercise_;  // --exercise, or null
    ImageTexture targetTexture_, differenceTexture_;
    std::uint64_t exerciseGeneration_ = ~std::uint64_t(0);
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
    Clock::time_point lastInput_{};
    ViewerPanel panel_;
    std::optional<ScriptPlayer> player_;  // when a script is given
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

int runViewerWindow(ViewerState& state, const Script* script, ViewerExercise* exercise) {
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
    // A --size larger than the screen would open a window reaching past its edges: the image is
    // scaled down to fit the display's usable area (without docks and panels), and rendered at
    // the size it is shown at, as after any resize.
    SDL_Rect usable{};
    if (SDL_GetDisplayUsableBounds(0, &usable) == 0) {
        ImageSize fitted = imageSizeWithinBounds(state.imageWidth(), state.imageHeight(),
                                                 kPanelWidth, usable.w, usable.h);
        if (fitted.width != state.imageWidth() || fitted.height != state.imageHeight())
            state.setImageSize(fitted.width, fitted.height);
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

    ViewerWindow window(state, script, exercise, resources);
    // The window may have come out smaller than asked (a small screen): fit the image to it.
    int width = 0, height = 0;
    SDL_GetWindowSize(resources.window, &width, &height);
    if (width != state.imageWidth() + kPanelWidth || height != state.imageHeight())
        state.setImageSize(std::max(1, width - kPanelWidth), std::max(1, height));
    window.run();
    return 0;
}

}  // namespace shadelab
