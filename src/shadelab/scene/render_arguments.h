// The render command line: the flags of `shadelab render`, `bench` and `view`, and the keyword
// arguments of the Python package (translated to the same flags), become a Scene and the few
// things the command itself does (where to write, how many frames, whether to print counters).
// Every front end calls parseRenderArgs, so one flag means one thing everywhere. Nothing is
// loaded here except the scene file, and nothing is rendered.
#pragma once

#include <optional>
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

// Which front end parses: the command's options differ (-o is render's, --frames bench's,
// --script view's). Library is a front end that renders in its own process and returns the
// image (the Python package): it needs no output, and refuses the options that only a command
// has (-o, --frames, --script, --stats, --show-tjunctions).
enum class RenderCommandKind { Render, Bench, View, Library };

// What a front end that holds a scene or a mesh itself starts from, instead of a scene file or
// the demo scene.
struct RenderBase {
    // The flags apply over (a copy of) this scene as over a --scene file's.
    const Scene* scene = nullptr;
    // A mesh in memory: the scene gets one object named this, as a MESH argument gives (the
    // caller renders it with its own mesh; nothing is loaded).
    std::optional<std::string> meshName;
};

// Parses the arguments after the subcommand (`render` or, with bench = true, `bench`):
//   [MESH] [--scene FILE.toml] [options] -o OUT.png
// The scene file is applied first, then every flag over it; MESH replaces the scene's objects
// with one object of that mesh; material flags apply to every object; the first --light
// replaces the scene's lights and each further one adds a light. With neither MESH nor --scene
// (nor a base) the scene is demoScene(). Throws Error(Usage) for a bad command line (the message
// names the option), Error(Limit) for an image over kMaxImageSide per side or kMaxImageSamples
// in total (checked before anything is allocated), and the scene file's Error(Input) as it is.
//
// For `view` (RenderCommandKind::View) there is no output: -o, --frames, --stats and
// --show-tjunctions are refused, and --script FILE is accepted.
RenderCommand parseRenderArgs(const std::vector<std::string>& args, RenderCommandKind kind,
                              const RenderBase& base = {});
inline RenderCommand parseRenderArgs(const std::vector<std::string>& args, bool bench) {
    return parseRenderArgs(args, bench ? RenderCommandKind::Bench : RenderCommandKind::Render);
}

}  // namespace shadelab
