// Tests of the `shadelab render` / `shadelab bench` command line: every option, the defaults,
// flags over the scene file, and the error messages.
#include "cli/render_options.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/scene/demo_scene.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using Args = std::vector<std::string>;

struct Failure {
    std::string message;
    ErrorKind kind = ErrorKind::Input;
};

Failure parseFailure(const Args& args, bool bench = false) {
    try {
        parseRenderArgs(args, bench);
    } catch (const Error& e) {
        return {e.what(), e.kind()};
    }
    return {"(no error)", ErrorKind::Input};
}

void expectVec(Vec3 actual, Vec3 expected) {
    EXPECT_EQ(actual.x, expected.x);
    EXPECT_EQ(actual.y, expected.y);
    EXPECT_EQ(actual.z, expected.z);
}

TEST(RenderOptions, DefaultsMatchTheDocumentedTable) {
    RenderCommand command = parseRenderArgs({"bunny.obj", "-o", "out.png"}, false);
    EXPECT_FALSE(command.help);
    EXPECT_EQ(command.outputPath, "out.png");
    EXPECT_FALSE(command.stats);
    EXPECT_EQ(command.benchFrames, 10);
    const Scene& scene = command.scene;
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].mesh, "bunny.obj");
    const RenderOptions& o = scene.options;
    EXPECT_EQ(o.width, 800);
    EXPECT_EQ(o.height, 600);
    EXPECT_EQ(o.shading, ShadingMode::Phong);
    EXPECT_EQ(o.interpolation, Interpolation::Perspective);
    EXPECT_EQ(o.normals, NormalMethod::Auto);
    EXPECT_EQ(o.creaseDeg, 180.0f);
    EXPECT_EQ(o.specular, SpecularModel::Phong);
    EXPECT_TRUE(o.twoSided);
    EXPECT_EQ(o.cull, CullMode::None);
    expectVec(o.background, {0, 0, 0});
    EXPECT_EQ(o.ssaa, 1);
    EXPECT_FALSE(o.srgb);
    EXPECT_EQ(o.threads, 0);
    EXPECT_TRUE(o.terms.ambient && o.terms.diffuse && o.terms.specular && o.terms.emission);
    EXPECT_FALSE(scene.camera.has_value());  // framed on the mesh at render time
    EXPECT_EQ(scene.fovYDeg, 45.0f);
    expectVec(scene.ambient, {1, 1, 1});
    EXPECT_TRUE(scene.lights.empty());  // the renderer's one white light near the camera
    const Material& m = scene.objects[0].material;
    EXPECT_EQ(m.ka, 0.1f);
    EXPECT_EQ(m.kd, 0.7f);
    EXPECT_EQ(m.ks, 0.5f);
    EXPECT_EQ(m.shininess, 32.0f);
    expectVec(m.color, {1, 1, 1});
    expectVec(m.specularColor, {1, 1, 1});
}

