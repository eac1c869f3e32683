// The viewer's script mode without a window: reading (every mistake with FILE:LINE) and
// running steps on a ViewerState.
#include "shadelab/viewer/viewer_script.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

std::string scriptError(const std::string& text) {
    try {
        parseScript(text, "s.txt");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    return "";
}

ViewerState sphereState() {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere:10:20";
    scene.options.width = 120;
    scene.options.height = 90;
    Light light;
    light.position = {0.3f, 0.4f, 0.9f};  // in front, between the eye and the sphere
    scene.lights = {light};
    return ViewerState(scene, loadSceneMeshes(scene));
}

void run(ViewerState& state, Renderer& renderer, const std::string& text) {
    Script script = parseScript(text, "s.txt");
    for (const ScriptStep& step : script.steps) applyScriptStep(state, renderer, step, "s.txt");
}

TEST(ViewerScript, ReadsOneStepPerLineAndSkipsCommentsAndBlankLines) {
    Script script = parseScript(
        "# a comment\n\nset shading gouraud   # trailing comment\r\n  drag light 0 by 40,10\n"
        "screenshot window out.png\nquit",
        "s.txt");
    ASSERT_EQ(script.steps.size(), 4u);
    EXPECT_EQ(script.steps[0].line, 3);
    EXPECT_EQ(script.steps[1].line, 4);
    EXPECT_EQ(script.steps[1].words,
              (std::vector<std::string>{"drag", "light", "0", "by", "40,10"}));
    EXPECT_EQ(script.steps[3].line, 6);
}

TEST(ViewerScript, MistakesNameTheFileAndLine) {
    EXPECT_EQ(scriptError("set shading gouraud\nset shading gourad\n").rfind("s.txt:2: ", 0), 0u)
        << scriptError("set shading gouraud\nset shading gourad\n");
    EXPECT_NE(scriptError("set shading gourad").find("gouraud"), std::string::npos);  // suggested
    EXPECT_NE(scriptError("\n\nscreenshoot image a.png").find("s.txt:3: unknown step"),
              std::string::npos);
    EXPECT_NE(scriptError("drag light 0 by 40").find("DX,DY"), std::string::npos);
    EXPECT_NE(scriptError("set material ks -1").find("s.txt:1:"), std::string::npos);
    EXPECT_NE(scriptError("wait frames 0").find("s.txt:1:"), std::string::npos);
    EXPECT_NE(scriptError("quit now").find("unexpected 'now'"), std::string::npos);
    EXPECT_NE(scriptError("set light 0 position 1 2").find("three numbers"), std::string::npos);
    EXPECT_NE(scriptError("key q").find("not a viewer key"), std::string::npos);
}

TEST(ViewerScript, SetStepsChangeTheState) {
    ViewerState state = sphereState();
    Renderer renderer;
    run(state, renderer,
        "set shading flat\nset material ks 0.8\nset material color 1,0.5,0.25\n"
        "set light 0 position 1 2 3\nset light 0 attenuation 1 0.1 0\nset ambient 0.3\n"
        "set terms diffuse,specular\nset background 0.2\nset size 64x48\nset two-sided off\n"
        "add light directional\nset light 1 direction 0 -1 0\ntoggle wireframe\nkey n\n");
    const Scene& s = state.scene;
    EXPECT_EQ(s.options.shading, ShadingMode::Flat);
    EXPECT_FLOAT_EQ(s.objects[0].material.ks, 0.8f);
    EXPECT_EQ(s.objects[0].material.color, (Vec3{1, 0.5f, 0.25f}));
    EXPECT_EQ(s.lights[0].position, (Vec3{1, 2, 3}));
    EXPECT_EQ(s.lights[0].attenuation, (Vec3{1, 0.1f, 0}));
    EXPECT_EQ(s.ambient, (Vec3{0.3f, 0.3f, 0.3f}));
    EXPECT_FALSE(s.options.terms.ambient);
    EXPECT_TRUE(s.options.terms.specular);
    EXPECT_EQ(state.imageWidth(), 64);
    EXPECT_FALSE(s.options.twoSided);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[1].direction, (Vec3{0, -1, 0}));
    EXPECT_TRUE(state.overlays.wireframe);
    EXPECT_TRUE(state.overlays.vertexNormals);
}

TEST(ViewerScript, ColoursTakeThreeWordsOrCommas) {
    ViewerState state = sphereState();
    Renderer renderer;
    run(state, renderer,
        "set material color 1 0.5 0.25\nset background 0.1,0.2,0.3\n"
        "set light 0 diffuse 0.5 0.25 1\nset ambient 0.2 0.3 0.4\n");
    EXPECT_EQ(state.scene.objects[0].material.color, (Vec3{1, 0.5f, 0.25f}));
    EXPECT_EQ(state.scene.options.background, (Vec3{0.1f, 0.2f, 0.3f}));
    EXPECT_EQ(state.scene.lights[0].diffuse, (Vec3{0.5f, 0.25f, 1}));
    EXPECT_EQ(state.scene.ambient, (Vec3{0.2f, 0.3f, 0.4f}));
}

TEST(ViewerScript, DragLightMovesItsMarkerByThePixels) {
    ViewerState state = sphereState();
    Renderer renderer;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_TRUE(state.lightMarkerPixel(0, x0, y0));
    run(state, renderer, "drag light 0 by 20,-8\n");
    ASSERT_TRUE(state.lightMarkerPixel(0, x1, y1));
    EXPECT_NEAR(x1 - x0, 20, 0.5f);
    EXPECT_NEAR(y1 - y0, -8, 0.5f);
    EXPECT_EQ(state.dragMode(), DragMode::None);
}

