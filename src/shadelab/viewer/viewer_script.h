// The viewer's script mode (`shadelab view --script FILE`): one step per line, `#` starts a
// comment. Every line is checked when the script is read, so a typo stops the viewer before its
// window opens, with FILE:LINE. The steps:
//
//   set NAME VALUE                        every parameter of the table that the viewer offers,
//                                         by its flag's name: set shading gouraud, set size 64x48,
//                                         set two-sided off, set background 0.2 0.2 0.2
//   set material KEY VALUE                the selected object's: set material specular-color 1 1 0
//   set light N KEY VALUE                 a [[light]] key: set light 0 position 1 2 3
//                                         (docs/cli.md lists every name)
//   add light point|directional|spot      remove light N
//   drag light N by DX,DY                 mouse drags in pixels: in the window they become SDL
//   orbit by DX,DY      pan by DX,DY      mouse events (the real input path), else they go to
//   zoom by STEPS                         ViewerState's pointer functions; zoom is the wheel
//   key K                                 r reframe, w f n l overlays, 1 2 3 shading,
//                                         t (with --exercise) the image shown
//   toggle wireframe|face-normals|vertex-normals|light-markers
//   open FILE                             a mesh or a scene (in the window: dropped on it); a
//                                         failure is reported, not fatal
//   save scene FILE.toml
//   explain X Y                           a click (no drag) on pixel X Y: its explanation shown
//   explain off                           and its arrows drawn; `explain off` closes it
//   save explanation FILE                 what the explanation window shows (FILE.json: as
//                                         `shadelab explain --json`)
//   exercise show mine|target|difference  with --exercise: what the image area shows
//   exercise hint      exercise reveal    show the hint; reveal the hidden values
//   save score FILE.json                  the score of your render against the target, as
//                                         JSON (ViewerExercise::statusJson)
//   screenshot image FILE.png             the full-resolution render alone, no overlays
//   screenshot window FILE.png            the whole window, panel included
//   wait frames N                         let the window draw N frames
//   measure frames N [half]               draw N frames (at half size, as while dragging),
//                                         print their times as one JSON line
//   quit                                  (also at the end of the script)
//
// Vectors and colours are three numbers separated by spaces or commas (a colour may be one
// grey number). Light numbers count from 0. Paths are relative to the working directory.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadelab/render/renderer.h"
#include "shadelab/viewer/viewer_state.h"

namespace shadelab {

class ViewerExercise;

struct ScriptStep {
    int line = 0;                    // 1-based line in the script file
    std::vector<std::string> words;  // the line split at spaces and tabs, comment removed
};

struct Script {
    std::string path;  // for messages
    std::vector<ScriptStep> steps;
};

// Splits and checks text. Throws Error(Input) "PATH:LINE: message" for an unknown step, a
// missing or extra argument, or a value out of range.
Script parseScript(std::string_view text, const std::string& path);
// Reads the file at path and parses it. Throws Error(Input).
Script loadScript(const std::string& path);

// A mouse drag of a script step: press `button` at pixel centre (x, y) of the full-resolution
// image, move by `by` pixels, release. lightWithoutMarker >= 0: the press grabs that light
// although its marker is not under the pointer (it has none on screen).
struct PointerGesture {
    PointerButton button = PointerButton::Left;
    float x = 0.5f, y = 0.5f;
    Vec2 by{0, 0};
    int lightWithoutMarker = -1;
};

// Carries out gesture on state: ViewerState::pointerDown (or pointerDownOnLight),
// kGestureMoves pointerMove, pointerUp, as the window does for the mouse's events.
inline constexpr int kGestureMoves = 4;
void performGesture(ViewerState& state, const PointerGesture& gesture);

// Where script steps that stand for input (drag, orbit, pan, zoom, key, and open as a file
// dropped on the window) go: straight to the ViewerState's input functions, or to the window,
// which turns them into SDL events through its own event handling (the path of a real mouse,
// keyboard and file manager).
enum class InputDelivery { ToState, ToWindow };

// What a step needs from the window, after applyScriptStep has done everything the state
// alone can do.
struct WindowRequest {
    enum class Kind {
        None,
        ScreenshotWindow,
        WaitFrames,
        MeasureFrames,
        Quit,
        Pointer,
        Wheel,
        Key,
        Drop
    };
    Kind kind = Kind::None;
    PointerGesture gesture;  // Pointer
    float wheelSteps = 0;    // Wheel (at the image's centre)
    char key = 0;            // Key
    std::string path;        // ScreenshotWindow, Drop (`open`: a file dropped on the window)
    int frames = 0;          // WaitFrames, MeasureFrames
    int divisor = 1;         // MeasureFrames: 2 for `half`
};

// Carries out step on state (rendering with renderer for `screenshot image`) and says what the
// window still has to do. Throws Error(Input) "PATH:LINE: message" for a step that cannot be
// done (light 3 of two, a file that cannot be written, an `exercise` step without an
// exercise); a failed `open` sets state.status and is not an error, as in the window.
// exercise is the viewer's --exercise, or null.
WindowRequest applyScriptStep(ViewerState& state, Renderer& renderer, const ScriptStep& step,
                              const std::string& scriptPath,
                              InputDelivery input = InputDelivery::ToState,
                              ViewerExercise* exercise = nullptr);

}  // namespace shadelab