TEST(RenderOptions, EveryOptionIsApplied) {
    RenderCommand command = parseRenderArgs({"mesh.obj",    "--size",
                                             "320x200",     "--shading",
                                             "flat",        "--interpolation",
                                             "screen",      "--normals",
                                             "area",        "--crease",
                                             "45",          "--eye",
                                             "1,2,3",       "--target",
                                             "0,1,0",       "--up",
                                             "0,0,1",       "--fov",
                                             "60",          "--near",
                                             "0.5",         "--far",
                                             "40",          "--ambient",
                                             "0.2,0.3,0.4", "--ka",
                                             "0.25",        "--kd",
                                             "0.5",         "--ks",
                                             "0.75",        "--shininess",
                                             "8",           "--color",
                                             "1,0.5,0",     "--specular-color",
                                             "0,0,1",       "--emission",
                                             "0.1,0.2,0.3", "--specular",
                                             "blinn",       "--two-sided",
                                             "off",         "--cull",
                                             "back",        "--background",
                                             "0.5",         "--ssaa",
                                             "4",           "--srgb",
                                             "--threads",   "3",
                                             "--terms",     "diffuse,emission",
                                             "--stats",     "--output",
                                             "img.png"},
                                            false);
    const Scene& scene = command.scene;
    const RenderOptions& o = scene.options;
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 200);
    EXPECT_EQ(o.shading, ShadingMode::Flat);
    EXPECT_EQ(o.interpolation, Interpolation::Screen);
    EXPECT_EQ(o.normals, NormalMethod::Area);
    EXPECT_EQ(o.creaseDeg, 45.0f);
    ASSERT_TRUE(scene.camera.has_value());
    expectVec(scene.camera->eye, {1, 2, 3});
    expectVec(scene.camera->target, {0, 1, 0});
    expectVec(scene.camera->up, {0, 0, 1});
    EXPECT_EQ(scene.camera->fovYDeg, 60.0f);
    EXPECT_EQ(scene.fovYDeg, 60.0f);
    EXPECT_EQ(scene.camera->nearPlane, 0.5f);
    EXPECT_EQ(scene.camera->farPlane, 40.0f);
    expectVec(scene.ambient, {0.2f, 0.3f, 0.4f});
    const Material& m = scene.objects[0].material;
    EXPECT_EQ(m.ka, 0.25f);
    EXPECT_EQ(m.kd, 0.5f);
    EXPECT_EQ(m.ks, 0.75f);
    EXPECT_EQ(m.shininess, 8.0f);
    expectVec(m.color, {1, 0.5f, 0});
    expectVec(m.specularColor, {0, 0, 1});
    expectVec(m.emission, {0.1f, 0.2f, 0.3f});
    EXPECT_EQ(o.specular, SpecularModel::Blinn);
    EXPECT_FALSE(o.twoSided);
    EXPECT_EQ(o.cull, CullMode::Back);
    expectVec(o.background, Vec3(0.5f));
    EXPECT_EQ(o.ssaa, 4);
    EXPECT_TRUE(o.srgb);
    EXPECT_EQ(o.threads, 3);
    EXPECT_FALSE(o.terms.ambient);
    EXPECT_TRUE(o.terms.diffuse);
    EXPECT_FALSE(o.terms.specular);
    EXPECT_TRUE(o.terms.emission);
    EXPECT_TRUE(command.stats);
    EXPECT_EQ(command.outputPath, "img.png");
    EXPECT_EQ(scene.output, "img.png");
}

TEST(RenderOptions, EqualsFormIsTheSameAsASeparateValue) {
    RenderCommand command = parseRenderArgs(
        {"--size=64x48", "--shading=gouraud", "--color=0.5", "--srgb=off", "-o=x.png", "m.obj"},
        false);
    EXPECT_EQ(command.scene.options.width, 64);
    EXPECT_EQ(command.scene.options.height, 48);
    EXPECT_EQ(command.scene.options.shading, ShadingMode::Gouraud);
    expectVec(command.scene.objects[0].material.color, Vec3(0.5f));
    EXPECT_FALSE(command.scene.options.srgb);
    EXPECT_EQ(command.outputPath, "x.png");
}

TEST(RenderOptions, SrgbAcceptsAFollowingOnOrOff) {
    RenderCommand command = parseRenderArgs({"--srgb", "off", "m.obj", "-o", "x.png"}, false);
    EXPECT_FALSE(command.scene.options.srgb);
    EXPECT_EQ(command.scene.objects[0].mesh, "m.obj");
}

TEST(RenderOptions, ColourMayBeASingleGreyNumber) {
    RenderCommand command =
        parseRenderArgs({"m.obj", "--ambient", "0.3", "--emission", "0", "-o", "x.png"}, false);
    expectVec(command.scene.ambient, Vec3(0.3f));
    expectVec(command.scene.objects[0].material.emission, Vec3(0.0f));
}

TEST(RenderOptions, NoMeshAndNoSceneGiveTheDemoScene) {
    RenderCommand command = parseRenderArgs({"-o", "demo.png"}, false);
    Scene demo = demoScene();
    ASSERT_EQ(command.scene.objects.size(), demo.objects.size());
    for (std::size_t i = 0; i < demo.objects.size(); ++i)
        EXPECT_EQ(command.scene.objects[i].mesh, demo.objects[i].mesh);
    EXPECT_EQ(command.scene.lights.size(), demo.lights.size());
    EXPECT_TRUE(command.scene.camera.has_value());
}

TEST(RenderOptions, DemoSceneLightsAndCameraAreValid) {
    Scene demo = demoScene();
    ASSERT_TRUE(demo.camera.has_value());
    EXPECT_NO_THROW(validateCamera(*demo.camera));
    EXPECT_GE(demo.lights.size(), 2u);
    EXPECT_GE(demo.objects.size(), 3u);
}

