// Command-line parsing for `shadelab render` and `shadelab bench`: the flags become a Scene and
// the few things the command itself does (where to write, how many frames, whether to print
// counters). Nothing is loaded here except the scene file, and nothing is rendered.
#pragma once

#include <string>
#include <vector>

#include "shadelab/scene/scene.h"

namespace shadelab {

struct RenderCommand {
    Scene scene;             // defaults, then the scene file (or the demo scene), then the flags
    std::string outputPath;  // -o, else the scene file's output.file; empty only for bench
    std::string scenePath;   // --scene FILE, if given
    int benchFrames = 10;    // --frames (bench only)
    std::string scriptPath;  // --script FILE (view only)
    bool stats = false;      // --stats: print the render counters afterwards
    bool showTJunctions = false;  // --show-tjunctions: mark T-junction vertices in the image
    bool help = false;            // --help: print renderHelpText(); nothing else is filled in
};

constexpr int kMaxBenchFrames = 100000;

// Parses the arguments after the subcommand (`render` or, with bench = true, `bench`):
//   [MESH] [--scene FILE.toml] [options] -o OUT.png
// The scene file is applied first, then every flag over it; MESH replaces the scene's objects
// with one object of that mesh; material flags apply to every object; the first --light
// replaces the scene's lights and each further one adds a light. With neither MESH nor --scene
// the scene is demoScene(). Throws Error(Usage) for a bad command line (the message names the
// option), Error(Limit) for an image over kMaxImageSide per side or kMaxImageSamples in total
// (checked before anything is allocated), and the scene file's Error(Input) as it is.
//
// For `view` (RenderCommandKind::View) there is no output: -o, --frames, --stats and
// --show-tjunctions are refused, and --script FILE is accepted.
enum class RenderCommandKind { Render, Bench, View };
RenderCommand parseRenderArgs(const std::vector<std::string>& args, RenderCommandKind kind);
inline RenderCommand parseRenderArgs(const std::vector<std::string>& args, bool bench) {
    return parseRenderArgs(args, bench ? RenderCommandKind::Bench : RenderCommandKind::Render);
}

// What `shadelab render --help` prints: every option, the scene file in brief, the exit codes
// and an example.
std::string renderHelpText();

// docs/cli.md: every parameter of the table with its flag, scene-file key, viewer script name,
// value, default and help, generated so that the page cannot drift from the code
// (`shadelab help --markdown`).
std::string cliMarkdown();

}  // namespace shadelab
