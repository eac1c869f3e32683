// The command line on meshes that carry materials and colours: mesh check's report, the
// readers' warnings, --file-colors and material flags over the file's.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/shell_cli_fixture.h"
namespace shadelab {
namespace {

namespace fs = std::filesystem;

using testing::RunResult;
using testing::slurp;

class ColoursCli : public testing::ShellCliTest {};

TEST_F(ColoursCli, MeshCheckSaysWhatTheFileCarries) {
    write("lib.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    write("quad.obj",
          "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"
          "usemtl blue\nf 1 3 4\n");
    RunResult r = run("mesh check '" + path("quad.obj") + "' --allow-open");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("materials: 2 (used by 2 of 2 triangles)\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vertex colours: no\nface colours: no\n"), std::string::npos) << r.out;

    write("coloured.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
    r = run("mesh check '" + path("coloured.obj") + "' --allow-open");
    EXPECT_NE(r.out.find("materials: 0\nvertex colours: yes\nface colours: no\n"),
              std::string::npos)
        << r.out;
}

TEST_F(ColoursCli, AMissingLibraryIsAWarningAndTheMeshStillRenders) {
    write("a.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    RunResult r = run("render '" + path("a.obj") + "' --size 32x24 -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "warning: " + path("a.obj") + ":1: cannot read material library " +
                         path("gone.mtl") + " (drawn without its materials)\n");
    EXPECT_TRUE(fs::exists(path("a.png")));
}

// The flags over a two-material quad: --file-colors off (or the scene file's file_colors =
// false) gives the bytes the same quad without a library gives; --color and --kd together leave
// nothing of the file's diffuse either.
TEST_F(ColoursCli, FileColorsOffAndMaterialFlagsGiveThePlainImage) {
    write("lib.mtl", "newmtl red\nKd 0.5 0 0\nnewmtl blue\nKd 0 0.15 0.3\n");
    const std::string geometry = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n";
    write("quad.obj",
          "mtllib lib.mtl\n" + geometry + "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n");
    write("plain.obj", geometry + "f 1 2 3\nf 1 3 4\n");
    const std::string view = " --size 48x32 --eye 0,0,3 --target 0,0,0 ";
    ASSERT_EQ(run("render '" + path("plain.obj") + "'" + view + "-o '" + path("plain.png") + "'")
                  .exitCode,
              0);
    ASSERT_EQ(
        run("render '" + path("quad.obj") + "'" + view + "-o '" + path("on.png") + "'").exitCode,
        0);
    ASSERT_EQ(run("render '" + path("quad.obj") + "'" + view + "--file-colors off -o '" +
                  path("off.png") + "'")
                  .exitCode,
              0);
    EXPECT_NE(slurp(path("on.png")), slurp(path("plain.png")));
    EXPECT_EQ(slurp(path("off.png")), slurp(path("plain.png")));

    write("scene.toml",
          "[render]\nfile_colors = false\n\n[[object]]\nmesh = \"" + path("quad.obj") + "\"\n");
    ASSERT_EQ(
        run("render --scene '" + path("scene.toml") + "'" + view + "-o '" + path("scene.png") + "'")
            .exitCode,
        0);
    EXPECT_EQ(slurp(path("scene.png")), slurp(path("plain.png")));

    ASSERT_EQ(run("render '" + path("plain.obj") + "'" + view + "--color 0,1,0 -o '" +
                  path("green_plain.png") + "'")
                  .exitCode,
              0);
    ASSERT_EQ(run("render '" + path("quad.obj") + "'" + view + "--color 0,1,0 --kd 0.7 -o '" +
                  path("green.png") + "'")
                  .exitCode,
              0);
    EXPECT_EQ(slurp(path("green.png")), slurp(path("green_plain.png")));
}

}  // namespace
}  // namespace shadelab
