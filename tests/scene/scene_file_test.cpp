// Tests of the TOML scene file: the schema, the error messages and positions, and the round
// trip through sceneToToml.
#include "shadelab/scene/scene_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "shadelab/core/error.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/parameter_table.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// The message and kind of the Error that parsing text throws ("" when it does not throw).
struct Failure {
    std::string message;
    ErrorKind kind = ErrorKind::Usage;
};

Failure parseFailure(const std::string& text, const std::string& path = "scene.toml") {
    try {
        parseSceneToml(text, path);
    } catch (const Error& e) {
        return {e.what(), e.kind()};
    }
    return {};
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(Vec3 a, Vec3 b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}
bool sameBits(const Mat4& a, const Mat4& b) { return std::memcmp(a.m, b.m, sizeof a.m) == 0; }

void expectNear(Vec3 actual, Vec3 expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

constexpr const char* kFullScene = R"(# every key of the schema
ambient = [0.2, 0.3, 0.4]

[output]
file = "out.png"
size = [320, 240]
ssaa = 2
srgb = true
background = [0.1, 0.2, 0.3]

[render]
shading = "gouraud"
interpolation = "screen"
normals = "angle"
crease = 60.5
specular = "blinn"
two_sided = false
cull = "back"
terms = ["diffuse", "specular"]
threads = 3

[camera]
eye = [1, 2, 3]
target = [0, 0.5, 0]
up = [0, 0, 1]
fov = 30
near = 0.5
far = 50

[[light]]
type = "point"
position = [5, 6, 7]
diffuse = [1, 0.5, 0.25]
specular = 0.75
attenuation = [1, 0.1, 0.01]

[[light]]
type = "directional"
direction = [0, -1, 0]
intensity = 0.5

[[light]]
type = "spot"
position = [0, 4, 0]
direction = [0, -1, 0]
intensity = [0.9, 0.8, 0.7]
specular = 0.3
cutoff = 25
exponent = 8

[[object]]
mesh = "sphere:16:32"
translate = [1, 2, 3]
scale = 2
[object.material]
ka = 0.2
kd = 0.6
ks = 0.9
shininess = 100
color = [1, 0, 0]
specular_color = [0.5, 0.5, 1]
emission = [0.1, 0, 0]

[[object]]
mesh = "cube"
rotate = [0, 90, 0]
)";

TEST(SceneFile, FullSchemaParsesToTheRightValues) {
    Scene scene = parseSceneToml(kFullScene, "full.toml");
    EXPECT_TRUE(sameBits(scene.ambient, {0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(scene.output, "out.png");

    const RenderOptions& o = scene.options;
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 240);
    EXPECT_EQ(o.ssaa, 2);
    EXPECT_TRUE(o.srgb);
    EXPECT_TRUE(sameBits(o.background, {0.1f, 0.2f, 0.3f}));
    EXPECT_EQ(o.shading, ShadingMode::Gouraud);
    EXPECT_EQ(o.interpolation, Interpolation::Screen);
    EXPECT_EQ(o.normals, NormalMethod::Angle);
    EXPECT_EQ(o.creaseDeg, 60.5f);
    EXPECT_EQ(o.specular, SpecularModel::Blinn);
    EXPECT_FALSE(o.twoSided);
    EXPECT_EQ(o.cull, CullMode::Back);
    EXPECT_FALSE(o.terms.ambient);
    EXPECT_TRUE(o.terms.diffuse);
    EXPECT_TRUE(o.terms.specular);
    EXPECT_FALSE(o.terms.emission);
    EXPECT_EQ(o.threads, 3);

    ASSERT_TRUE(scene.camera.has_value());
    EXPECT_TRUE(sameBits(scene.camera->eye, {1, 2, 3}));
    EXPECT_TRUE(sameBits(scene.camera->target, {0, 0.5f, 0}));
    EXPECT_TRUE(sameBits(scene.camera->up, {0, 0, 1}));
    EXPECT_EQ(scene.camera->fovYDeg, 30.0f);
    EXPECT_EQ(scene.fovYDeg, 30.0f);
    EXPECT_EQ(scene.camera->nearPlane, 0.5f);
    EXPECT_EQ(scene.camera->farPlane, 50.0f);

    ASSERT_EQ(scene.lights.size(), 3u);
    const Light& point = scene.lights[0];
    EXPECT_EQ(point.kind, LightKind::Point);
    EXPECT_TRUE(sameBits(point.position, {5, 6, 7}));
    EXPECT_TRUE(sameBits(point.diffuse, {1, 0.5f, 0.25f}));
    EXPECT_TRUE(sameBits(point.specular, Vec3(0.75f)));
    EXPECT_TRUE(sameBits(point.attenuation, {1, 0.1f, 0.01f}));
    const Light& directional = scene.lights[1];
    EXPECT_EQ(directional.kind, LightKind::Directional);
    EXPECT_TRUE(sameBits(directional.direction, {0, -1, 0}));
    EXPECT_TRUE(sameBits(directional.diffuse, Vec3(0.5f)));
    EXPECT_TRUE(sameBits(directional.specular, Vec3(0.5f)));
    const Light& spot = scene.lights[2];
    EXPECT_EQ(spot.kind, LightKind::Spot);
    EXPECT_TRUE(sameBits(spot.diffuse, {0.9f, 0.8f, 0.7f}));  // from intensity
    EXPECT_TRUE(sameBits(spot.specular, Vec3(0.3f)));         // specular wins over intensity
    EXPECT_EQ(spot.spotCutoffDeg, 25.0f);
    EXPECT_EQ(spot.spotExponent, 8.0f);

    ASSERT_EQ(scene.objects.size(), 2u);
    const SceneObject& sphere = scene.objects[0];
    EXPECT_EQ(sphere.mesh, "sphere:16:32");
    expectNear(transformPoint(sphere.worldFromObject, {1, 0, 0}), {3, 2, 3});
    const Material& m = sphere.material;
    EXPECT_EQ(m.ka, 0.2f);
    EXPECT_EQ(m.kd, 0.6f);
    EXPECT_EQ(m.ks, 0.9f);
    EXPECT_EQ(m.shininess, 100.0f);
    EXPECT_TRUE(sameBits(m.color, {1, 0, 0}));
    EXPECT_TRUE(sameBits(m.specularColor, {0.5f, 0.5f, 1}));
    EXPECT_TRUE(sameBits(m.emission, {0.1f, 0, 0}));

    // 90 degrees about y takes +x to -z; the material keeps its defaults.
    const SceneObject& cube = scene.objects[1];
    expectNear(transformPoint(cube.worldFromObject, {1, 0, 0}), {0, 0, -1});
    EXPECT_EQ(cube.material.kd, Material{}.kd);
}

TEST(SceneFile, MissingKeysKeepTheDefaults) {
    Scene scene = parseSceneToml("[[object]]\nmesh = \"cube\"\n", "min.toml");
    Scene defaults;
    EXPECT_EQ(scene.options.width, defaults.options.width);
    EXPECT_EQ(scene.options.shading, defaults.options.shading);
    EXPECT_TRUE(sameBits(scene.ambient, defaults.ambient));
    EXPECT_FALSE(scene.camera.has_value());
    EXPECT_TRUE(scene.lights.empty());  // the renderer adds its default light
    EXPECT_TRUE(scene.output.empty());
    EXPECT_TRUE(sameBits(scene.objects[0].worldFromObject, Mat4::identity()));
}

TEST(SceneFile, ColoursMayBeSingleGreyNumbers) {
    Scene scene = parseSceneToml(R"(ambient = 0.25
[output]
background = 1
[[light]]
position = [0, 0, 5]
diffuse = 0.5
[[object]]
mesh = "cube"
material = { color = 0.8, specular_color = 0, emission = 0.125 }
)",
                                 "grey.toml");
    EXPECT_TRUE(sameBits(scene.ambient, Vec3(0.25f)));
    EXPECT_TRUE(sameBits(scene.options.background, Vec3(1.0f)));
    EXPECT_TRUE(sameBits(scene.lights[0].diffuse, Vec3(0.5f)));
    EXPECT_TRUE(sameBits(scene.objects[0].material.color, Vec3(0.8f)));
    EXPECT_TRUE(sameBits(scene.objects[0].material.specularColor, Vec3(0.0f)));
    EXPECT_TRUE(sameBits(scene.objects[0].material.emission, Vec3(0.125f)));
}

TEST(SceneFile, WidthAndHeightMayReplaceSize) {
    Scene scene = parseSceneToml("[output]\nwidth = 64\nheight = 32\n[[object]]\nmesh = \"cube\"\n",
                                 "s.toml");
    EXPECT_EQ(scene.options.width, 64);
    EXPECT_EQ(scene.options.height, 32);
}

TEST(SceneFile, UnknownKeyNamesFileLineColumnAndTheNearestKey) {
    std::string text =
        "[[object]]\n"
        "mesh = \"cube\"\n"
        "[object.material]\n"
        "kd = 0.5\n"
        "shinyness = 12\n";
    Failure failure = parseFailure(text);
    EXPECT_EQ(failure.kind, ErrorKind::Input);
    EXPECT_EQ(failure.message,
              "scene.toml:5:1: unknown key 'shinyness' in [object.material] (did you mean "
              "'shininess'?)");
}

TEST(SceneFile, UnknownKeyFarFromAnyNameHasNoSuggestion) {
    Failure failure = parseFailure("[render]\nwobble = 1\n");
    EXPECT_EQ(failure.message, "scene.toml:2:1: unknown key 'wobble' in [render]");
}

TEST(SceneFile, UnknownTableIsSpelledAsItsHeader) {
    EXPECT_EQ(parseFailure("[outptu]\nssaa = 2\n").message,
              "scene.toml:1:2: unknown table [outptu] (did you mean [output]?)");
    EXPECT_EQ(parseFailure("[[lights]]\nposition = [0, 0, 1]\n").message,
              "scene.toml:1:3: unknown table [[lights]] (did you mean [[light]]?)");
}

TEST(SceneFile, ASingleLightTableInsteadOfAnArrayIsExplained) {
    Failure failure = parseFailure("[light]\nposition = [0, 0, 1]\n");
    EXPECT_EQ(failure.kind, ErrorKind::Input);
    EXPECT_NE(failure.message.find("write [[light]]"), std::string::npos) << failure.message;
}

TEST(SceneFile, WrongTypeNamesTheKeyAndBothTypes) {
    Failure failure = parseFailure("[output]\nssaa = \"two\"\n");
    EXPECT_EQ(failure.kind, ErrorKind::Input);
    EXPECT_EQ(failure.message,
              "scene.toml:2:8: 'ssaa' in [output] must be a whole number, got a string");

    EXPECT_EQ(parseFailure("[render]\ntwo_sided = 1\n").message,
              "scene.toml:2:13: 'two_sided' in [render] must be true or false, got an integer");
    EXPECT_EQ(parseFailure("[camera]\neye = [0, 0]\n").message,
              "scene.toml:2:7: 'eye' in [camera] must be an array of 3 numbers [x, y, z], got 2 "
              "values");
    EXPECT_EQ(parseFailure("[render]\nshading = \"phogn\"\n").message,
              "scene.toml:2:11: 'shading' in [render] must be flat, gouraud or phong, got "
              "'phogn' (did you mean 'phong'?)");
}

TEST(SceneFile, OutOfRangeValuesAreRefusedNamingTheKey) {
    struct Case {
        const char* text;
        const char* expected;  // a piece of the message
    };
    const Case cases[] = {
        {"[[object]]\nmesh = \"cube\"\nmaterial.kd = -0.1\n",
         "'kd' in [object.material] must be at least 0, got -0.1"},
        {"[[object]]\nmesh = \"cube\"\nmaterial.shininess = -1\n",
         "'shininess' in [object.material] must be at least 0, got -1"},
        {"[[object]]\nmesh = \"cube\"\nmaterial.color = [1, -1, 1]\n",
         "'color' in [object.material] must not have a negative component"},
        {"[output]\nsize = [0, 10]\n", "'size' in [output] must be from 1 to 16384, got 0"},
        {"[output]\nwidth = 16385\n", "'width' in [output] must be from 1 to 16384, got 16385"},
        {"[output]\nssaa = 17\n", "'ssaa' in [output] must be from 1 to 16, got 17"},
        {"[render]\ncrease = 180.5\n", "'crease' in [render] must be from 0 to 180, got 180.5"},
        {"[render]\nthreads = -1\n", "'threads' in [render] must be from 0 to 1024, got -1"},
        {"[camera]\nfov = 180\n",
         "'fov' in [camera] must be greater than 0 and less than 180, got 180"},
        {"[[light]]\ntype = \"spot\"\nposition = [0, 1, 0]\ndirection = [0, -1, 0]\n"
         "cutoff = 91\n",
         "'cutoff' in [[light]] must be from 0 to 90, got 91"},
        {"[[light]]\nposition = [0, 1, 0]\nattenuation = [0, 0, 0]\n",
         "'attenuation' in [[light]] must have no negative coefficient and not all zero"},
        {"[[light]]\nposition = [0, 1, 0]\nattenuation = [1, -0.5, 0]\n",
         "'attenuation' in [[light]] must have no negative coefficient"},
        {"[[light]]\nposition = [0, 1, 0]\ndiffuse = -1\n",
         "'diffuse' in [[light]] must not have a negative component"},
        {"[camera]\nfov = inf\n", "'fov' in [camera] must be a finite number"},
        {"[camera]\neye = [0, 0, 1]\nnear = -1\n", "'near' in [camera] must be at least 0, got -1"},
        {"[camera]\neye = [0, 0, 1]\nnear = 2\nfar = 1\n",
         "[camera]: far must be greater than near"},
        {"[camera]\neye = [0, 0, 0]\n", "[camera]: eye and target are the same point"},
    };
    for (const Case& c : cases) {
        std::string text = c.text;
        if (text.find("[[object]]") == std::string::npos) text += "\n[[object]]\nmesh = \"cube\"\n";
        Failure failure = parseFailure(text);
        EXPECT_EQ(failure.kind, ErrorKind::Input) << c.text;
        EXPECT_NE(failure.message.find(c.expected), std::string::npos)
            << "message: " << failure.message << "\nexpected: " << c.expected;
        EXPECT_EQ(failure.message.rfind("scene.toml:", 0), 0u) << failure.message;
    }
}

TEST(SceneFile, ImageOverTheSampleLimitIsALimitError) {
    Failure failure = parseFailure(
        "[output]\nsize = [16384, 16384]\nssaa = 16\n"
        "[[object]]\nmesh = \"cube\"\n");
    EXPECT_EQ(failure.kind, ErrorKind::Limit);
    EXPECT_EQ(failure.message.rfind("scene.toml:1:1: 16384x16384 pixels with ssaa 16", 0), 0u)
        << failure.message;
    EXPECT_NE(failure.message.find(std::to_string(kMaxImageSamples)), std::string::npos);
}

TEST(SceneFile, SyntaxErrorReportsLineAndColumn) {
    Failure failure = parseFailure("[output]\nssaa = 2\nsize = [1, 2\n");
    EXPECT_EQ(failure.kind, ErrorKind::Input);
    EXPECT_EQ(failure.message.rfind("scene.toml:3:", 0), 0u) << failure.message;

    failure = parseFailure("ambient = = 1\n");
    EXPECT_EQ(failure.message.rfind("scene.toml:1:11: ", 0), 0u) << failure.message;
}

TEST(SceneFile, AUtf8ByteOrderMarkIsSkipped) {
    Scene scene = parseSceneToml(
        "\xEF\xBB\xBF"
        "ambient = 0.5\n[[object]]\nmesh = \"cube\"\n",
        "bom.toml");
    EXPECT_EQ(scene.ambient, Vec3(0.5f, 0.5f, 0.5f));
    // Line and column numbers count from the first character after the mark.
    Failure failure = parseFailure(
        "\xEF\xBB\xBF"
        "ambient = = 1\n");
    EXPECT_EQ(failure.message.rfind("scene.toml:1:11: ", 0), 0u) << failure.message;
}

TEST(SceneFile, Utf16TextIsNamedAsSuch) {
    std::string ascii = "ambient = 0.5\n[[object]]\nmesh = \"cube\"\n";
    std::string little = "\xFF\xFE", big;
    for (char c : ascii) {
        little += c;
        little += '\0';
        big += '\0';
        big += c;
    }
    for (const std::string& text : {little, big}) {
        Failure failure = parseFailure(text, "wide.toml");
        EXPECT_EQ(failure.kind, ErrorKind::Input);
        EXPECT_EQ(failure.message, "wide.toml: UTF-16 text; save it as UTF-8 or ASCII");
    }
}

TEST(SceneFile, SceneWithoutObjectsIsAnError) {
    Failure failure = parseFailure("ambient = 1\n", "empty.toml");
    EXPECT_EQ(failure.kind, ErrorKind::Input);
    EXPECT_EQ(failure.message, "empty.toml: no [[object]] in the scene");
}

TEST(SceneFile, ObjectWithoutMeshIsAnError) {
    Failure failure = parseFailure("[[object]]\ntranslate = [0, 1, 0]\n");
    EXPECT_EQ(failure.message.rfind("scene.toml:1:1: [[object]] needs 'mesh'", 0), 0u)
        << failure.message;
}

TEST(SceneFile, FovAloneKeepsTheAutomaticFraming) {
    Scene scene = parseSceneToml("[camera]\nfov = 60\n[[object]]\nmesh = \"cube\"\n", "c.toml");
    EXPECT_FALSE(scene.camera.has_value());
    EXPECT_EQ(scene.fovYDeg, 60.0f);
}

TEST(SceneFile, EyeAloneGivesAnExplicitCameraWithDefaultsForTheRest) {
    Scene scene =
        parseSceneToml("[camera]\neye = [0, 1, 5]\n[[object]]\nmesh = \"cube\"\n", "c.toml");
    ASSERT_TRUE(scene.camera.has_value());
    Camera defaults;
    EXPECT_TRUE(sameBits(scene.camera->eye, {0, 1, 5}));
    EXPECT_TRUE(sameBits(scene.camera->target, defaults.target));
    EXPECT_TRUE(sameBits(scene.camera->up, defaults.up));
    EXPECT_EQ(scene.camera->fovYDeg, defaults.fovYDeg);
    EXPECT_EQ(scene.camera->nearPlane, defaults.nearPlane);
    EXPECT_EQ(scene.camera->farPlane, defaults.farPlane);
}

TEST(SceneFile, ClipPlanesWithoutEyeOrTargetAreRefused) {
    Failure failure = parseFailure("[camera]\nnear = 0.5\n[[object]]\nmesh = \"cube\"\n");
    EXPECT_EQ(failure.message,
              "scene.toml:2:8: 'near' in [camera] needs 'eye' or 'target' (without them the "
              "camera is framed on the objects)");
}

TEST(SceneFile, LightKeyWithoutEffectOnItsKindIsRefused) {
    Failure failure = parseFailure("[[light]]\nposition = [0, 1, 0]\ndirection = [0, -1, 0]\n");
    EXPECT_EQ(failure.message,
              "scene.toml:3:13: 'direction' in [[light]] applies only to directional and spot "
              "lights, and this is a point light");
    failure = parseFailure(
        "[[light]]\ntype = \"directional\"\ndirection = [0, -1, 0]\n"
        "cutoff = 10\n");
    EXPECT_NE(failure.message.find("'cutoff' in [[light]] applies only to spot lights"),
              std::string::npos)
        << failure.message;
}

TEST(SceneFile, LightWithoutItsPositionOrDirectionIsRefused) {
    EXPECT_EQ(parseFailure("[[light]]\ndiffuse = 1\n").message,
              "scene.toml:1:1: [[light]] of type point needs 'position'");
    EXPECT_EQ(parseFailure("[[light]]\ntype = \"spot\"\nposition = [0, 1, 0]\n").message,
              "scene.toml:1:1: [[light]] of type spot needs 'direction'");
}

TEST(SceneFile, RotationFormsComposeInTheDocumentedOrder) {
    // Listed rotations apply first to last: +x -> (90 about z) +y -> (90 about x) +z.
    Scene scene = parseSceneToml(R"(
[[object]]
mesh = "cube"
rotate = [[0, 0, 1, 90], [1, 0, 0, 90]]
[[object]]
mesh = "cube"
rotate = [0, 0, 1, 90]
[[object]]
mesh = "cube"
rotate = [90, 0, 90]
[[object]]
mesh = "cube"
translate = [10, 0, 0]
rotate = [0, 0, 90]
scale = [2, 1, 1]
)",
                                 "r.toml");
    expectNear(transformPoint(scene.objects[0].worldFromObject, {1, 0, 0}), {0, 0, 1});
    expectNear(transformPoint(scene.objects[1].worldFromObject, {1, 0, 0}), {0, 1, 0});
    // Euler angles: about x first (+y -> +z), then z (+z stays).
    expectNear(transformPoint(scene.objects[2].worldFromObject, {0, 1, 0}), {0, 0, 1});
    // Scale, then rotate, then translate: (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0).
    expectNear(transformPoint(scene.objects[3].worldFromObject, {1, 0, 0}), {10, 2, 0});
}

TEST(SceneFile, MatrixIsReadByRowsAndExcludesTheOtherTransforms) {
    Scene scene = parseSceneToml(R"(
[[object]]
mesh = "cube"
matrix = [[1, 0, 0, 4], [0, 2, 0, 5], [0, 0, 3, 6], [0, 0, 0, 1]]
)",
                                 "m.toml");
    expectNear(transformPoint(scene.objects[0].worldFromObject, {1, 1, 1}), {5, 7, 9});

    Failure failure = parseFailure(
        "[[object]]\nmesh = \"cube\"\ntranslate = [1, 0, 0]\n"
        "matrix = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n");
    EXPECT_NE(failure.message.find("'matrix' in [[object]] replaces translate"), std::string::npos)
        << failure.message;
    failure = parseFailure(
        "[[object]]\nmesh = \"cube\"\n"
        "matrix = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]\n");
    EXPECT_NE(failure.message.find("the last row must be [0, 0, 0, 1]"), std::string::npos)
        << failure.message;
}

