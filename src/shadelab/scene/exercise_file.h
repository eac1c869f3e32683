// Exercises, "match this image": a target rendered with hidden parameters next to the student's
// render, a score and a difference image (image/image_score.h), and the parameters revealed on
// request. One file per exercise, scenes/exercises/NN_name.exercise.toml:
//
//   title = "The size of a highlight"
//   task = """Change the shininess until your highlight matches the target's."""
//   start = "mesh=sphere:32:64&shading=phong&shininess=10"   # render options, fragment syntax
//   target = "mesh=sphere:32:64&shading=phong&shininess=60"  # (scene/render_fragment.h)
//   vary = ["shininess"]       # the fragment names the student changes; the rest is fixed
//   reveal = """n = 60: ..."""  # shown with the hidden values after "reveal"
//   hint = "..."               # optional, shown on request before the reveal
//
// Every key is required except hint. The target must be the start with only the `vary` names
// changed, so the exercise can be solved exactly with the page's and the viewer's controls:
// solutionArgs (the start with the target's values of the `vary` names) renders the target.
// Read by one reader for the viewer, the page (through the web module) and the tests.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct Exercise {
    std::string path;    // the file, as given
    std::string name;    // its stem without ".exercise": "01_shininess"
    std::string title;   // one line
    std::string task;    // what to do, plain text (may span lines)
    std::string hint;    // optional; "" when the file has none
    std::string start;   // the student's first state: render options as a fragment (no '#')
    std::string target;  // the hidden state the target image is rendered from, the same form
    std::vector<std::string> vary;  // fragment names ("shininess", "light"), in file order
    std::string reveal;             // the explanation shown with the hidden values
};

// Reads and checks the file at path. Throws Error(Input) "PATH:LINE:COLUMN: message" (as the
// scene reader does) for a syntax error, an unknown or missing key (naming it), a value of the
// wrong type, a start or target that is not a fragment or names an option `shadelab render`
// does not have, a `vary` name that the target does not set or that is listed twice, or a target
// that differs from the start in a name not in `vary`; Error(Input) when it cannot be read,
// Error(Limit) over kMaxExerciseFileBytes.
Exercise loadExerciseFile(const std::string& path);
// The same for text; pathForMessages names it in errors and gives the name.
Exercise parseExerciseToml(std::string_view text, const std::string& pathForMessages);

// The *.exercise.toml files of a folder, sorted by name; none when it has none. Throws
// Error(Input) when the folder cannot be listed.
std::vector<std::string> exerciseFiles(const std::string& dir);

// The render arguments of the start, the target and the solution (the start with the target's
// values of the `vary` names, in the start's order; a `vary` name the start lacks is added at
// the end). solutionArgs renders the same image as targetArgs.
std::vector<std::string> startArgs(const Exercise& exercise);
std::vector<std::string> targetArgs(const Exercise& exercise);
std::vector<std::string> solutionArgs(const Exercise& exercise);
// The target's values of the `vary` names as a fragment ("shininess=60"): what "reveal" shows.
std::string hiddenFragment(const Exercise& exercise);

// The exercise as one JSON object for the page: {"name","title","task","hint","start","target",
// "solution","hidden","vary":[...],"reveal"} (start, target, solution and hidden as fragments).
std::string exerciseJson(const Exercise& exercise);

}  // namespace shadelab
