// The `view` subcommand: parses the render options, loads the scene, opens the window.
#include "viewer/view_command.h"

#include <iostream>
#include <optional>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"
#include "shadelab/viewer/viewer_exercise.h"
#include "viewer/viewer_window.h"

namespace shadelab {

std::string viewHelpText() {
    return R"(Usage: shadelab view [MESH] [--scene FILE.toml] [render options] [--script FILE]
       shadelab view --exercise FILE.exercise.toml [render options] [--script FILE]

Opens a window with the rendered image and a panel that changes every parameter live.
Takes the options of 'shadelab render' (see 'shadelab render --help') except -o, --stats,
--show-tjunctions; --size is the image size (the window's image area), scaled down
keeping its aspect ratio where the window would not fit the screen.

Mouse (on the image)
  left drag              orbit about the target; on a light's marker: move that light in
                         the view plane (a directional light turns)
  right or middle drag,  pan
  shift + left drag
  wheel                  zoom
  click (no drag)        explain that pixel: the model's terms with their numbers, and
                         the vectors N, L, R, H, V drawn at the point (click the background
                         or close its window to hide it)
Keys
  r reframe   w wireframe   f face normals   n vertex normals   l light markers
  1 flat   2 Gouraud   3 Phong   t (exercise) mine, target, difference   Esc quit
Drop a mesh (.obj .ply .stl .off) or a scene (.toml) on the window to open it.
While the mouse drags or a slider moves the image renders at half resolution.

  --script FILE      run the steps of FILE (one per line, # comments), then quit: set,
                     add light, remove light, drag light N by DX,DY, orbit/pan by DX,DY,
                     zoom by N, key K, toggle OVERLAY, open FILE, save scene FILE.toml,
                     screenshot image|window FILE.png, wait frames N, measure frames N,
                     explain X Y|off, save explanation FILE, exercise show
                     mine|target|difference, exercise hint|reveal, save score FILE.json,
                     quit. See README.md, "Interactive viewer".

  --exercise FILE    "match this image": start from the exercise's start, show its target
                     (rendered with hidden parameters, from your camera), the difference
                     and the score; "Reveal" shows the hidden values. Render options given
                     as well apply over the exercise's start (--size, for one).

Exit codes
  0 success   2 usage error   3 unreadable input or a failed script step (FILE:LINE)
  7 no window could be opened (no display: set DISPLAY, or use 'shadelab render')
)";
}

namespace {

constexpr int kExerciseMinHeight = 512;

// Takes `--exercise FILE` (or `--exercise=FILE`) out of args: the one option of the viewer's
// own, which replaces MESH and --scene by the exercise's start. Throws Error(Usage).
std::optional<std::string> takeExerciseOption(std::vector<std::string>& args) {
    std::optional<std::string> path;
    for (std::size_t i = 0; i < args.size();) {
        std::string value;
        if (args[i] == "--exercise") {
            if (i + 1 >= args.size())
                throw Error(ErrorKind::Usage, "--exercise: expected a FILE.exercise.toml");
            value = args[i + 1];
            args.erase(args.begin() + static_cast<long>(i),
                       args.begin() + static_cast<long>(i) + 2);
        } else if (args[i].rfind("--exercise=", 0) == 0) {
            value = args[i].substr(11);
            args.erase(args.begin() + static_cast<long>(i));
        } else {
            ++i;
            continue;
        }
        if (path) throw Error(ErrorKind::Usage, "--exercise: given twice; one exercise at a time");
        if (value.empty()) throw Error(ErrorKind::Usage, "--exercise: expected a file name");
        path = value;
    }
    return path;
}

}  // namespace

int runViewCommand(const std::vector<std::string>& arguments) {
    std::vector<std::string> args = arguments;
    std::optional<std::string> exercisePath = takeExerciseOption(args);
    std::optional<ViewerExercise> exercise;
    bool sizeGiven = false;
    for (const std::string& arg : args)
        sizeGiven |= arg == "--size" || arg.rfind("--size=", 0) == 0;
    if (exercisePath) {
        // A MESH comes first (a flag's value never does).
        bool mesh = !args.empty() && !args.front().empty() && args.front()[0] != '-';
        for (const std::string& arg : args)
            if (mesh || arg == "--scene" || arg.rfind("--scene=", 0) == 0)
                throw Error(ErrorKind::Usage,
                            "--exercise: the exercise gives the mesh and scene; no MESH or "
                            "--scene with it");
        exercise.emplace(loadExerciseFile(*exercisePath));
        args = exercise->startArguments(args);
    }
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::View);
    if (command.help) {
        std::cout << viewHelpText();
        return 0;
    }
    // The script is read (and every line checked) before the window opens.
    std::optional<Script> script;
    if (!command.scriptPath.empty()) script = loadScript(command.scriptPath);

    // A mesh that does not load ends the command before any window opens, with render's
    // message and exit code; a file opened from the window later reports in the panel.
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    for (const std::string& warning : meshWarnings(meshes))
        std::cerr << "warning: " << warning << "\n";
    ViewerState state(command.scene, std::move(meshes));
    // The lecture's exercises are small images (the page shows two side by side): the window
    // shows them at a whole multiple, at least kExerciseMinHeight tall, unless --size says.
    // The target is rendered at the size shown, so the score is unchanged by it.
    if (exercise && !sizeGiven && state.imageHeight() < kExerciseMinHeight) {
        int factor = (kExerciseMinHeight + state.imageHeight() - 1) / state.imageHeight();
        state.setImageSize(state.imageWidth() * factor, state.imageHeight() * factor);
    }
    return runViewerWindow(state, script ? &*script : nullptr, exercise ? &*exercise : nullptr);
}

}  // namespace shadelab