// A scene whose floats have no short decimal form, to test that every bit survives.
Scene awkwardScene() {
    Scene scene = demoScene();
    scene.ambient = {1.0f / 3.0f, 0.1f, 1e-7f};
    scene.output = "renders/out \"quoted\" \\ name.png";
    scene.options.width = 1234;
    scene.options.height = 567;
    scene.options.ssaa = 3;
    scene.options.srgb = true;
    scene.options.shading = ShadingMode::Flat;
    scene.options.interpolation = Interpolation::Screen;
    scene.options.normals = NormalMethod::Area;
    scene.options.creaseDeg = 33.333333f;
    scene.options.specular = SpecularModel::Blinn;
    scene.options.twoSided = false;
    scene.options.cull = CullMode::Front;
    scene.options.background = {0.7f, 0.7f, 0.7f};
    scene.options.terms = {true, false, true, false};
    scene.options.threads = 7;
    scene.camera->eye = {3.14159265f, -2.7182818f, 12345.678f};
    scene.camera->fovYDeg = 37.5f;
    scene.fovYDeg = 37.5f;
    Light spot;
    spot.kind = LightKind::Spot;
    spot.position = {0.1f, 0.2f, 0.3f};
    spot.direction = {0.0f, -1.0f, -0.1f};
    spot.spotCutoffDeg = 12.345f;
    spot.spotExponent = 3.5f;
    scene.lights.push_back(spot);
    Light sun;
    sun.kind = LightKind::Directional;
    sun.direction = {-0.0f, -1.0f, 1e-30f};
    sun.diffuse = {2.0f, 1.5f, 1.0f};
    scene.lights.push_back(sun);
    scene.objects[0].material.shininess = 1e6f;
    scene.objects[0].material.ka = 0.3f;
    return scene;
}

