// An exercise in the viewer without a window: the target is `shadelab render` of the exercise's
// target, from the student's camera and at the student's size; the score is scoreImages of the
// two, exact once the varied options have the hidden values; the script's exercise steps.
#include "shadelab/viewer/viewer_exercise.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "shadelab/core/error.h"
#include "shadelab/scene/render_arguments.h"
#include "shadelab/viewer/viewer_script.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class ViewerExerciseTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadelab_viewer_exercise_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string file(const std::string& name) const { return (dir_ / name).string(); }

    // The highlight's size: the student starts at n = 10, the target has 60.
    std::string writeExercise() const {
        std::string path = file("01_shininess.exercise.toml");
        std::ofstream(path) << "title = \"The size of a highlight\"\n"
                               "task = \"Match the highlight.\"\n"
                               "start = \"mesh=sphere:16:32&shading=phong&ks=0.7&shininess=10\"\n"
                               "target = \"mesh=sphere:16:32&shading=phong&ks=0.7&shininess=60\"\n"
                               "vary = [\"shininess\"]\n"
                               "reveal = \"n = 60\"\n";
        return path;
    }

    fs::path dir_;
};

ViewerState stateOf(const std::vector<std::string>& args) {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::View);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    return ViewerState(command.scene, std::move(meshes));
}

Image renderArgs(std::vector<std::string> args) {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    Renderer renderer;
    return renderer.render(command.scene, loadSceneMeshes(command.scene));
}

TEST_F(ViewerExerciseTest, TargetIsTheRenderOfTheHiddenStateAndTheScoreBecomesExact) {
    ViewerExercise exercise(loadExerciseFile(writeExercise()));
    ViewerState student = stateOf(exercise.startArguments({"--size", "96x72"}));
    ASSERT_EQ(student.imageWidth(), 96);
    Renderer renderer;
    exercise.update(student, renderer);
    // The target: what `shadelab render` makes of the target's options at this size.
    std::vector<std::string> target = targetArgs(exercise.exercise());
    target.insert(target.end(), {"--size", "96x72"});
    Image expected = renderArgs(target);
    EXPECT_EQ(exercise.target().pixels, expected.pixels);
    EXPECT_EQ(exercise.mine().pixels, student.render(renderer).pixels);
    ASSERT_TRUE(exercise.score().sameSize);
    EXPECT_FALSE(exercise.score().exact);
    EXPECT_LT(exercise.score().matching, 1.0);
    ASSERT_EQ(exercise.difference().width, 96);
    int lit = 0;
    for (std::uint8_t v : exercise.difference().pixels) lit += v > 0;
    EXPECT_GT(lit, 0);
    std::string json = exercise.statusJson();
    EXPECT_NE(json.find("\"exact\":false"), std::string::npos) << json;
    EXPECT_NE(json.find("\"revealed\":false"), std::string::npos) << json;
    EXPECT_EQ(json.find("hidden"), std::string::npos) << json;

    // The student finds n = 60: every pixel matches, the difference is black.
    std::uint64_t generation = exercise.generation();
    student.scene.objects[0].material.shininess = 60;
    student.touch();
    exercise.update(student, renderer);
    EXPECT_GT(exercise.generation(), generation);
    EXPECT_TRUE(exercise.score().exact);
    EXPECT_EQ(exercise.score().matching, 1.0);
    for (std::uint8_t v : exercise.difference().pixels) ASSERT_EQ(v, 0);
    // Orbiting turns the target with the student's camera: still exact.
    student.orbit.orbit(40, 10);
    student.touch();
    exercise.update(student, renderer);
    EXPECT_TRUE(exercise.score().exact);
    EXPECT_NE(exercise.target().pixels, expected.pixels);
    // Nothing changed: no new images.
    generation = exercise.generation();
    exercise.update(student, renderer);
    EXPECT_EQ(exercise.generation(), generation);
    exercise.revealed = true;
    EXPECT_NE(exercise.statusJson().find("\"hidden\":\"shininess=60\""), std::string::npos)
        << exercise.statusJson();
}

TEST_F(ViewerExerciseTest, ScriptShowsRevealsAndSavesTheScore) {
    ViewerExercise exercise(loadExerciseFile(writeExercise()));
    ViewerState student = stateOf(exercise.startArguments({"--size", "64x48"}));
    Renderer renderer;
    std::string before = file("before.json"), after = file("after.json");
    Script script = parseScript("save score " + before +
                                    "\nkey t\nkey t\nset material shininess 60\n"
                                    "exercise reveal\nsave score " +
                                    after + "\n",
                                "s.txt");
    for (const ScriptStep& step : script.steps)
        applyScriptStep(student, renderer, step, "s.txt", InputDelivery::ToState, &exercise);
    auto read = [](const std::string& path) {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    };
    std::string a = read(before), b = read(after);
    EXPECT_NE(a.find("\"exact\":false"), std::string::npos) << a;
    EXPECT_NE(a.find("\"showing\":\"mine\""), std::string::npos) << a;
    EXPECT_NE(b.find("\"exact\":true"), std::string::npos) << b;
    EXPECT_NE(b.find("\"matching\":100.0"), std::string::npos) << b;
    EXPECT_NE(b.find("\"showing\":\"difference\""), std::string::npos) << b;
    EXPECT_NE(b.find("\"hidden\":\"shininess=60\""), std::string::npos) << b;
}

TEST_F(ViewerExerciseTest, AnExerciseThatVariesTheCameraKeepsTheTargetsView) {
    std::string path = file("02_fov.exercise.toml");
    std::ofstream(path) << "title = \"Field of view\"\ntask = \"Match the view.\"\n"
                           "start = \"mesh=cube&fov=60\"\ntarget = \"mesh=cube&fov=30\"\n"
                           "vary = [\"fov\"]\nreveal = \"30 degrees\"\n";
    ViewerExercise exercise(loadExerciseFile(path));
    ViewerState student = stateOf(exercise.startArguments({"--size", "64x48"}));
    Renderer renderer;
    exercise.update(student, renderer);
    std::vector<std::string> target = targetArgs(exercise.exercise());
    target.insert(target.end(), {"--size", "64x48"});
    EXPECT_EQ(exercise.target().pixels, renderArgs(target).pixels);
}

// Every exercise the site ships can be done in the viewer: the start is not the target, and the
// solution (the start with the hidden values) scores exact against the viewer's target.
TEST_F(ViewerExerciseTest, EveryShippedExerciseIsSolvableInTheViewer) {
    std::vector<std::string> files =
        exerciseFiles(std::string(SHADELAB_SOURCE_DIR) + "/scenes/exercises");
    ASSERT_GE(files.size(), 1u);
    Renderer renderer;
    for (const std::string& path : files) {
        ViewerExercise exercise(loadExerciseFile(path));
        ViewerState start = stateOf(exercise.startArguments({"--size", "96x96"}));
        exercise.update(start, renderer);
        EXPECT_FALSE(exercise.score().exact) << path;
        std::vector<std::string> solution = solutionArgs(exercise.exercise());
        solution.insert(solution.end(), {"--size", "96x96"});
        ViewerState solved = stateOf(solution);
        // A new student (update follows one student's revisions).
        ViewerExercise again(loadExerciseFile(path));
        again.update(solved, renderer);
        EXPECT_TRUE(again.score().exact) << path << " " << imageScoreJson(again.score());
    }
}

}  // namespace
}  // namespace shadelab
