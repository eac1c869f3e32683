// The web module's session (apps/web/module/web_session.h), natively: its frames are the bytes
// `shadelab render` writes for the same arguments, it keeps meshes between frames and reads a
// file again when it changes, and its scene text, camera moves and parameter table are what the
// page builds on. tests/web/node_identity.test.mjs checks the WebAssembly build against the CLI.
#include "web/module/web_session.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using Args = std::vector<std::string>;

class WebSessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("shadelab_web_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    static std::string quote(const std::string& arg) {
        std::string out = "'";
        for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }

    // The RGBA bytes of `shadelab render args -o OUT.png`, read back from the PNG.
    std::vector<std::uint8_t> cliRgba(const Args& args, int& width, int& height) {
        std::string command = quote(SHADELAB_CLI_PATH) + " render";
        for (const std::string& arg : args) command += " " + quote(arg);
        command += " -o " + quote(path("cli.png")) + " 2> " + quote(path("cli.err"));
        int status = std::system(command.c_str());
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
        Image image = readPng(path("cli.png"));
        width = image.width;
        height = image.height;
        return rgbaOf(image);
    }

    static std::vector<std::uint8_t> rgbaOf(const Image& image) {
        std::size_t n = static_cast<std::size_t>(image.width) * image.height;
        std::vector<std::uint8_t> rgba(n * 4);
        for (std::size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) rgba[4 * i + c] = image.pixels[3 * i + c];
            rgba[4 * i + 3] = image.alpha.empty() ? 255 : image.alpha[i];
        }
        return rgba;
    }

    void writeText(const std::string& name, const std::string& text) {
        std::ofstream(path(name), std::ios::binary) << text;
    }

    fs::path dir_;
};

// The option lists the page sends: every shading mode and normals mode, supersampling, sRGB,
// transparent and coloured backgrounds, lights of each type, the terms, culling, the demo scene.
std::vector<Args> pageStates() {
    return {
        {},  // the demo scene
        {"sphere:12:24", "--size", "64x48", "--shading", "flat"},
        {"sphere:12:24", "--size", "64x48", "--shading", "gouraud", "--ssaa", "2"},
        {"sphere:12:24", "--size", "64x48", "--shading", "phong", "--srgb", "--ks", "0.8",
         "--shininess", "40", "--specular", "blinn"},
        {"torus:16:32", "--size", "64x48", "--normals", "area", "--crease", "30", "--two-sided",
         "on", "--cull", "none"},
        {"cube", "--size", "50x40", "--background", "0.2,0.3,0.4,0.5", "--ssaa", "3"},
        {"cube", "--size", "50x40", "--terms", "ambient,specular", "--ambient", "0.3,0.2,0.1"},
        {"sphere:16:32", "--size", "48x48", "--light",
         "type=spot position=0,2,2 direction=0,-1,-1 cutoff=25 exponent=8", "--light",
         "type=directional direction=1,0,-1 diffuse=0.2,0.3,0.9", "--light",
         "position=2,2,2 attenuation=1,0.2,0.05"},
        {"plane:4", "--size", "40x30", "--eye", "0,3,3", "--target", "0,0,0", "--fov", "50",
         "--projection", "orthographic"},
    };
}

TEST_F(WebSessionTest, FramesAreTheBytesTheCliWrites) {
    WebSession session;
    for (const Args& args : pageStates()) {
        const WebFrame& frame = session.render(args);
        int width = 0, height = 0;
        std::vector<std::uint8_t> expected = cliRgba(args, width, height);
        ASSERT_EQ(frame.width, width);
        ASSERT_EQ(frame.height, height);
        ASSERT_EQ(frame.rgba.size(), static_cast<std::size_t>(width) * height * 4);
        EXPECT_TRUE(frame.rgba == expected) << "args: " << ::testing::PrintToString(args);
        EXPECT_GE(frame.ms, 0.0);
    }
}

TEST_F(WebSessionTest, GalleryScenesAreTheBytesTheCliWrites) {
    WebSession session;
    for (const char* name : {"03_specular.toml", "07_shading_methods.toml", "11_tjunction.toml"}) {
        Args args = {"--scene", std::string(SHADELAB_SOURCE_DIR) + "/scenes/gallery/" + name};
        const WebFrame& frame = session.render(args);
        int width = 0, height = 0;
        EXPECT_TRUE(frame.rgba == cliRgba(args, width, height)) << name;
    }
}

