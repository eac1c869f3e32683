// A build configured with -DSHADELAB_VIEWER=OFF (compiled into that build's tests only): the
// `view` command says that the build has no viewer and fails, rather than trying to start a
// shadelab-view that was never built.
#include <gtest/gtest.h>

#include <string>

#include "robustness/cli_process.h"

namespace shadelab {
namespace {

using testing::CliRun;
using testing::runCli;
using testing::ScratchDir;

TEST(NoViewerBuild, ViewSaysThisBuildHasNoViewerAndExitsWith2) {
    ScratchDir scratch("NoViewerBuild");
    CliRun r = runCli({"view", "cube"}, scratch.path());
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err,
              "shadelab: error: view: this build of shadelab has no viewer (it was configured "
              "with -DSHADELAB_VIEWER=OFF)\n");
}

}  // namespace
}  // namespace shadelab
