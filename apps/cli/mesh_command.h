// `shadelab mesh check MESH` and `shadelab mesh repair MESH -o OUT`.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Runs the command on the arguments after `mesh`; returns the exit code (0 also when check
// finds problems, unless --strict). Throws shadelab::Error for usage, input and output errors.
int runMeshCommand(const std::vector<std::string>& args);

}  // namespace shadelab
