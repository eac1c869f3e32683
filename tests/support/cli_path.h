// The `shadelab` executable the tests run: the one built beside them. Every test source sees this
// header (tests/CMakeLists.txt force-includes it), but only support/cli_path.cpp is compiled with
// the build folder's path, so the other test objects are the same in every build folder of a
// checkout and a compiler cache reuses them from one build to the next (CI's noviewer build).
#pragma once

namespace shadelab::testing {

const char* cliPath();

}  // namespace shadelab::testing

#define SHADELAB_CLI_PATH (::shadelab::testing::cliPath())
