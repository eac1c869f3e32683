// `shadelab mesh repair` as issue 20 ran it: the report a user reads, the exit code, and a
// second repair of the written file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "robustness/cli_process.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::readWholeFile;
using testing::runCli;
using testing::ScratchDir;

// The file after its third line (the comment naming the input).
std::string body(const std::string& text) {
    std::size_t at = 0;
    for (int line = 0; line < 3 && at != std::string::npos; ++line) at = text.find('\n', at) + 1;
    return text.substr(at);
}

TEST(MeshRepairCommand, TheWingStaysClosedAndItsRepairRepairsToItself) {
    const std::string wing = "/usr/share/openscad/testdata/scad/misc/bad-stl-wing.stl";
    if (!fs::exists(wing)) GTEST_SKIP() << "openscad-testing-data not installed";
    ScratchDir scratch("mesh_repair_wing");
    const std::string once = (scratch.path() / "w.ply").string();
    const std::string twice = (scratch.path() / "w2.ply").string();
    CliRun first = runCli({"mesh", "repair", wing, "-o", once}, scratch.path());
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("before repair: 423 vertices, 842 triangles, 89 degenerate "
                             "triangles, 8 duplicate vertices, 0 boundary edges"),
              std::string::npos)
        << first.out;
    std::size_t after = first.out.find("after repair: ");
    ASSERT_NE(after, std::string::npos) << first.out;
    EXPECT_NE(first.out.find(" 0 boundary edges, 0 non-manifold edges", after), std::string::npos)
        << first.out;
    EXPECT_EQ(first.out.find("6294"), std::string::npos) << first.out;

    CliRun second = runCli({"mesh", "repair", once, "-o", twice}, scratch.path());
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_EQ(second.out.substr(0, second.out.find('\n', second.out.find('\n') + 1) + 1),
              once + " -> " + twice + "\nnothing to repair\n");
    EXPECT_EQ(body(readWholeFile(twice)), body(readWholeFile(once)));
}

// The writers keep no colours or materials: a repair of a coloured mesh says so.
TEST(MeshRepairCommand, ARepairOfAColouredMeshSaysItLosesTheColours) {
    ScratchDir scratch("mesh_repair_colours");
    const std::string mesh = scratch.write(
        "c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 1 1 1\nf 1 2 3\nf 2 4 3\n");
    const std::string out = (scratch.path() / "r.obj").string();
    CliRun r = runCli({"mesh", "repair", mesh, "-o", out, "--allow-open"}, scratch.path());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(
        r.err.find("warning: " + out + ": the repaired mesh has none of " + mesh + "'s colours"),
        std::string::npos)
        << r.err;
    r = runCli({"mesh", "repair", "sphere:4:8", "-o", out}, scratch.path());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shadelab