void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_TRUE(sameBits(a.ambient, b.ambient));
    EXPECT_EQ(a.output, b.output);
    EXPECT_EQ(a.options.width, b.options.width);
    EXPECT_EQ(a.options.height, b.options.height);
    EXPECT_EQ(a.options.ssaa, b.options.ssaa);
    EXPECT_EQ(a.options.srgb, b.options.srgb);
    EXPECT_EQ(a.options.shading, b.options.shading);
    EXPECT_EQ(a.options.interpolation, b.options.interpolation);
    EXPECT_EQ(a.options.normals, b.options.normals);
    EXPECT_TRUE(sameBits(a.options.creaseDeg, b.options.creaseDeg));
    EXPECT_EQ(a.options.specular, b.options.specular);
    EXPECT_EQ(a.options.twoSided, b.options.twoSided);
    EXPECT_EQ(a.options.cull, b.options.cull);
    EXPECT_TRUE(sameBits(a.options.background, b.options.background));
    EXPECT_EQ(a.options.terms.ambient, b.options.terms.ambient);
    EXPECT_EQ(a.options.terms.diffuse, b.options.terms.diffuse);
    EXPECT_EQ(a.options.terms.specular, b.options.terms.specular);
    EXPECT_EQ(a.options.terms.emission, b.options.terms.emission);
    EXPECT_EQ(a.options.threads, b.options.threads);
    EXPECT_TRUE(sameBits(a.fovYDeg, b.fovYDeg));
    ASSERT_EQ(a.camera.has_value(), b.camera.has_value());
    if (a.camera) {
        EXPECT_TRUE(sameBits(a.camera->eye, b.camera->eye));
        EXPECT_TRUE(sameBits(a.camera->target, b.camera->target));
        EXPECT_TRUE(sameBits(a.camera->up, b.camera->up));
        EXPECT_TRUE(sameBits(a.camera->fovYDeg, b.camera->fovYDeg));
        EXPECT_TRUE(sameBits(a.camera->nearPlane, b.camera->nearPlane));
        EXPECT_TRUE(sameBits(a.camera->farPlane, b.camera->farPlane));
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        const Light &la = a.lights[i], &lb = b.lights[i];
        EXPECT_EQ(la.kind, lb.kind) << "light " << i;
        EXPECT_TRUE(sameBits(la.diffuse, lb.diffuse)) << "light " << i;
        EXPECT_TRUE(sameBits(la.specular, lb.specular)) << "light " << i;
        if (la.kind != LightKind::Directional) {
            EXPECT_TRUE(sameBits(la.position, lb.position)) << "light " << i;
            EXPECT_TRUE(sameBits(la.attenuation, lb.attenuation)) << "light " << i;
        }
        if (la.kind != LightKind::Point) {
            EXPECT_TRUE(sameBits(la.direction, lb.direction)) << "light " << i;
        }
        if (la.kind == LightKind::Spot) {
            EXPECT_TRUE(sameBits(la.spotCutoffDeg, lb.spotCutoffDeg)) << "light " << i;
            EXPECT_TRUE(sameBits(la.spotExponent, lb.spotExponent)) << "light " << i;
        }
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const SceneObject &oa = a.objects[i], &ob = b.objects[i];
        EXPECT_EQ(oa.mesh, ob.mesh);
        EXPECT_TRUE(sameBits(oa.worldFromObject, ob.worldFromObject)) << "object " << i;
        EXPECT_TRUE(sameBits(oa.material.ka, ob.material.ka));
        EXPECT_TRUE(sameBits(oa.material.kd, ob.material.kd));
        EXPECT_TRUE(sameBits(oa.material.ks, ob.material.ks));
        EXPECT_TRUE(sameBits(oa.material.shininess, ob.material.shininess));
        EXPECT_TRUE(sameBits(oa.material.color, ob.material.color));
        EXPECT_TRUE(sameBits(oa.material.specularColor, ob.material.specularColor));
        EXPECT_TRUE(sameBits(oa.material.emission, ob.material.emission));
    }
}

