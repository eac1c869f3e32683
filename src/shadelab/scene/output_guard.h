// The check every front end that writes a render's files makes first (the CLI's `render -o`
// and the Python package's render(output=)): no output over an input, no two outputs in one
// file. Shared so that both refuse the same paths with the same message.
#pragma once

#include "shadelab/scene/render_arguments.h"

namespace shadelab {

// Refuses an output path (command.outputPath, unless standard output, and the scene's data
// image paths) that names one of the inputs (the scene file, the objects' mesh files) or
// another output: rendering over the mesh or scene file would destroy the user's data, and two
// outputs in one file would leave only the last. Throws Error(Usage) naming the path.
void refuseOverwritingInputs(const RenderCommand& command);

}  // namespace shadelab
