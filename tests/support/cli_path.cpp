// The path of the `shadelab` executable under test, given by the build (SHADELAB_CLI_EXECUTABLE).
#include "support/cli_path.h"

namespace shadelab::testing {

const char* cliPath() { return SHADELAB_CLI_EXECUTABLE; }

}  // namespace shadelab::testing