TEST(SceneFile, RoundTripThroughTomlGivesTheSameScene) {
    Scene original = awkwardScene();
    std::string text = sceneToToml(original);
    Scene reread = parseSceneToml(text, "roundtrip.toml");
    expectSameScene(original, reread);
    // Writing the reread scene gives the same text: nothing drifts on a second trip.
    EXPECT_EQ(sceneToToml(reread), text);
}

TEST(SceneFile, RoundTripKeepsAutomaticFramingAndItsFov) {
    Scene original =
        parseSceneToml("[camera]\nfov = 27.3\n[[object]]\nmesh = \"cube\"\n", "a.toml");
    Scene reread = parseSceneToml(sceneToToml(original), "b.toml");
    expectSameScene(original, reread);
}

TEST(SceneFile, RoundTripWritesTranslateAndScaleWhenThereIsNoRotation) {
    Scene scene;
    SceneObject object;
    object.mesh = "cube";
    object.worldFromObject = translation({0.1f, -7.3f, 1e-3f});
    scene.objects.push_back(object);
    object.worldFromObject = translation({1, 2, 3}) * scaling({0.3f, 0.3f, 0.3f});
    scene.objects.push_back(object);
    object.worldFromObject = scaling({1, -2, 1.0f / 3.0f});
    scene.objects.push_back(object);
    object.worldFromObject = translation({-0.0f, 0, 0}) * scaling(Vec3(2.0f));
    scene.objects.push_back(object);
    std::string text = sceneToToml(scene);
    EXPECT_NE(text.find("translate = [0.1, -7.3, 0.001]\n[object"), std::string::npos) << text;
    EXPECT_NE(text.find("translate = [1, 2, 3]\nscale = 0.3\n"), std::string::npos) << text;
    EXPECT_NE(text.find("mesh = \"cube\"\nscale = [1, -2, 0.33333334]\n"), std::string::npos)
        << text;
    expectSameScene(scene, parseSceneToml(text, "t.toml"));
}

