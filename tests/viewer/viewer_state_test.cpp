// The viewer's state without a display: the scene it renders is the scene it saves (state to
// TOML to state, and the same bytes from `render`), opening files, pointer and keys.
#include "shadelab/viewer/viewer_state.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/scene_file.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class ViewerStateTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadelab_viewer_state_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string file(const std::string& name) const { return (dir_ / name).string(); }

    // A sphere, a non-default material and options, two lights: what a user might have set up.
    static ViewerState sphereState() {
        Scene scene;
        SceneObject object;
        object.mesh = "sphere:12:24";
        object.material.ks = 0.8f;
        object.material.shininess = 60;
        object.material.color = {0.9f, 0.4f, 0.2f};
        scene.objects = {object};
        scene.options.width = 160;
        scene.options.height = 120;
        scene.options.shading = ShadingMode::Gouraud;
        scene.options.background = {0.1f, 0.2f, 0.3f};
        Light a, b;
        a.position = {2, 3, 4};
        b.kind = LightKind::Directional;
        b.direction = {-1, -0.5f, -0.2f};
        b.diffuse = {0.2f, 0.3f, 0.6f};
        scene.lights = {a, b};
        ViewerState state(scene, loadSceneMeshes(scene));
        state.orbit.orbit(37, -12);
        state.orbit.zoom(1.5f);
        return state;
    }

    fs::path dir_;
};