TEST_F(WebSessionTest, FramesAreTheLibraryRendersBytes) {
    Args args = {"sphere:8:16", "--size", "33x17", "--shading", "gouraud", "--srgb"};
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    Image image = render(command.scene, loadSceneMeshes(command.scene));
    WebSession session;
    EXPECT_TRUE(session.render(args).rgba == rgbaOf(image));
}

TEST_F(WebSessionTest, AMeshIsReadOnceWhileOnlyParametersChange) {
    writeText("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    WebSession session;
    std::vector<std::vector<std::uint8_t>> frames;
    for (const char* kd : {"0.1", "0.5", "0.9"}) {
        frames.push_back(
            session.render({path("tri.obj"), "--size", "20x20", "--kd", kd, "--srgb"}).rgba);
    }
    EXPECT_EQ(session.meshLoads(), 1u);
    EXPECT_FALSE(frames[0] == frames[2]);
}

TEST_F(WebSessionTest, AFileWrittenAgainIsReadAgain) {
    // A dropped file of the same name replaces the mesh: its size (and time) differ.
    writeText("drop.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    WebSession session;
    Args args = {path("drop.obj"), "--size",   "24x24",    "--eye",
                 "0.5,0.5,3",      "--target", "0.5,0.5,0"};
    std::vector<std::uint8_t> first = session.render(args).rgba;
    writeText("drop.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    std::vector<std::uint8_t> second = session.render(args).rgba;
    EXPECT_EQ(session.meshLoads(), 2u);
    EXPECT_FALSE(first == second);
    int width = 0, height = 0;
    EXPECT_TRUE(second == cliRgba(args, width, height));
}

TEST_F(WebSessionTest, ErrorsAreTheClisMessages) {
    WebSession session;
    try {
        session.render({"sphere", "--shading", "phongg"});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Usage);
        EXPECT_NE(std::string(e.what()).find("--shading"), std::string::npos) << e.what();
    }
    EXPECT_THROW(session.render({path("missing.obj")}), Error);
    try {
        session.render({"sphere", "--depth", "d.npy"});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--depth"), std::string::npos) << e.what();
    }
    EXPECT_THROW(session.render({"sphere", "-o", "x.png"}), Error);
    // A failed request leaves the session working.
    EXPECT_EQ(session.render({"sphere", "--size", "8x8"}).width, 8);
}

TEST_F(WebSessionTest, TheExplanationIsTheClisAndNamesTheRenderedPixel) {
    WebSession session;
    for (const char* shading : {"flat", "gouraud", "phong"}) {
        Args args = {"sphere:10:20", "--size",
                     "40x30",        "--shading",
                     shading,        "--srgb",
                     "--light",      "type=spot position=0,2,2 direction=0,-1,-1 cutoff=40"};
        const int x = 21, y = 14;
        std::string json = session.explainJson(args, x, y);
        nlohmann::json e = nlohmann::json::parse(json);
        EXPECT_EQ(e["hit"], true) << json;
        const WebFrame& frame = session.render(args);
        const std::size_t at = (static_cast<std::size_t>(y) * frame.width + x) * 4;
        for (int c = 0; c < 4; ++c) EXPECT_EQ(e["pixel"][c], frame.rgba[at + c]) << shading;
        std::string command = quote(SHADELAB_CLI_PATH) + " explain";
        for (const std::string& arg : args) command += " " + quote(arg);
        command += " --pixel 21,14 --json > " + quote(path("cli.json"));
        ASSERT_EQ(std::system(command.c_str()), 0) << command;
        std::ifstream in(path("cli.json"));
        std::stringstream cli;
        cli << in.rdbuf();
        EXPECT_EQ(nlohmann::json::parse(cli.str()), e) << shading;
    }
    try {
        session.explainJson({"sphere", "--size", "8x8"}, 8, 0);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
    }
}

TEST_F(WebSessionTest, SceneTextReadsBackToTheSameImage) {
    WebSession session;
    Args args = {
        "sphere:10:20", "--size",      "40x30",
        "--shading",    "gouraud",     "--ks",
        "0.7",          "--light",     "type=spot position=0,2,2 direction=0,-1,-1 cutoff=30",
        "--background", "0.1,0.2,0.3", "--srgb"};
    std::string text = session.sceneText(args);
    EXPECT_NE(text.find("gouraud"), std::string::npos) << text;
    writeText("saved.toml", text);
    std::vector<std::uint8_t> direct = session.render(args).rgba;
    EXPECT_TRUE(session.render({"--scene", path("saved.toml")}).rgba == direct) << text;
}

// The moved camera's options, as the page applies them: set each, remove each null.
Args applyCameraOptions(Args args, const std::string& json) {
    nlohmann::json options = nlohmann::json::parse(json);
    for (auto it = options.begin(); it != options.end(); ++it) {
        const std::string flag = "--" + it.key();
        for (std::size_t i = 0; i < args.size();) {
            if (args[i] == flag)
                args.erase(args.begin() + i, args.begin() + i + 2);
            else
                ++i;
        }
        if (!it.value().is_null()) {
            args.push_back(flag);
            args.push_back(it.value().get<std::string>());
        }
    }
    return args;
}

Camera cameraOf(const Args& args) {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    return resolveCamera(command.scene, loadSceneMeshes(command.scene));
}

TEST_F(WebSessionTest, MovingTheCameraOrbitsPansAndZoomsTheResolvedCamera) {
    WebSession session;
    // The automatic camera, placed by options that an explicit eye refuses.
    Args start = {"sphere:8:16", "--size", "64x48", "--zoom", "1.5", "--azimuth", "40"};
    const Camera before = cameraOf(start);
    const float distance = length(before.eye - before.target);

    Args orbited = applyCameraOptions(start, session.moveCamera(start, "orbit", 50, 0, 48));
    Camera a = cameraOf(orbited);
    EXPECT_NEAR(length(a.target - before.target), 0, 1e-5f);
    EXPECT_NEAR(length(a.eye - a.target), distance, 1e-4f * distance);
    EXPECT_GT(length(a.eye - before.eye), 0.1f * distance);
    EXPECT_FLOAT_EQ(a.fovYDeg, before.fovYDeg);  // the zoom's narrower view is kept

    Args back = applyCameraOptions(orbited, session.moveCamera(orbited, "orbit", -50, 0, 48));
    EXPECT_NEAR(length(cameraOf(back).eye - before.eye), 0, 1e-4f * distance);

    Args zoomed = applyCameraOptions(start, session.moveCamera(start, "zoom", 0, 2, 48));
    Camera z = cameraOf(zoomed);
    EXPECT_NEAR(length(z.eye - z.target), distance * 0.81f, 1e-4f * distance);

    Args panned = applyCameraOptions(start, session.moveCamera(start, "pan", 10, 0, 48));
    Camera p = cameraOf(panned);
    EXPECT_NEAR(length((p.eye - p.target) - (before.eye - before.target)), 0, 1e-4f * distance);
    EXPECT_GT(length(p.target - before.target), 0.01f * distance);

    EXPECT_THROW(session.moveCamera(start, "roll", 1, 1, 48), Error);
}

TEST_F(WebSessionTest, TheParameterTableHasEveryRowWithItsDefault) {
    nlohmann::json rows = nlohmann::json::parse(WebSession::parameterTableJson());
    ASSERT_EQ(rows.size(), parameterTable().size());
    std::map<std::string, nlohmann::json> byFlag;
    for (const nlohmann::json& row : rows) byFlag[row["flag"].get<std::string>()] = row;
    const nlohmann::json& shading = byFlag.at("--shading");
    EXPECT_EQ(shading["type"], "choice");
    EXPECT_EQ(shading["choices"], nlohmann::json({"flat", "gouraud", "phong"}));
    EXPECT_EQ(shading["default"],
              formatParamValue(defaultParamValue(*findParameterByFlag("--shading"))));
    const nlohmann::json& ks = byFlag.at("--ks");
    EXPECT_EQ(ks["owner"], "material");
    EXPECT_EQ(ks["rule"]["min"], 0);
    EXPECT_TRUE(ks["rule"]["max"].is_null());
    EXPECT_GT(ks["slider"]["max"].get<double>(), 0);
    EXPECT_EQ(byFlag.at("--srgb")["bareFlag"], true);
    EXPECT_EQ(byFlag.at("--eye")["defaultNote"], "framed");
}

}  // namespace
}  // namespace shadelab