TEST(SceneFile, RelativeMeshPathIsResolvedAgainstTheFileFolder) {
    Scene scene = parseSceneToml(R"(
[[object]]
mesh = "bunny.obj"
[[object]]
mesh = "../meshes/teapot.ply"
[[object]]
mesh = "/abs/dragon.stl"
[[object]]
mesh = "sphere:16:32"
)",
                                 "scenes/demo.toml");
    EXPECT_EQ(scene.objects[0].mesh, "scenes/bunny.obj");
    EXPECT_EQ(scene.objects[1].mesh, "meshes/teapot.ply");
    EXPECT_EQ(scene.objects[2].mesh, "/abs/dragon.stl");
    EXPECT_EQ(scene.objects[3].mesh, "sphere:16:32");

    // A file given without a folder leaves paths as written.
    Scene here = parseSceneToml("[[object]]\nmesh = \"bunny.obj\"\n", "demo.toml");
    EXPECT_EQ(here.objects[0].mesh, "bunny.obj");
}

// Issue 20: the output path was taken relative to the working directory, so a scene rendered
// from elsewhere wrote its image there instead of beside the scene.
TEST(SceneFile, OutputPathIsResolvedAgainstTheFileFolder) {
    auto outputOf = [](const std::string& file, const std::string& scenePath) {
        return parseSceneToml("[output]\nfile = \"" + file + "\"\n[[object]]\nmesh = \"cube\"\n",
                              scenePath)
            .output;
    };
    EXPECT_EQ(outputOf("out.png", "scenes/demo.toml"), "scenes/out.png");
    EXPECT_EQ(outputOf("../images/out.png", "scenes/demo.toml"), "images/out.png");
    EXPECT_EQ(outputOf("/abs/out.png", "scenes/demo.toml"), "/abs/out.png");
    EXPECT_EQ(outputOf("-", "scenes/demo.toml"), "-");  // standard output, as with -o
    EXPECT_EQ(outputOf("out.png", "demo.toml"), "out.png");

    // The data images too (every path row of the table).
    Scene data = parseSceneToml(
        "[output]\ndepth = \"d.npy\"\nnormal = \"/abs/n.png\"\n"
        "object_id = \"../ids.png\"\n[[object]]\nmesh = \"cube\"\n",
        "scenes/demo.toml");
    EXPECT_EQ(data.depthOutput, "scenes/d.npy");
    EXPECT_EQ(data.normalOutput, "/abs/n.png");
    EXPECT_EQ(data.objectIdOutput, "ids.png");
}

