// The `shadelab` executable end to end: files written, exit codes and error messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/shell_cli_fixture.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using testing::RunResult;
using testing::slurp;

class Cli : public testing::ShellCliTest {};

int lineCount(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

TEST_F(Cli, RenderWithNoMeshWritesTheDemoScene) {
    RunResult r = run("render --size 160x120 -o '" + path("demo.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image image = readPng(path("demo.png"));
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 120);
    int lit = 0;
    for (std::uint8_t v : image.pixels) lit += v > 0;
    EXPECT_GT(lit, 160 * 120);  // a real picture, not an empty frame
}

TEST_F(Cli, RenderOfAPrimitiveHonoursSizeAndShading) {
    RunResult r = run("render sphere:8:16 --size 64x48 --shading flat -o '" + path("a.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readPng(path("a.png")).width, 64);
}

TEST_F(Cli, StatsReportTheCounters) {
    RunResult r = run("render cube --size 32x32 --stats -o '" + path("a.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("triangles: 12 in"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" shaded"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("render stages:"), std::string::npos) << r.err;
}

TEST_F(Cli, BenchPrintsOneJsonLine) {
    RunResult r = run("bench cube --size 32x32 --frames 3");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(lineCount(r.out), 1);
    for (const char* key : {"\"median_ms\"", "\"min_ms\"", "\"max_ms\"", "\"triangles\": 12",
                            "\"width\": 32", "\"height\": 32", "\"frames\": 3"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
}

TEST_F(Cli, UnknownOptionIsAUsageErrorWithASuggestion) {
    RunResult r = run("render cube --shadng flat -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--shading"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(Cli, BrokenMeshIsRefusedWithOneLineNamingTheFile) {
    write("broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    RunResult r = run("render '" + path("broken.obj") + "' -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path("broken.obj")), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(Cli, MissingMeshIsAnInputError) {
    RunResult r = run("render '" + path("nothing.obj") + "' -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("nothing.obj"), std::string::npos);
}

TEST_F(Cli, Utf16MeshIsNamedAsUtf16AndAUtf8ByteOrderMarkIsSkipped) {
    std::string ascii = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", wide = "\xFF\xFE";
    for (char c : ascii) wide += std::string{c, '\0'};
    write("wide.obj", wide);
    RunResult r = run("render '" + path("wide.obj") + "' -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(r.err, "shadelab: error: " + path("wide.obj") +
                         ": UTF-16 text; save it as UTF-8 or ASCII\n");
    EXPECT_FALSE(fs::exists(path("a.png")));

    // Without the first vertex the face would name a vertex the file lacks.
    write("bom.obj", "\xEF\xBB\xBF" + ascii);
    r = run("render '" + path("bom.obj") + "' --size 16x16 -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(Cli, HugeImageIsRefusedAtOnceAsOverTheLimit) {
    RunResult r = run("render cube --size 100000x100000 -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 5) << r.err;
}

TEST_F(Cli, UnwritableOutputFailsAndLeavesNoFile) {
    RunResult r = run("render cube --size 8x8 -o '" + path("no/such/dir/a.png") + "'");
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_NE(r.err.find("no/such/dir/a.png"), std::string::npos);
}

TEST_F(Cli, FailedRunLeavesThePreviousImageIntact) {
    ASSERT_EQ(run("render cube --size 16x16 -o '" + path("a.png") + "'").exitCode, 0);
    std::string before = slurp(path("a.png"));
    write("broken.off", "OFF\n3 1 0\n0 0 0\n");
    EXPECT_EQ(run("render '" + path("broken.off") + "' -o '" + path("a.png") + "'").exitCode, 3);
    EXPECT_EQ(slurp(path("a.png")), before);
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(Cli, OutputOverAnInputIsRefused) {
    write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::string before = slurp(path("tri.obj"));
    RunResult r = run("render '" + path("tri.obj") + "' -o '" + path("tri.obj") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(slurp(path("tri.obj")), before);
}

TEST_F(Cli, DegenerateCameraIsAUsageError) {
    RunResult r = run("render cube --eye 0,0,5 --target 0,0,5 -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("eye and target"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpDocumentsEveryOption) {
    RunResult r = run("render --help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* option : {"--size",
                               "--shading",
                               "--interpolation",
                               "--normals",
                               "--crease",
                               "--eye",
                               "--target",
                               "--up",
                               "--fov",
                               "--near",
                               "--far",
                               "--ambient",
                               "--light",
                               "--ka",
                               "--kd",
                               "--ks",
                               "--shininess",
                               "--color",
                               "--specular-color",
                               "--specular",
                               "--two-sided",
                               "--cull",
                               "--background",
                               "--ssaa",
                               "--srgb",
                               "--threads",
                               "--scene"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST_F(Cli, SceneFileRendersAndFlagsOverrideIt) {
    write("scene.toml",
          "[output]\nsize = [40, 30]\n[render]\nshading = \"flat\"\n"
          "[[object]]\nmesh = \"sphere:6:12\"\n");
    RunResult r = run("--version");
    EXPECT_EQ(r.exitCode, 0);
    r = run("render --scene '" + path("scene.toml") + "' --size 20x10 -o '" + path("a.png") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image image = readPng(path("a.png"));
    EXPECT_EQ(image.width, 20);
    EXPECT_EQ(image.height, 10);
}

TEST_F(Cli, SceneFileErrorNamesFileLineAndKey) {
    write("scene.toml", "[[object]]\nmesh = \"cube\"\n[object.material]\nshinyness = 3\n");
    RunResult r = run("render --scene '" + path("scene.toml") + "' -o '" + path("a.png") + "'");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("scene.toml:4"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shininess"), std::string::npos) << r.err;
}

// docs/cli.md is `shadelab help --markdown`: the page lists the parameter table as it is.
TEST_F(Cli, CommittedCliPageIsCurrent) {
    RunResult r = run("help --markdown");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string committed = slurp(fs::path(SHADELAB_SOURCE_DIR) / "docs" / "cli.md");
    EXPECT_EQ(committed, r.out)
        << "docs/cli.md is stale: regenerate it with 'shadelab help --markdown > docs/cli.md'";
    for (const char* row : {"`--shininess`", "`object.material.shininess`",
                            "`set material shininess`", "`render.two_sided`", "`cutoff`"})
        EXPECT_NE(r.out.find(row), std::string::npos) << row;
}

}  // namespace
}  // namespace shadelab