TEST(RenderOptions, HelpWinsOverEverythingElse) {
    RenderCommand command = parseRenderArgs({"--shadng", "x", "--help"}, false);
    EXPECT_TRUE(command.help);
    EXPECT_TRUE(parseRenderArgs({"-h"}, true).help);
}

TEST(RenderOptions, HelpTextDocumentsEveryOptionAndTheExitCodes) {
    std::string help = renderHelpText();
    for (const char* option : {"--scene",      "--output",
                               "-o",           "--size",
                               "--shading",    "--interpolation",
                               "--normals",    "--crease",
                               "--eye",        "--target",
                               "--up",         "--fov",
                               "--near",       "--far",
                               "--ambient",    "--light",
                               "--ka",         "--kd",
                               "--ks",         "--shininess",
                               "--color",      "--specular-color",
                               "--emission",   "--specular",
                               "--two-sided",  "--cull",
                               "--background", "--ssaa",
                               "--srgb",       "--threads",
                               "--terms",      "--frames",
                               "--stats",      "[[light]]",
                               "[[object]]",   "Exit codes",
                               "Example"})
        EXPECT_NE(help.find(option), std::string::npos) << option;
    for (const char* code :
         {"0 success", "1 internal", "2 usage", "3 unreadable", "4 the output", "5 over a limit"})
        EXPECT_NE(help.find(code), std::string::npos) << code;
    std::size_t lineStart = 0;
    while (lineStart < help.size()) {
        std::size_t lineEnd = help.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = help.size();
        EXPECT_LE(lineEnd - lineStart, 100u) << help.substr(lineStart, lineEnd - lineStart);
        lineStart = lineEnd + 1;
    }
}

TEST(RenderOptions, UnknownOptionSuggestsTheNearestOne) {
    Failure failure = parseFailure({"--shadng", "flat", "-o", "x.png"});
    EXPECT_EQ(failure.kind, ErrorKind::Usage);
    EXPECT_EQ(failure.message, "unknown option '--shadng' (did you mean '--shading'?)");
    EXPECT_EQ(parseFailure({"--specular-colour=1"}).message,
              "unknown option '--specular-colour' (did you mean '--specular-color'?)");
    EXPECT_EQ(parseFailure({"--zzzzzz"}).message, "unknown option '--zzzzzz'");
}

TEST(RenderOptions, BadValuesNameTheOption) {
    struct Case {
        Args args;
        const char* message;
    };
    const Case cases[] = {
        {{"--size", "12x"}, "--size: expected WxH with whole numbers from 1 to 16384, got '12x'"},
        {{"--size", "0x10"}, "--size: expected WxH with whole numbers from 1 to 16384, got '0x10'"},
        {{"--size", "-5x10"},
         "--size: expected WxH with whole numbers from 1 to 16384, got '-5x10'"},
        {{"--shading", "phogn"},
         "--shading: expected flat, gouraud or phong, got 'phogn' (did you mean 'phong'?)"},
        {{"--cull", "both"}, "--cull: expected none, back or front, got 'both'"},
        {{"--ka", "-0.5"}, "--ka: must be at least 0, got '-0.5'"},
        {{"--kd", "abc"}, "--kd: expected a number, got 'abc'"},
        {{"--ks", "nan"}, "--ks: expected a number, got 'nan'"},
        {{"--fov", "inf"}, "--fov: expected a number, got 'inf'"},
        {{"--fov", "180"}, "--fov: must be greater than 0 and less than 180, got '180'"},
        {{"--crease", "181"}, "--crease: must be from 0 to 180, got '181'"},
        {{"--shininess", "-1"}, "--shininess: must be at least 0, got '-1'"},
        {{"--ssaa", "17"}, "--ssaa: must be from 1 to 16, got '17'"},
        {{"--ssaa", "2.5"}, "--ssaa: expected a whole number, got '2.5'"},
        {{"--threads", "-1"}, "--threads: must be from 0 to 1024, got '-1'"},
        {{"--eye", "1,2"}, "--eye: expected X,Y,Z (three numbers separated by commas), got '1,2'"},
        {{"--color", "red"}, "--color: expected R,G,B or a single grey number, got 'red'"},
        {{"--color", "1,-1,1"}, "--color: must not have a negative component, got '1,-1,1'"},
        {{"--two-sided", "maybe"}, "--two-sided: expected on or off, got 'maybe'"},
        {{"--terms", "ambient,difuse"},
         "--terms: expected a comma-separated list of ambient, diffuse, specular or emission, "
         "got 'difuse' (did you mean 'diffuse'?)"},
        {{"--stats=yes"}, "--stats: takes no value"},
        {{"--size"}, "--size: missing value (WxH)"},
        {{"--frames", "5"}, "--frames: is only for 'shadelab bench'"},
        {{"a.obj", "b.obj"},
         "unexpected argument 'b.obj': only one MESH can be given (after "
         "'a.obj')"},
        {{"--near", "0.5", "-o", "x.png", "m.obj"},
         "--near: needs --eye or --target (or a scene file [camera] with eye or target): "
         "without them the camera is framed on the objects"},
        {{"--eye", "0,0,0", "-o", "x.png", "m.obj"}, "--eye: eye and target are the same point"},
        {{"--eye", "0,0,5", "--near", "2", "--far", "1", "-o", "x.png", "m.obj"},
         "--eye/--near/--far: far must be greater than near"},
        {{"m.obj"}, "-o/--output: missing: give -o FILE.png (or output.file in the scene file)"},
    };
    for (const Case& c : cases) {
        Failure failure = parseFailure(c.args);
        EXPECT_EQ(failure.message, c.message);
        EXPECT_EQ(failure.kind, ErrorKind::Usage) << c.message;
    }
}