TEST(SceneFile, ObjectsRememberTheLineThatNamedTheirMesh) {
    Scene scene = parseSceneToml("[[object]]\nmesh = \"a.obj\"\n\n[[object]]\n  mesh = \"cube\"\n",
                                 "scenes/demo.toml");
    EXPECT_EQ(scene.objects[0].meshSource, "scenes/demo.toml:2:8");
    EXPECT_EQ(scene.objects[1].meshSource, "scenes/demo.toml:5:10");
}

// Found merging issue 20: the writer wrote every material key, so a scene saved by the viewer
// and read back marked them all as given, and they replaced a mesh file's own materials and
// colours: `render --scene view.toml` of a coloured OBJ was no longer the viewer's image.
TEST(SceneFile, RoundTripKeepsWhichMaterialKeysWereGiven) {
    Scene scene;
    scene.objects.push_back(SceneObject("house.obj"));
    Scene read = parseSceneToml(sceneToToml(scene), "t.toml");
    EXPECT_EQ(read.objects[0].material.given, 0);

    const Parameter* kd = findParameter("material", "kd");
    const Parameter* color = findParameter("material", "color");
    ASSERT_TRUE(kd && color);
    setParam(*kd, scene.objects[0].material, ParamValue(0.7f));  // the default, but given
    setParam(*color, scene.objects[0].material, ParamValue(Vec3{1, 0.5f, 0.25f}));
    read = parseSceneToml(sceneToToml(scene), "t.toml");
    EXPECT_EQ(read.objects[0].material.given, Material::kGivenKd | Material::kGivenColor);
    EXPECT_EQ(read.objects[0].material.color, (Vec3{1, 0.5f, 0.25f}));
}

