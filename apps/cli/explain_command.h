// `shadelab explain MESH [render options] --pixel X,Y [--json]`: every pixel explained
// (src/shadelab/explain/pixel_explain.h, docs/explain.md).
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Runs the command on the arguments after `explain`; returns the exit code. Throws
// shadelab::Error for usage and input errors (exit codes as `render`'s).
int runExplainCommand(const std::vector<std::string>& args);

}  // namespace shadelab