TEST(RenderOptions, HugeSizeIsRefusedAsOverTheLimit) {
    Failure failure = parseFailure({"--size", "100000x100000", "-o", "x.png"});
    EXPECT_EQ(failure.kind, ErrorKind::Limit);
    EXPECT_EQ(failure.message, "--size: 100000x100000 is over the limit of 16384 pixels per side");
    EXPECT_EQ(parseFailure({"--size", "99999999999999999999999x2"}).kind, ErrorKind::Limit);
}

TEST(RenderOptions, TotalSamplesOverTheLimitAreRefused) {
    Failure failure = parseFailure({"m.obj", "--size", "16384x16384", "--ssaa", "16", "-o", "x"});
    EXPECT_EQ(failure.kind, ErrorKind::Limit);
    EXPECT_EQ(failure.message,
              "--size/--ssaa: 16384x16384 pixels with ssaa 16 are 68719476736 samples, over the "
              "limit of " +
                  std::to_string(kMaxImageSamples));
    EXPECT_NO_THROW(
        parseRenderArgs({"m.obj", "--size", "1000x1000", "--ssaa", "4", "-o", "x"}, false));
}

TEST(RenderOptions, LightSyntaxSetsEveryField) {
    RenderCommand command = parseRenderArgs(
        {"m.obj", "-o", "x.png", "--light",
         "position=1,2,3 diffuse=1,0.5,0 specular=0.25 attenuation=1,0.1,0.01", "--light",
         "type=directional direction=0,-1,0 intensity=0.5", "--light",
         "type=spot position=0,4,0  direction=0,-1,0 intensity=0.9 specular=0.1 cutoff=20 "
         "exponent=4"},
        false);
    const std::vector<Light>& lights = command.scene.lights;
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_EQ(lights[0].kind, LightKind::Point);
    expectVec(lights[0].position, {1, 2, 3});
    expectVec(lights[0].diffuse, {1, 0.5f, 0});
    expectVec(lights[0].specular, Vec3(0.25f));
    expectVec(lights[0].attenuation, {1, 0.1f, 0.01f});
    EXPECT_EQ(lights[1].kind, LightKind::Directional);
    expectVec(lights[1].direction, {0, -1, 0});
    expectVec(lights[1].diffuse, Vec3(0.5f));
    expectVec(lights[1].specular, Vec3(0.5f));
    EXPECT_EQ(lights[2].kind, LightKind::Spot);
    expectVec(lights[2].diffuse, Vec3(0.9f));
    expectVec(lights[2].specular, Vec3(0.1f));  // specular= wins over intensity=
    EXPECT_EQ(lights[2].spotCutoffDeg, 20.0f);
    EXPECT_EQ(lights[2].spotExponent, 4.0f);
}