class SceneFileOnDisk : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("shadelab_scene_file_test_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder_ / "scenes");
        fs::create_directories(folder_ / "meshes");
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path folder_;
};

TEST_F(SceneFileOnDisk, LoadSceneFileReadsAndResolvesAgainstTheFile) {
    std::string path = (folder_ / "scenes" / "a.toml").string();
    std::ofstream(path) << "[[object]]\nmesh = \"../meshes/b.obj\"\n";
    Scene scene = loadSceneFile(path);
    EXPECT_EQ(fs::path(scene.objects[0].mesh), (folder_ / "meshes" / "b.obj").lexically_normal());
}

TEST_F(SceneFileOnDisk, MissingFileIsAnInputError) {
    std::string path = (folder_ / "missing.toml").string();
    try {
        loadSceneFile(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()),
                  path + ": cannot read the scene file: No such file or directory");
    }
}

TEST_F(SceneFileOnDisk, SaveSceneFileRewritesMeshPathsForItsFolder) {
    Scene scene;
    SceneObject object;
    object.mesh = (folder_ / "meshes" / "b.obj").string();  // absolute: kept
    scene.objects.push_back(object);
    object.mesh = "sphere:8:16";
    scene.objects.push_back(object);
    // A path relative to the working directory: rewritten so it still finds the same file.
    object.mesh = fs::relative(folder_ / "meshes" / "c.obj").string();
    scene.objects.push_back(object);
    std::string path = (folder_ / "scenes" / "saved.toml").string();
    saveSceneFile(scene, path);
    Scene loaded = loadSceneFile(path);
    EXPECT_EQ(loaded.objects[0].mesh, scene.objects[0].mesh);
    EXPECT_EQ(loaded.objects[1].mesh, "sphere:8:16");
    EXPECT_EQ(fs::weakly_canonical(loaded.objects[2].mesh),
              fs::weakly_canonical(folder_ / "meshes" / "c.obj"));
}

TEST_F(SceneFileOnDisk, SaveSceneFileRewritesTheOutputPathForItsFolder) {
    Scene scene;
    SceneObject object;
    object.mesh = "cube";
    scene.objects.push_back(object);
    scene.output = fs::relative(folder_ / "images" / "out.png").string();
    std::string path = (folder_ / "scenes" / "saved.toml").string();
    saveSceneFile(scene, path);
    EXPECT_EQ(fs::weakly_canonical(loadSceneFile(path).output),
              fs::weakly_canonical(folder_ / "images" / "out.png"));

    scene.depthOutput = fs::relative(folder_ / "images" / "depth.npy").string();
    saveSceneFile(scene, path);
    EXPECT_EQ(fs::weakly_canonical(loadSceneFile(path).depthOutput),
              fs::weakly_canonical(folder_ / "images" / "depth.npy"));

    scene.output = "-";
    saveSceneFile(scene, path);
    EXPECT_EQ(loadSceneFile(path).output, "-");
}

TEST_F(SceneFileOnDisk, AMeshThatCannotBeReadNamesTheSceneLineAndTheMesh) {
    std::string path = (folder_ / "scenes" / "a.toml").string();
    std::ofstream(path)
        << "[[object]]\nmesh = \"cube\"\n[[object]]\nmesh = \"../meshes/gone.obj\"\n";
    Scene scene = loadSceneFile(path);
    try {
        loadSceneMeshes(scene);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        std::string mesh = (folder_ / "meshes" / "gone.obj").lexically_normal().string();
        EXPECT_EQ(std::string(e.what()),
                  path + ":4:8: mesh: " + mesh + ": cannot open: No such file or directory");
    }
}

// Found by reading the code: the size limit was checked with the file's size, which a device
// or a pipe does not have, so `--scene /dev/zero` read until memory ran out.
TEST_F(SceneFileOnDisk, AnEndlessDeviceIsRefusedAtTheSizeLimit) {
    try {
        loadSceneFile("/dev/zero");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Limit);
        EXPECT_EQ(std::string(e.what()), "/dev/zero: the scene file is over the limit of " +
                                             std::to_string(kMaxSceneFileBytes) + " bytes");
    }
}

