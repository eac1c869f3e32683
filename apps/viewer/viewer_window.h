// The viewer's window: with viewer_panel.h and script_player.h, the only code that touches
// SDL2 and Dear ImGui. It shows the CPU renderer's image as a streaming texture beside a panel
// that edits every parameter, feeds mouse and keys to the ViewerState, and plays a script when
// one is given.
#pragma once

#include "shadelab/viewer/viewer_exercise.h"
#include "shadelab/viewer/viewer_script.h"
#include "shadelab/viewer/viewer_state.h"

namespace shadelab {

// Exit code of `shadelab view` when no window can be opened (no display, no video driver).
constexpr int kExitNoDisplay = 7;

// Opens the window on state and runs until it is closed, or until script (if not null) ends.
// Returns 0, or kExitNoDisplay after printing one line to stderr when SDL cannot open a window.
// A script step that fails throws its Error(Input) after the window is closed. exercise (if not
// null) is shown beside the student's render: its target, difference and score in the panel.
int runViewerWindow(ViewerState& state, const Script* script, ViewerExercise* exercise = nullptr);

}  // namespace shadelab