bool sameBytes(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

TEST(ViewerWindowSize, AnImageTooLargeForTheScreenIsScaledDownKeepingItsAspect) {
    ImageSize fits = imageSizeWithinBounds(800, 600, 380, 1600, 900);
    EXPECT_EQ(fits.width, 800);
    EXPECT_EQ(fits.height, 600);
    // 1920 + 380 is wider than 1600: the image gets the 1220 pixels beside the panel.
    ImageSize wide = imageSizeWithinBounds(1920, 1080, 380, 1600, 900);
    EXPECT_EQ(wide.width, 1220);
    EXPECT_EQ(wide.height, 686);
    ImageSize tall = imageSizeWithinBounds(1000, 2000, 380, 1600, 900);
    EXPECT_EQ(tall.width, 450);
    EXPECT_EQ(tall.height, 900);
    ImageSize tiny = imageSizeWithinBounds(1000, 1000, 380, 300, 200);
    EXPECT_EQ(tiny.width, 1);
    EXPECT_EQ(tiny.height, 1);
}

TEST_F(ViewerStateTest, StateToTomlToStateGivesTheSameScene) {
    ViewerState state = sphereState();
    std::string text = sceneToToml(state.toScene());
    Scene reread = parseSceneToml(text, "view.toml");
    ViewerState again(reread, loadSceneMeshes(reread));
    // The scene text is exact (every float written to read back the same), so equal text is
    // an equal scene, camera included.
    EXPECT_EQ(sceneToToml(again.toScene()), text);
    ASSERT_TRUE(reread.camera);
    EXPECT_EQ(reread.camera->eye, state.camera().eye);
    EXPECT_EQ(reread.camera->nearPlane, state.camera().nearPlane);
}

TEST_F(ViewerStateTest, SavedSceneRendersTheSameBytesAsTheViewer) {
    ViewerState state = sphereState();
    Renderer renderer;
    Image shown = state.render(renderer);
    state.saveScene(file("saved.toml"));
    Scene loaded = loadSceneFile(file("saved.toml"));
    Image rendered = render(loaded, loadSceneMeshes(loaded));
    EXPECT_EQ(rendered.width, 160);
    EXPECT_EQ(rendered.height, 120);
    EXPECT_TRUE(sameBytes(shown, rendered));
}

TEST_F(ViewerStateTest, SavedSceneFindsAMeshFileFromAnotherFolder) {
    std::ofstream(file("tri.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    ViewerState state;
    ASSERT_TRUE(state.open(file("tri.obj"))) << state.status;
    fs::create_directories(dir_ / "out");
    state.saveScene(file("out/s.toml"));
    Scene loaded = loadSceneFile(file("out/s.toml"));
    Renderer renderer;
    EXPECT_TRUE(sameBytes(state.render(renderer), render(loaded, loadSceneMeshes(loaded))));
}

TEST_F(ViewerStateTest, SceneWithoutLightsLooksAsRenderShowsIt) {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere:12:24";
    scene.options.width = 120;
    scene.options.height = 90;
    std::vector<TriangleMesh> meshes = loadSceneMeshes(scene);
    ViewerState state(scene, meshes);
    ASSERT_EQ(state.scene.lights.size(), 1u);  // the default light, made explicit
    Renderer renderer;
    EXPECT_TRUE(sameBytes(state.render(renderer), render(scene, meshes)));
}

TEST_F(ViewerStateTest, HalfResolutionHasHalfTheSidesAndTheSameCamera) {
    ViewerState state = sphereState();
    Scene half = state.toScene(2);
    EXPECT_EQ(half.options.width, 80);
    EXPECT_EQ(half.options.height, 60);
    EXPECT_EQ(half.camera->eye, state.camera().eye);
    Renderer renderer;
    Image image = state.render(renderer, 2);
    EXPECT_EQ(image.width, 80);
}

TEST_F(ViewerStateTest, AMeshThatFailsToLoadKeepsThePreviousScene) {
    ViewerState state = sphereState();
    std::string before = sceneToToml(state.toScene());
    std::uint64_t generation = state.meshGeneration;
    std::ofstream(file("bad.obj")) << "v 0 0 0\nf 1 2 3\n";
    EXPECT_FALSE(state.open(file("bad.obj")));
    EXPECT_TRUE(state.statusIsError);
    EXPECT_NE(state.status.find("bad.obj"), std::string::npos) << state.status;
    EXPECT_FALSE(state.open(file("missing.ply")));
    EXPECT_EQ(sceneToToml(state.toScene()), before);
    EXPECT_EQ(state.meshGeneration, generation);
}

TEST_F(ViewerStateTest, OpeningAMeshKeepsMaterialOptionsAndLightsAroundTheNewObject) {
    ViewerState state = sphereState();
    Vec3 lightBefore = state.scene.lights[0].position;
    ASSERT_TRUE(state.open("cube")) << state.status;
    ASSERT_EQ(state.scene.objects.size(), 1u);
    EXPECT_EQ(state.scene.objects[0].mesh, "cube");
    EXPECT_FLOAT_EQ(state.scene.objects[0].material.ks, 0.8f);
    EXPECT_EQ(state.scene.options.shading, ShadingMode::Gouraud);
    ASSERT_EQ(state.scene.lights.size(), 2u);
    // The cube's bounding sphere is larger than the unit sphere's: the light moved outwards.
    EXPECT_GT(length(state.scene.lights[0].position), length(lightBefore));
    EXPECT_EQ(state.meshGeneration, 1u);
}

TEST_F(ViewerStateTest, OpeningASceneFileReplacesEverythingButTheImageSize) {
    ViewerState state = sphereState();
    std::ofstream(file("s.toml")) << "ambient = 0.5\n[render]\nshading = \"flat\"\n"
                                     "[output]\nsize = [30, 20]\n[[object]]\nmesh = \"cube\"\n";
    ASSERT_TRUE(state.open(file("s.toml"))) << state.status;
    EXPECT_EQ(state.scene.options.shading, ShadingMode::Flat);
    EXPECT_EQ(state.scene.ambient, (Vec3{0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(state.scene.lights.size(), 1u);  // the default light
    EXPECT_EQ(state.imageWidth(), 160);
    EXPECT_EQ(state.meshes.size(), 1u);
}

TEST_F(ViewerStateTest, LeftDragOnALightMarkerMovesThatLight) {
    ViewerState state = sphereState();
    float x = 0, y = 0;
    ASSERT_TRUE(state.lightMarkerPixel(1, x, y));  // the directional light, in front
    EXPECT_EQ(state.pickLight(x + 3, y - 2), 1);
    Vec3 before = state.scene.lights[1].direction;
    Camera camera = state.camera();
    state.pointerDown(PointerButton::Left, x + 3, y - 2);
    EXPECT_EQ(state.dragMode(), DragMode::Light);
    state.pointerMove(x + 23, y - 2);
    state.pointerUp();
    EXPECT_NE(state.scene.lights[1].direction, before);
    EXPECT_EQ(state.camera().eye, camera.eye);  // the camera did not move
    EXPECT_EQ(state.dragMode(), DragMode::None);
}

TEST_F(ViewerStateTest, LeftDragAwayFromMarkersOrbitsAndRightDragPans) {
    ViewerState state = sphereState();
    Camera start = state.camera();
    state.pointerDown(PointerButton::Left, 2, 2);
    EXPECT_EQ(state.dragMode(), DragMode::Orbit);
    state.pointerMove(30, 2);
    state.pointerUp();
    EXPECT_NE(state.camera().eye, start.eye);
    EXPECT_EQ(state.camera().target, start.target);
    state.pointerDown(PointerButton::Right, 2, 2);
    EXPECT_EQ(state.dragMode(), DragMode::Pan);
    state.pointerMove(30, 2);
    state.pointerUp();
    EXPECT_NE(state.camera().target, start.target);
}

TEST_F(ViewerStateTest, KeysReframeToggleOverlaysAndPickShading) {
    ViewerState state = sphereState();
    Camera moved = state.camera();
    EXPECT_TRUE(state.key('r'));
    EXPECT_NE(state.camera().eye, moved.eye);
    state.reframe();
    Camera framed = state.camera();
    state.key('r');
    EXPECT_EQ(state.camera().eye, framed.eye);
    EXPECT_TRUE(state.key('w'));
    EXPECT_TRUE(state.overlays.wireframe);
    EXPECT_TRUE(state.key('1'));
    EXPECT_EQ(state.scene.options.shading, ShadingMode::Flat);
    EXPECT_FALSE(state.key('z'));
}

TEST_F(ViewerStateTest, LightsAreAddedAndRemoved) {
    ViewerState state = sphereState();
    state.addLight(LightKind::Spot);
    ASSERT_EQ(state.scene.lights.size(), 3u);
    EXPECT_EQ(state.scene.lights[2].kind, LightKind::Spot);
    Renderer renderer;
    state.render(renderer);  // a valid light
    EXPECT_TRUE(state.removeLight(0));
    EXPECT_FALSE(state.removeLight(5));
    EXPECT_EQ(state.scene.lights.size(), 2u);
}

TEST_F(ViewerStateTest, OverlaysChangeTheShownImageButNotTheRender) {
    ViewerState state = sphereState();
    Renderer renderer;
    Image image = state.render(renderer);
    state.overlays.lightMarkers = false;
    EXPECT_TRUE(sameBytes(state.withOverlays(image), image));
    state.overlays.wireframe = true;
    EXPECT_FALSE(sameBytes(state.withOverlays(image), image));
    EXPECT_TRUE(sameBytes(state.render(renderer), image));
}

// The window re-renders exactly when the revision moves, so every change that can alter the
// image must move it.
TEST_F(ViewerStateTest, EveryChangeThatAltersTheImageMovesTheRevision) {
    ViewerState state = sphereState();
    auto moves = [&](const char* what, auto&& change) {
        std::uint64_t before = state.revision();
        change();
        EXPECT_GT(state.revision(), before) << what;
    };
    moves("setImageSize", [&] { state.setImageSize(100, 80); });
    moves("reframe", [&] { state.reframe(); });
    moves("addLight", [&] { state.addLight(LightKind::Spot); });
    moves("removeLight", [&] { state.removeLight(0); });
    moves("wheel", [&] { state.wheel(1); });
    moves("key", [&] { state.key('w'); });
    moves("pointerDown", [&] { state.pointerDown(PointerButton::Left, 1, 1); });
    moves("pointerMove", [&] { state.pointerMove(20, 10); });
    moves("pointerUp", [&] { state.pointerUp(); });
    moves("open", [&] { EXPECT_TRUE(state.open("sphere:6:12")); });
    moves("touch", [&] { state.touch(); });
    std::uint64_t before = state.revision();
    state.pointerMove(30, 30);  // no button held: nothing moves
    EXPECT_EQ(state.revision(), before);
    std::string path = file("s.toml");
    state.saveScene(path);
    moves("open a scene file", [&] { EXPECT_TRUE(state.open(path)); });
}

}  // namespace
}  // namespace shadelab