TEST(ViewerScript, OrbitPanAndZoomMoveTheCamera) {
    ViewerState state = sphereState();
    Renderer renderer;
    Camera start = state.camera();
    run(state, renderer, "orbit by 30,0\n");
    EXPECT_NE(state.camera().eye, start.eye);
    EXPECT_EQ(state.camera().target, start.target);
    run(state, renderer, "pan by 10,10\nzoom by 2\n");
    EXPECT_NE(state.camera().target, start.target);
    run(state, renderer, "key r\n");
    EXPECT_EQ(state.camera().eye, start.eye);  // sphereState starts framed
}

TEST(ViewerScript, StepsThatCannotBeDoneNameTheLine) {
    ViewerState state = sphereState();
    Renderer renderer;
    Script script = parseScript("set shading phong\nremove light 3\n", "s.txt");
    applyScriptStep(state, renderer, script.steps[0], "s.txt");
    try {
        applyScriptStep(state, renderer, script.steps[1], "s.txt");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("s.txt:2: 'remove light 3': there are 1 lights"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ViewerScript, FailedOpenIsReportedInTheStateAndTheScriptGoesOn) {
    ViewerState state = sphereState();
    Renderer renderer;
    run(state, renderer, "open /nonexistent/mesh.obj\nset shading flat\n");
    EXPECT_TRUE(state.statusIsError);
    EXPECT_EQ(state.scene.objects[0].mesh, "sphere:10:20");
    EXPECT_EQ(state.scene.options.shading, ShadingMode::Flat);
}

TEST(ViewerScript, InputStepsForTheWindowAreHandedOnAsEvents) {
    ViewerState state = sphereState();
    Renderer renderer;
    Camera start = state.camera();
    Script script =
        parseScript("drag light 0 by 20,-8\norbit by 30,0\nzoom by 2\nkey w\nopen cube\n", "s.txt");
    std::vector<WindowRequest> requests;
    for (const ScriptStep& step : script.steps)
        requests.push_back(
            applyScriptStep(state, renderer, step, "s.txt", InputDelivery::ToWindow));
    ASSERT_EQ(requests.size(), 5u);
    float x = 0, y = 0;
    ASSERT_TRUE(state.lightMarkerPixel(0, x, y));
    EXPECT_EQ(requests[0].kind, WindowRequest::Kind::Pointer);
    EXPECT_EQ(requests[0].gesture.x, std::floor(x) + 0.5f);  // on the light's marker
    EXPECT_EQ(requests[0].gesture.by.x, 20);
    EXPECT_EQ(requests[1].kind, WindowRequest::Kind::Pointer);
    EXPECT_EQ(requests[2].kind, WindowRequest::Kind::Wheel);
    EXPECT_EQ(requests[3].kind, WindowRequest::Kind::Key);
    EXPECT_EQ(requests[4].kind, WindowRequest::Kind::Drop);
    EXPECT_EQ(requests[4].path, "cube");
    // Nothing happened to the state yet: the window's event handling does it.
    EXPECT_EQ(state.camera().eye, start.eye);
    EXPECT_FALSE(state.overlays.wireframe);
    EXPECT_EQ(state.scene.objects[0].mesh, "sphere:10:20");
}

TEST(ViewerScript, ScreenshotImageWritesTheFullSizeRenderAndWindowStepsAreHandedOn) {
    ViewerState state = sphereState();
    Renderer renderer;
    std::string path = (std::filesystem::temp_directory_path() /
                        ("shadelab_script_" + std::to_string(::getpid()) + ".png"))
                           .string();
    Script script = parseScript(
        "screenshot image " + path + "\nscreenshot window w.png\nwait frames 3\nquit\n", "s.txt");
    EXPECT_EQ(applyScriptStep(state, renderer, script.steps[0], "s.txt").kind,
              WindowRequest::Kind::None);
    Image written = readPng(path);
    std::filesystem::remove(path);
    EXPECT_EQ(written.pixels, state.render(renderer).pixels);
    WindowRequest shot = applyScriptStep(state, renderer, script.steps[1], "s.txt");
    EXPECT_EQ(shot.kind, WindowRequest::Kind::ScreenshotWindow);
    EXPECT_EQ(shot.path, "w.png");
    WindowRequest wait = applyScriptStep(state, renderer, script.steps[2], "s.txt");
    EXPECT_EQ(wait.kind, WindowRequest::Kind::WaitFrames);
    EXPECT_EQ(wait.frames, 3);
    EXPECT_EQ(applyScriptStep(state, renderer, script.steps[3], "s.txt").kind,
              WindowRequest::Kind::Quit);
}

TEST(ViewerScript, EveryStepOnTheStateMovesItsRevision) {
    ViewerState state = sphereState();
    Renderer renderer;
    for (const char* text : {"set material ks 0.9\n", "set light 0 diffuse 1 0.5 0\n",
                             "toggle wireframe\n", "set size 64x48\n"}) {
        std::uint64_t before = state.revision();
        run(state, renderer, text);
        EXPECT_GT(state.revision(), before) << text;
    }
}

}  // namespace
}  // namespace shadelab
