// `shadelab view [MESH] [--scene FILE.toml] [render options] [--script FILE]`: the interactive
// viewer (apps/viewer/viewer_window.h) on the scene the render options describe.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

int runViewCommand(const std::vector<std::string>& args);
std::string viewHelpText();

}  // namespace shadelab
