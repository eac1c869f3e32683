// The viewer's panel: the ImGui widgets beside the image. The parameter widgets are made from
// the parameter table's viewer rows (a combo for a choice, a slider with the row's range and step,
// a colour editor, a checkbox); the rest is the panel's own (files, lights, overlays, figures).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "shadelab/render/renderer.h"
#include "shadelab/viewer/viewer_exercise.h"
#include "shadelab/viewer/viewer_state.h"

namespace shadelab {

// The panel's width in pixels, at the right of the window; the image fills the rest.
constexpr int kPanelWidth = 380;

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

class ViewerPanel {
public:
    // openFile opens a mesh or a scene the way the window does (after its worker is idle).
    ViewerPanel(ViewerState& state, Renderer& renderer, const FrameTimes& times,
                std::function<bool(const std::string&)> openFile)
        : state_(state), renderer_(renderer), times_(times), openFile_(std::move(openFile)) {
        if (!state_.scene.objects.empty()) openPath_ = state_.scene.objects.front().mesh;
    }

    // Draws the panel at the right edge of a window of windowWidth x windowHeight pixels,
    // within an ImGui frame.
    void draw(int windowWidth, int windowHeight);
    // The light that a left drag on the image moves whatever is under the mouse; -1 for none.
    int leftDragsLight() const { return leftDragsLight_; }
    // The path shown in the panel's open field (a file dropped on the window).
    void setOpenPath(const std::string& path) { openPath_ = path; }
    const std::string& openPath() const { return openPath_; }
    // The exercise shown at the top of the panel (null: none), and the window's textures of its
    // target and difference images (SDL_Texture pointers, as ImGui's SDL renderer takes them).
    void setExercise(ViewerExercise* exercise) { exercise_ = exercise; }
    void setExerciseTextures(void* target, void* difference) {
        targetTexture_ = target;
        differenceTexture_ = difference;
    }

private:
    void drawStatsSection();
    void drawExerciseSection();
    void drawFileSection();
    void drawShadingSection();
    void drawMaterialSection();
    void drawLightsSection();
    void drawViewSection();
    // The explained pixel's window over the image (ViewerState::explainAt), placed on the half
    // of the image away from the pixel so that its arrows stay in sight.
    void drawExplainWindow();

    ViewerState& state_;
    Renderer& renderer_;  // the window thread's, for "Save PNG"
    const FrameTimes& times_;
    std::function<bool(const std::string&)> openFile_;
    bool changed_ = false;  // a widget of this frame edited the state
    int leftDragsLight_ = -1;
    long long placedForPixel_ = -1;
    ViewerExercise* exercise_ = nullptr;
    void* targetTexture_ = nullptr;
    void* differenceTexture_ = nullptr;  // the explained pixel the window was last placed for
    std::string openPath_, scenePath_ = "view.toml", screenshotPath_ = "screenshot.png";
};

}  // namespace shadelab
