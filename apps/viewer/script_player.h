// The viewer's script player: a script's steps run in the window, input steps as SDL events
// (the real mouse's and keyboard's path), with the window's part of each step (a screenshot,
// frames to wait for or to measure) left for the window loop to do.
#pragma once

#include <SDL.h>

#include <chrono>
#include <string>
#include <vector>

#include "shadelab/render/renderer.h"
#include "shadelab/viewer/viewer_script.h"
#include "shadelab/viewer/viewer_state.h"
#include "viewer/viewer_panel.h"

namespace shadelab {

// `measure frames N`: N new images, rendered back to back on the worker while the window
// keeps presenting. frameMs holds the intervals between new images (what a user sees as the
// frame rate), renderMs each image's render time.
struct Measurement {
    int framesLeft = 0;
    int divisor = 1;
    std::vector<double> renderMs, overlayMs, uploadMs, frameMs;
    std::chrono::steady_clock::time_point lastImage;
};

// Prints m as one JSON line on stdout: the render, overlay, upload and frame-interval medians.
void printMeasurement(const Measurement& m, const ViewerState& state, const FrameTimes& times);

class ScriptPlayer {
public:
    // exercise: the viewer's --exercise, or null.
    ScriptPlayer(const Script& script, ViewerState& state, Renderer& renderer, SDL_Window* window,
                 ViewerExercise* exercise)
        : script_(script),
          state_(state),
          renderer_(renderer),
          window_(window),
          exercise_(exercise) {}

    // The last step still needs the window: frames to wait for or measure, or a screenshot.
    bool waiting() const {
        return waitFrames_ > 0 || measurement_.framesLeft > 0 || !pendingScreenshot_.empty();
    }
    // Runs steps until one needs the window (not while waiting(); the caller makes sure the
    // worker no longer reads the meshes, which a step may replace). Returns true when the
    // script has ended and the window should close.
    bool runUntilFrame();
    // A frame was drawn and presented.
    void frameDrawn() {
        if (waitFrames_ > 0) --waitFrames_;
    }
    // `screenshot window FILE`: the path to write the next frame to, or "".
    const std::string& pendingScreenshot() const { return pendingScreenshot_; }
    void screenshotTaken() { pendingScreenshot_.clear(); }
    Measurement& measurement() { return measurement_; }
    const Measurement& measurement() const { return measurement_; }
    // The light a script's drag grabs although its marker is not on screen; -1 for none.
    int draggedLight() const { return scriptDragsLight_; }
    void dragEnded() { scriptDragsLight_ = -1; }
    // A dropped file was opened (or not): a failed `open` of the script is reported with its
    // line; the window, as for a user, keeps the previous scene and goes on.
    void dropHandled(bool opened);

private:
    void pushGesture(const PointerGesture& gesture);
    void pushWheel(float steps);
    void pushDrop(const std::string& path, int scriptLine);
    void pushKey(char key);

    const Script& script_;
    ViewerState& state_;
    Renderer& renderer_;
    SDL_Window* window_;
    ViewerExercise* exercise_;
    std::size_t nextStep_ = 0;
    int waitFrames_ = 0;
    std::string pendingScreenshot_;
    Measurement measurement_;
    int scriptDragsLight_ = -1;    // a script's drag of a light without a marker on screen
    int droppedByScriptLine_ = 0;  // the script line whose `open` is the pending drop
};

}  // namespace shadelab
