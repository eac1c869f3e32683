// Every pixel explained in the viewer, without a window: a click (no drag) pins a pixel whose
// explanation is explainPixel's for the viewer's scene and camera, follows the edits, and draws
// its arrows over the image; the script's `explain` and `save explanation` steps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "shadelab/core/error.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/viewer/viewer_script.h"
#include "shadelab/viewer/viewer_state.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

ViewerState sphereState(ShadingMode shading = ShadingMode::Phong) {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere:10:20";
    scene.objects[0].material.ks = 0.6f;
    scene.options.width = 160;
    scene.options.height = 120;
    scene.options.shading = shading;
    Light light;
    light.position = {2.0f, 2.5f, 4.0f};
    scene.lights = {light};
    ViewerState state(scene, loadSceneMeshes(scene));
    state.overlays.lightMarkers = false;
    return state;
}

// A click as the window gives it: press, a release at the same place.
void click(ViewerState& state, float x, float y) {
    state.pointerDown(PointerButton::Left, x, y);
    state.pointerUp();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The pixels along an arrow's shaft (its second half: its first is shared with the others at
// the point) that have exactly colour.
int pixelsOfColourAlong(const Image& image, const ExplainArrow& arrow, Vec3 colour, int& walked) {
    int n = 0;
    walked = 0;
    for (int i = 10; i <= 20; ++i) {
        float t = static_cast<float>(i) / 20.0f;
        int x = static_cast<int>(std::floor(arrow.from.x + (arrow.to.x - arrow.from.x) * t));
        int y = static_cast<int>(std::floor(arrow.from.y + (arrow.to.y - arrow.from.y) * t));
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
        ++walked;
        bool hit = false;
        // The shaft is two pixels wide: the pixel or its neighbours.
        for (int dy = -1; dy <= 1 && !hit; ++dy)
            for (int dx = -1; dx <= 1 && !hit; ++dx) {
                int px = std::clamp(x + dx, 0, image.width - 1);
                int py = std::clamp(y + dy, 0, image.height - 1);
                const std::uint8_t* p = image.at(px, py);
                hit = p[0] == std::lround(colour.x * 255) && p[1] == std::lround(colour.y * 255) &&
                      p[2] == std::lround(colour.z * 255);
            }
        if (hit) ++n;
    }
    return n;
}

// The pixels of exactly colour within 6 pixels of at.
int pixelsOfColourAround(const Image& image, Vec2 at, Vec3 colour) {
    int n = 0;
    int cx = static_cast<int>(std::floor(at.x)), cy = static_cast<int>(std::floor(at.y));
    for (int y = std::max(0, cy - 6); y <= std::min(image.height - 1, cy + 6); ++y)
        for (int x = std::max(0, cx - 6); x <= std::min(image.width - 1, cx + 6); ++x) {
            const std::uint8_t* p = image.at(x, y);
            n += p[0] == std::lround(colour.x * 255) && p[1] == std::lround(colour.y * 255) &&
                 p[2] == std::lround(colour.z * 255);
        }
    return n;
}

TEST(ViewerExplain, AClickWithoutDragExplainsThePixelAsExplainPixelDoes) {
    ViewerState state = sphereState();
    Camera before = state.camera();
    click(state, 80.5f, 60.5f);
    EXPECT_EQ(state.camera().eye, before.eye);  // a click does not orbit
    const PixelExplanation* e = state.explanation();
    ASSERT_NE(e, nullptr);
    EXPECT_TRUE(e->hit);
    EXPECT_EQ(e->x, 80);
    EXPECT_EQ(e->y, 60);
    EXPECT_EQ(state.explanationJson(),
              explanationJson(explainPixel(state.toScene(), state.meshes, 80, 60)));
    EXPECT_EQ(state.explanationText(),
              explanationText(explainPixel(state.toScene(), state.meshes, 80, 60)));
}

TEST(ViewerExplain, MovesWithinTheSlopStayAClickAndLongerOnesOrbitTheWholeWay) {
    ViewerState state = sphereState();
    Camera before = state.camera();
    state.pointerDown(PointerButton::Left, 80.5f, 60.5f);
    state.pointerMove(82.5f, 61.5f);  // within kClickSlop
    EXPECT_EQ(state.camera().eye, before.eye);
    state.pointerUp();
    ASSERT_NE(state.explanation(), nullptr);
    EXPECT_EQ(state.explanation()->x, 80);

    // A drag orbits as far as one without the slop would, and explains nothing new.
    ViewerState reference = sphereState();
    reference.orbit.orbit(30, 0);
    state.pointerDown(PointerButton::Left, 20.5f, 20.5f);
    state.pointerMove(22.5f, 20.5f);
    state.pointerMove(50.5f, 20.5f);
    state.pointerUp();
    EXPECT_EQ(state.camera().eye, reference.camera().eye);
    ASSERT_NE(state.explanation(), nullptr);
    EXPECT_EQ(state.explanation()->x, 80);  // still the pixel clicked first

    // Right and shift clicks pan, they do not explain.
    state.clearExplanation();
    state.pointerDown(PointerButton::Right, 80.5f, 60.5f);
    state.pointerUp();
    state.pointerDown(PointerButton::Left, 80.5f, 60.5f, true);
    state.pointerUp();
    EXPECT_EQ(state.explanation(), nullptr);
}

TEST(ViewerExplain, TheBackgroundClearsAndTheExplanationFollowsEdits) {
    ViewerState state = sphereState();
    click(state, 80.5f, 60.5f);
    ASSERT_NE(state.explanation(), nullptr);
    std::array<std::uint8_t, 4> pixel = state.explanation()->pixel;
    // A slider moved: the numbers are those of the new state.
    state.scene.objects[0].material.kd = 0.2f;
    state.touch();
    ASSERT_NE(state.explanation(), nullptr);
    EXPECT_EQ(state.explanation()->material.kd, 0.2f);
    EXPECT_NE(state.explanation()->pixel, pixel);
    EXPECT_EQ(state.explanationJson(),
              explanationJson(explainPixel(state.toScene(), state.meshes, 80, 60)));
    // The corner shows the background: the click there closes the explanation.
    click(state, 0.5f, 0.5f);
    EXPECT_EQ(state.explanation(), nullptr);
    EXPECT_EQ(state.explanationText(), "");
    click(state, 80.5f, 60.5f);
    ASSERT_NE(state.explanation(), nullptr);
    EXPECT_TRUE(state.open("sphere:6:12"));  // another mesh: nothing pinned
    EXPECT_EQ(state.explanation(), nullptr);
}

TEST(ViewerExplain, TheArrowsAreDrawnOverTheImageInTheirColours) {
    for (ShadingMode shading : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Flat}) {
        ViewerState state = sphereState(shading);
        Renderer renderer;
        Image plain = state.render(renderer);
        EXPECT_TRUE(state.explainAt(70, 50));
        const PixelExplanation* e = state.explanation();
        ASSERT_NE(e, nullptr);
        ASSERT_GE(e->arrows.size(), 4u);  // N, V, L0 and R0 (or H0)
        Image drawn = state.withOverlays(plain);
        OverlayColours colours;
        for (const ExplainArrow& arrow : e->arrows) {
            Vec3 colour = arrowColour(colours, arrow.name);
            if (std::hypot(arrow.to.x - arrow.from.x, arrow.to.y - arrow.from.y) < 4) {
                // Seen end on (V: along the pixel's ray): a ring around the point.
                EXPECT_EQ(arrow.name, "V");
                EXPECT_GE(pixelsOfColourAround(drawn, arrow.from, colour), 12) << arrow.name;
                EXPECT_EQ(pixelsOfColourAround(plain, arrow.from, colour), 0) << arrow.name;
                continue;
            }
            int walked = 0;
            int n = pixelsOfColourAlong(drawn, arrow, colour, walked);
            EXPECT_GE(n, walked * 2 / 3) << arrow.name << " " << walked;
            EXPECT_GT(walked, 3) << arrow.name;
        }
        // Flat and Gouraud: a marker where the model was evaluated (white).
        int white = 0, whiteBefore = 0;
        for (int y = 0; y < drawn.height; ++y)
            for (int x = 0; x < drawn.width; ++x) {
                white += pixelColour(drawn, x, y) == Vec3(1, 1, 1);
                whiteBefore += pixelColour(plain, x, y) == Vec3(1, 1, 1);
            }
        if (shading == ShadingMode::Phong)
            EXPECT_EQ(white, whiteBefore);
        else
            EXPECT_GT(white, whiteBefore + 10) << static_cast<int>(shading);
        // At half size (while dragging) the arrows are drawn at half the coordinates.
        OverlaySnapshot half = state.overlaySnapshot(2);
        ASSERT_TRUE(half.explain.has_value());
        ASSERT_EQ(half.explain->arrows.size(), e->arrows.size());
        EXPECT_FLOAT_EQ(half.explain->arrows[0].to.x, e->arrows[0].to.x * 0.5f);
        EXPECT_FLOAT_EQ(half.explain->arrows[0].to.y, e->arrows[0].to.y * 0.5f);
    }
}

