// `shadelab batch`: renders a list of jobs (JSON Lines or a TOML sweep) in one process.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Runs the command on the arguments after `batch`; returns the exit code (0 every job ok or
// skipped, 3 some job failed). Throws shadelab::Error for usage, input and output errors.
int runBatchCommand(const std::vector<std::string>& args);

}  // namespace shadelab
