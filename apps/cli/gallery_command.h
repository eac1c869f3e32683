// `shadelab gallery`: writes the lecture's figures and their index page.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Runs the command on the arguments after `gallery`; returns the exit code. Throws
// shadelab::Error for usage, input and output errors.
int runGalleryCommand(const std::vector<std::string>& args);

}  // namespace shadelab