TEST(ViewerExplain, ScriptExplainsAPixelAndSavesWhatTheWindowShows) {
    fs::path dir =
        fs::temp_directory_path() / ("shadelab_viewer_explain_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string text = (dir / "e.txt").string(), json = (dir / "e.json").string();
    ViewerState state = sphereState();
    Renderer renderer;
    Script script = parseScript("explain 80 60\nsave explanation " + text + "\nsave explanation " +
                                    json + "\nexplain off\n",
                                "s.txt");
    for (std::size_t i = 0; i < 3; ++i) applyScriptStep(state, renderer, script.steps[i], "s.txt");
    PixelExplanation expected = explainPixel(state.toScene(), state.meshes, 80, 60);
    EXPECT_EQ(readFile(text), explanationText(expected));
    EXPECT_EQ(readFile(json), explanationJson(expected) + "\n");
    applyScriptStep(state, renderer, script.steps[3], "s.txt");
    EXPECT_EQ(state.explanation(), nullptr);
    // Nothing explained: saving says so, with the line.
    Script again = parseScript("save explanation " + text + "\n", "s.txt");
    try {
        applyScriptStep(state, renderer, again.steps[0], "s.txt");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("s.txt:1:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no pixel is explained"), std::string::npos);
    }
    // A pixel outside the image, at run time.
    Script outside = parseScript("explain 160 10\n", "s.txt");
    EXPECT_THROW(applyScriptStep(state, renderer, outside.steps[0], "s.txt"), Error);
    fs::remove_all(dir);
}