TEST(RenderOptions, BadLightsNameTheKey) {
    struct Case {
        const char* spec;
        const char* message;
    };
    const Case cases[] = {
        {"posiiton=1,2,3", "--light: unknown key 'posiiton' (did you mean 'position'?)"},
        {"position", "--light: expected key=value items separated by spaces, got 'position'"},
        {"diffuse=1", "--light: a point light needs position=X,Y,Z"},
        {"type=spot position=0,1,0", "--light: a spot light needs direction=X,Y,Z"},
        {"position=0,1,0 cutoff=10",
         "--light: 'cutoff' applies only to spot lights, and this is a point light"},
        {"type=directional direction=0,-1,0 attenuation=1,0,0",
         "--light: 'attenuation' applies only to point and spot lights, and this is a "
         "directional light"},
        {"type=lamp position=0,1,0",
         "--light type: expected point, directional or spot, got 'lamp'"},
        {"position=1,2",
         "--light position: expected X,Y,Z (three numbers separated by commas), "
         "got '1,2'"},
        {"position=0,1,0 attenuation=0,0,0",
         "--light attenuation: must have no negative coefficient and not all zero "
         "(1 / (a + b d + c d^2)), got '0,0,0'"},
        {"type=spot position=0,1,0 direction=0,-1,0 cutoff=95",
         "--light cutoff: must be from 0 to 90, got '95'"},
        {"type=directional direction=0,0,0", "--light direction: must not be the zero vector"},
        {"position=0,1,0 position=1,1,1", "--light: 'position' is given twice"},
        {"  ", "--light: expected key=value items such as \"position=X,Y,Z diffuse=R,G,B\""},
    };
    for (const Case& c : cases) {
        Failure failure = parseFailure({"m.obj", "-o", "x.png", "--light", c.spec});
        EXPECT_EQ(failure.message, c.message);
        EXPECT_EQ(failure.kind, ErrorKind::Usage) << c.spec;
    }
}

TEST(RenderOptions, BenchNeedsNoOutputAndTakesFrames) {
    RenderCommand command = parseRenderArgs({"m.obj", "--frames", "25"}, true);
    EXPECT_EQ(command.benchFrames, 25);
    EXPECT_TRUE(command.outputPath.empty());
    EXPECT_EQ(parseFailure({"--frames", "0"}, true).message,
              "--frames: must be from 1 to 100000, got '0'");
}

TEST(RenderOptions, FovAloneKeepsTheAutomaticFraming) {
    RenderCommand command = parseRenderArgs({"m.obj", "--fov", "30", "-o", "x.png"}, false);
    EXPECT_FALSE(command.scene.camera.has_value());
    EXPECT_EQ(command.scene.fovYDeg, 30.0f);
}

TEST(RenderOptions, EyeAloneGivesACameraWithDefaultsForTheRest) {
    RenderCommand command =
        parseRenderArgs({"m.obj", "--fov", "30", "--eye", "0,1,4", "-o", "x.png"}, false);
    ASSERT_TRUE(command.scene.camera.has_value());
    const Camera& camera = *command.scene.camera;
    expectVec(camera.eye, {0, 1, 4});
    expectVec(camera.target, Camera{}.target);
    EXPECT_EQ(camera.fovYDeg, 30.0f);
    EXPECT_EQ(camera.nearPlane, Camera{}.nearPlane);
}

class RenderOptionsWithScene : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("shadelab_render_options_test_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder_);
        scenePath_ = (folder_ / "scene.toml").string();
        std::ofstream(scenePath_) << R"(
ambient = 0.5
[output]
file = "from_scene.png"
size = [100, 50]
ssaa = 2
[render]
shading = "flat"
cull = "back"
[camera]
eye = [0, 0, 10]
fov = 20
[[light]]
position = [1, 1, 1]
[[light]]
position = [2, 2, 2]
[[object]]
mesh = "a.obj"
[object.material]
kd = 0.2
ks = 0.1
[[object]]
mesh = "sphere:8:16"
[object.material]
kd = 0.3
ks = 0.2
)";
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path folder_;
    std::string scenePath_;
};

TEST_F(RenderOptionsWithScene, SceneFileIsAppliedAndKeptWhereNoFlagSaysOtherwise) {
    RenderCommand command = parseRenderArgs({"--scene", scenePath_}, false);
    const Scene& scene = command.scene;
    EXPECT_EQ(command.scenePath, scenePath_);
    EXPECT_EQ(command.outputPath, (folder_ / "from_scene.png").string());  // beside the scene
    EXPECT_EQ(scene.options.width, 100);
    EXPECT_EQ(scene.options.shading, ShadingMode::Flat);
    EXPECT_EQ(scene.lights.size(), 2u);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(fs::path(scene.objects[0].mesh), folder_ / "a.obj");
    EXPECT_EQ(scene.objects[1].mesh, "sphere:8:16");
}

