// The help of `shadelab render` and `shadelab bench`, and docs/cli.md. The command line itself
// is parsed by the library (shadelab/scene/render_arguments.h), which every front end shares.
#pragma once

#include <string>

#include "shadelab/scene/render_arguments.h"

namespace shadelab {

// What `shadelab render --help` prints: every option, the scene file in brief, the exit codes
// and an example.
std::string renderHelpText();

// docs/cli.md: every parameter of the table with its flag, scene-file key, viewer script name,
// value, default and help, generated so that the page cannot drift from the code
// (`shadelab help --markdown`).
std::string cliMarkdown();

}  // namespace shadelab