TEST(ViewerExplain, ScriptChecksExplainAndExerciseStepsWhenRead) {
    auto error = [](const std::string& text) -> std::string {
        try {
            parseScript(text, "s.txt");
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(error("explain 1 2\nexplain off\nexercise show target\nexercise reveal\n"
                    "exercise hint\nsave score s.json\n"),
              "");
    EXPECT_NE(error("explain 1\n").find("s.txt:1:"), std::string::npos);
    EXPECT_NE(error("explain x 2\n").find("s.txt:1:"), std::string::npos);
    EXPECT_NE(error("explain 1 2 3\n").find("s.txt:1:"), std::string::npos);
    EXPECT_NE(error("\nexercise show theirs\n").find("s.txt:2:"), std::string::npos);
    EXPECT_NE(error("exercise solve\n").find("expected show, hint or reveal"), std::string::npos);
    EXPECT_NE(error("save scor x\n").find("expected scene, explanation or score"),
              std::string::npos);
    // Run without an exercise: the step says how to get one.
    ViewerState state = sphereState();
    Renderer renderer;
    Script script = parseScript("exercise reveal\nkey t\n", "s.txt");
    for (const ScriptStep& step : script.steps) {
        try {
            applyScriptStep(state, renderer, step, "s.txt");
            ADD_FAILURE() << "no error";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("--exercise"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace shadelab