// Found by fuzz_scene: toml++ 3.3 reaches __builtin_unreachable (undefined behaviour) when it
// tests some non-ASCII characters for whitespace, which it does outside strings and comments.
// Those are refused first, with their position.
TEST(SceneFile, NonAsciiOutsideStringsIsRefusedWithItsPosition) {
    EXPECT_EQ(parseFailure("[camera]\nfov = 45\xc2\xb0\n").message,
              "scene.toml:2:9: the character U+00B0 is not allowed here: outside strings and "
              "comments a TOML file is ASCII");
    EXPECT_EQ(parseFailure("a = 1 \xff\n").message,
              "scene.toml:1:7: the byte 0xFF is not allowed here: outside strings and comments a "
              "TOML file is ASCII");
    EXPECT_EQ(parseFailure("s = \"\"\"\\\n  \xc2\xa7\"\"\"\n").message,
              "scene.toml:2:3: the character U+00A7 after a backslash in a string is not "
              "supported (and no escape)");
    // Found by fuzz_scene: toml++ tests any escaped character of a multi-line string.
    EXPECT_EQ(parseFailure("s = \"\"\"b\\\xef\xb9\xbf\"\"\"\n").message,
              "scene.toml:1:10: the character U+FE7F after a backslash in a string is not "
              "supported (and no escape)");
    EXPECT_EQ(parseFailure("s = \"\"\"b\\  \xef\xb9\xbf\"\"\"\n")
                  .message.rfind("scene.toml:1:12: the character U+FE7F after a backslash", 0),
              0u);
    // Found by fuzz_scene: a quote inside a bare value does not start a string for toml++.
    EXPECT_EQ(parseFailure("a = 44'44\xcd\xa4'\n").message,
              "scene.toml:1:10: the character U+0364 is not allowed here: outside strings and "
              "comments a TOML file is ASCII");
    // And in an array, where '=' ends no bare token (found by fuzz_scene, as was the next).
    EXPECT_EQ(parseFailure("a = [0a=\"\xcd\xa4\"]\n")
                  .message.rfind("scene.toml:1:10: the character U+0364 is not allowed here", 0),
              0u);
    // Every character of the ranges that reach the undefined path, where a value ends.
    for (char32_t c = 0xA1; c <= 0xFFFF; ++c) {
        if (c >= 0xD800 && c <= 0xDFFF) continue;
        std::string utf8;
        if (c < 0x800) {
            utf8 = {static_cast<char>(0xC0 | (c >> 6)), static_cast<char>(0x80 | (c & 0x3F))};
        } else {
            utf8 = {static_cast<char>(0xE0 | (c >> 12)),
                    static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
                    static_cast<char>(0x80 | (c & 0x3F))};
        }
        Failure failure = parseFailure("[output]\nssaa = 2" + utf8 + "\n");
        ASSERT_EQ(failure.message.rfind("scene.toml:2:9: the character U+", 0), 0u)
            << failure.message;
    }
}

TEST(SceneFile, NonAsciiInStringsAndCommentsIsRead) {
    Scene scene = parseSceneToml(
        "# Szene f\xc3\xbcr den Boden \xe2\x80\x94 \xc2\xb0\n"
        "[output]\nfile = \"b\xc3\xb6"
        "den.png\" # \xc3\xa9\n"
        "[[object]]\nmesh = '\xd0\x9b.obj'\n"
        "[[object]]\nmesh = \"\"\"\\\n   cube\"\"\"\n"
        "[[object]]\nmesh = '''\xc2\xa7'''\n"
        "[[object]]\nmesh=\"\xc3\xa9.obj\"\nmaterial = {color = [1, 0, 0], ka = 0.5}\n",
        "scene.toml");
    EXPECT_EQ(scene.output,
              "b\xc3\xb6"
              "den.png");
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[3].mesh, "\xc3\xa9.obj");
    EXPECT_EQ(scene.objects[3].material.ka, 0.5f);
    EXPECT_EQ(scene.objects[0].mesh, "\xd0\x9b.obj");
    EXPECT_EQ(scene.objects[1].mesh, "cube");
    EXPECT_EQ(scene.objects[2].mesh, "\xc2\xa7");
}

// Found by reading the code: keys and strings from the file went into messages as they were,
// so a quoted key holding a line break made a two-line error, and a key of 100 KB a line of
// 100 KB (and one of megabytes took seconds to compare with the known keys).
TEST(SceneFile, KeysAndStringsInMessagesAreOneShortLine) {
    EXPECT_EQ(parseFailure("\"a\\nb\" = 1\n").message, "scene.toml:1:1: unknown key 'a\\x0ab'");
    EXPECT_EQ(parseFailure("[render]\nshading = \"fl\\tat\"\n").message.find('\t'),
              std::string::npos);
    // Found by fuzz_scene: toml++ quotes the character it stopped at as it is.
    EXPECT_EQ(parseFailure("a = n\n").message.find('\n'), std::string::npos);
    std::string key(4 << 20, 'k');
    Failure failure = parseFailure("[render]\n" + key + " = 1\n");
    EXPECT_EQ(failure.message,
              "scene.toml:2:1: unknown key '" + std::string(40, 'k') + "...' in [render]");
}

}  // namespace
}  // namespace shadelab