TEST_F(RenderOptionsWithScene, FlagsOverrideTheSceneFile) {
    RenderCommand command = parseRenderArgs(
        {"--shading", "phong", "--scene", scenePath_, "--size", "64x32", "-o", "flag.png",
         "--light", "position=9,9,9", "--kd", "0.9", "--fov", "50", "--ambient", "0.1"},
        false);
    const Scene& scene = command.scene;
    EXPECT_EQ(command.outputPath, "flag.png");
    EXPECT_EQ(scene.options.shading, ShadingMode::Phong);  // flag, though given first
    EXPECT_EQ(scene.options.cull, CullMode::Back);         // from the file
    EXPECT_EQ(scene.options.width, 64);
    EXPECT_EQ(scene.options.height, 32);
    EXPECT_EQ(scene.options.ssaa, 2);
    expectVec(scene.ambient, Vec3(0.1f));
    ASSERT_EQ(scene.lights.size(), 1u);  // the first --light replaces the file's lights
    expectVec(scene.lights[0].position, {9, 9, 9});
    ASSERT_TRUE(scene.camera.has_value());
    expectVec(scene.camera->eye, {0, 0, 10});
    EXPECT_EQ(scene.camera->fovYDeg, 50.0f);
    // Material flags apply to every object; the other coefficients stay as the file set them.
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].material.kd, 0.9f);
    EXPECT_EQ(scene.objects[1].material.kd, 0.9f);
    EXPECT_EQ(scene.objects[0].material.ks, 0.1f);
    EXPECT_EQ(scene.objects[1].material.ks, 0.2f);
}

TEST_F(RenderOptionsWithScene, MeshReplacesTheObjectsAndKeepsMaterialFlags) {
    RenderCommand command =
        parseRenderArgs({"--scene", scenePath_, "bunny.obj", "--ks", "0.8"}, false);
    const Scene& scene = command.scene;
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].mesh, "bunny.obj");  // relative to the working directory
    EXPECT_EQ(scene.objects[0].material.ks, 0.8f);
    EXPECT_EQ(scene.objects[0].material.kd, Material{}.kd);
    EXPECT_EQ(scene.lights.size(), 2u);  // the rest of the scene stays
}

TEST_F(RenderOptionsWithScene, SceneFileErrorsKeepTheirKindAndPosition) {
    std::string bad = (folder_ / "bad.toml").string();
    std::ofstream(bad) << "[render]\nshading = \"smooth\"\n";
    try {
        parseRenderArgs({"--scene", bad, "-o", "x.png"}, false);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()).rfind(bad + ":2:11: 'shading' in [render]", 0), 0u)
            << e.what();
    }
    EXPECT_EQ(parseFailure({"--scene", (folder_ / "none.toml").string(), "-o", "x"}).kind,
              ErrorKind::Input);
}

TEST_F(RenderOptionsWithScene, FlagErrorsComeBeforeTheSceneFileIsRead) {
    Failure failure =
        parseFailure({"--scene", (folder_ / "none.toml").string(), "--ssaa", "99", "-o", "x"});
    EXPECT_EQ(failure.kind, ErrorKind::Usage);
}

TEST(RenderOptions, ViewTakesAScriptAndNeedsNoOutput) {
    RenderCommand command = parseRenderArgs({"cube", "--script", "steps.txt", "--shading", "flat"},
                                            RenderCommandKind::View);
    EXPECT_EQ(command.scriptPath, "steps.txt");
    EXPECT_TRUE(command.outputPath.empty());
    EXPECT_EQ(command.scene.options.shading, ShadingMode::Flat);
}

TEST(RenderOptions, ViewRefusesOutputOptionsAndOnlyViewTakesAScript) {
    for (const char* option : {"-o", "--stats", "--show-tjunctions"}) {
        Args args = {"cube", option};
        if (std::string(option) == "-o") args.push_back("x.png");
        try {
            parseRenderArgs(args, RenderCommandKind::View);
            ADD_FAILURE() << option << " was accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Usage);
            EXPECT_NE(std::string(e.what()).find("not for 'shadelab view'"), std::string::npos)
                << e.what();
        }
    }
    Failure failure = parseFailure({"cube", "--script", "s.txt", "-o", "x.png"});
    EXPECT_EQ(failure.kind, ErrorKind::Usage);
    EXPECT_NE(failure.message.find("only for 'shadelab view'"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
