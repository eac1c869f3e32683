// `shadelab explain`: the text and --json of one pixel against the image `shadelab render`
// writes with the same options, and its usage errors and exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli/shell_cli_fixture.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

using testing::RunResult;

class ExplainCli : public testing::ShellCliTest {};

constexpr const char* kOptions =
    "torus --size 80x60 --shading gouraud --specular blinn --srgb on "
    "--light 'type=point position=2,2,3 attenuation=1,0.1,0' "
    "--light 'type=spot position=0,3,0 direction=0,-1,0 cutoff=20'";

TEST_F(ExplainCli, JsonPixelIsTheRenderedPixelAndTheTextShowsTheSameNumbers) {
    RunResult render = run(std::string("render ") + kOptions + " -o '" + path("out.png") + "'");
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const Image image = readPng(path("out.png"));
    int explained = 0;
    for (auto [x, y] : {std::pair{40, 30}, std::pair{20, 35}, std::pair{60, 25}, std::pair{1, 1}}) {
        const std::string pixel = std::to_string(x) + "," + std::to_string(y);
        RunResult json = run(std::string("explain ") + kOptions + " --pixel " + pixel + " --json");
        ASSERT_EQ(json.exitCode, 0) << json.err;
        const nlohmann::json j = nlohmann::json::parse(json.out);
        EXPECT_EQ(j["x"], x);
        EXPECT_EQ(j["y"], y);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(j["pixel"][c], image.at(x, y)[c]) << pixel;
        EXPECT_EQ(j["pixel"][3], 255);
        RunResult text = run(std::string("explain ") + kOptions + " --pixel " + pixel);
        ASSERT_EQ(text.exitCode, 0) << text.err;
        EXPECT_NE(text.out.find("pixel " + pixel + " of the 80x60 image"), std::string::npos)
            << text.out;
        // The 8-bit values, as the text's last row shows them.
        const std::string last = text.out.substr(text.out.rfind("pixel (x 255, rounded)"));
        for (int c = 0; c < 3; ++c)
            EXPECT_NE(last.find(" " + std::to_string(static_cast<int>(j["pixel"][c]))),
                      std::string::npos)
                << last;
        if (!j["hit"]) {
            EXPECT_NE(text.out.find("no surface"), std::string::npos) << text.out;
            continue;
        }
        ++explained;
        EXPECT_EQ(j["evaluated_at"], "vertices");
        ASSERT_EQ(j["points"].size(), 3u);
        ASSERT_EQ(j["lights"].size(), 2u);
        EXPECT_EQ(j["lights"][1]["type"], "spot");
        EXPECT_NE(text.out.find("triangle " + std::to_string(static_cast<int>(j["triangle"]))),
                  std::string::npos);
        EXPECT_NE(text.out.find("vertex 2 at"), std::string::npos) << text.out;
        EXPECT_NE(text.out.find("light 1 (spot at (0, 3, 0)"), std::string::npos) << text.out;
    }
    EXPECT_GE(explained, 2);
}

TEST_F(ExplainCli, SceneFileAndFlatShading) {
    write("s.toml",
          "[[object]]\nmesh = \"sphere:8:16\"\n[render]\nshading = \"flat\"\n"
          "[output]\nsize = [40, 30]\n");
    RunResult r = run("explain --scene '" + path("s.toml") + "' --pixel 20,15 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["shading"], "flat");
    EXPECT_EQ(j["evaluated_at"], "centroid");
    EXPECT_EQ(j["width"], 40);
}

TEST_F(ExplainCli, PixelOutsideTheImageIsAUsageErrorNamingTheSize) {
    RunResult r = run("explain sphere --size 64x48 --pixel 64,10");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--pixel 64,10 is outside the 64x48 image"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST_F(ExplainCli, MissingOrMalformedPixelIsAUsageError) {
    RunResult missing = run("explain sphere --size 64x48");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("--pixel X,Y is required (the image is 64x48)"), std::string::npos)
        << missing.err;
    RunResult malformed = run("explain sphere --pixel 3");
    EXPECT_EQ(malformed.exitCode, 2);
    EXPECT_NE(malformed.err.find("--pixel: expected X,Y"), std::string::npos) << malformed.err;
    RunResult noValue = run("explain sphere --pixel");
    EXPECT_EQ(noValue.exitCode, 2);
    EXPECT_NE(noValue.err.find("--pixel: missing value"), std::string::npos) << noValue.err;
}

TEST_F(ExplainCli, OutputIsRefusedAndRenderErrorsKeepTheirExitCodes) {
    RunResult output = run("explain sphere --pixel 1,1 -o '" + path("x.png") + "'");
    EXPECT_EQ(output.exitCode, 2);
    EXPECT_NE(output.err.find("-o: explain writes no image"), std::string::npos) << output.err;
    RunResult unknown = run("explain sphere --pixel 1,1 --shadng flat");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("unknown option '--shadng'"), std::string::npos) << unknown.err;
    RunResult missingMesh = run("explain '" + path("none.obj") + "' --pixel 1,1");
    EXPECT_EQ(missingMesh.exitCode, 3) << missingMesh.err;
    RunResult limit = run("explain sphere --size 20000x10 --pixel 1,1");
    EXPECT_EQ(limit.exitCode, 5) << limit.err;
    RunResult help = run("explain --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: shadelab explain"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
