// Exercises (exercise_file.h): the reader's messages, and every shipped exercise renders and is
// solved exactly by its revealed values.
#include "shadelab/scene/exercise_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/image/image_score.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

using Args = std::vector<std::string>;

const std::string kGood = R"(title = "T"
task = "Do it"
start = "mesh=sphere:8:16&shading=flat&ks=0.5"
target = "mesh=sphere:8:16&shading=gouraud&ks=0.5"
vary = ["shading"]
reveal = "Gouraud"
)";

std::string inputMessage(const std::string& text) {
    try {
        parseExerciseToml(text, "ex/01_a.exercise.toml");
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
}

TEST(ExerciseFile, ReadsEveryKeyAndGivesTheSolution) {
    Exercise exercise = parseExerciseToml(replaced(kGood, "reveal", "hint = \"Look\"\nreveal"),
                                          "ex/01_a.exercise.toml");
    EXPECT_EQ(exercise.name, "01_a");
    EXPECT_EQ(exercise.title, "T");
    EXPECT_EQ(exercise.task, "Do it");
    EXPECT_EQ(exercise.hint, "Look");
    EXPECT_EQ(exercise.vary, (Args{"shading"}));
    EXPECT_EQ(startArgs(exercise), (Args{"sphere:8:16", "--shading=flat", "--ks=0.5"}));
    EXPECT_EQ(targetArgs(exercise), (Args{"sphere:8:16", "--shading=gouraud", "--ks=0.5"}));
    EXPECT_EQ(solutionArgs(exercise), targetArgs(exercise));
    EXPECT_EQ(hiddenFragment(exercise), "shading=gouraud");
    nlohmann::json json = nlohmann::json::parse(exerciseJson(exercise));
    EXPECT_EQ(json["name"], "01_a");
    EXPECT_EQ(json["start"], "mesh=sphere:8:16&shading=flat&ks=0.5");
    EXPECT_EQ(json["solution"], "mesh=sphere:8:16&shading=gouraud&ks=0.5");
    EXPECT_EQ(json["hidden"], "shading=gouraud");
    EXPECT_EQ(json["vary"], nlohmann::json::array({"shading"}));
    EXPECT_EQ(json["reveal"], "Gouraud");
}

TEST(ExerciseFile, TheSolutionPutsTheHiddenValuesWhereTheStartHasThem) {
    Exercise exercise = parseExerciseToml(R"(title = "T"
task = "x"
start = "mesh=cube&light=position=1,2,3&light=position=0,0,5&kd=0.5"
target = "mesh=cube&light=position=3,2,1&kd=0.5&ks=0.25"
vary = ["ks", "light"]
reveal = "r"
)",
                                          "b.exercise.toml");
    EXPECT_EQ(solutionArgs(exercise),
              (Args{"cube", "--light=position=3,2,1", "--kd=0.5", "--ks=0.25"}));
    EXPECT_EQ(hiddenFragment(exercise), "ks=0.25&light=position=3,2,1");
}

TEST(ExerciseFile, ProblemsNameTheFileLineAndColumn) {
    const std::string f = "ex/01_a.exercise.toml";
    EXPECT_EQ(inputMessage(replaced(kGood, "title", "titel")),
              f + ":1:1: unknown key 'titel' in an exercise (did you mean 'title'?)");
    EXPECT_EQ(inputMessage(replaced(kGood, "reveal = \"Gouraud\"\n", "")),
              f + ": the exercise has no 'reveal'");
    EXPECT_EQ(inputMessage(replaced(kGood, "task = \"Do it\"", "task = 3")),
              f + ":2:8: 'task' must be a string, got an integer");
    EXPECT_EQ(inputMessage(replaced(kGood, "&ks=0.5\"\ntarget", "&kz=0.5\"\ntarget")),
              f + ":3:9: 'start' sets 'kz', which is not an option of shadelab render");
    EXPECT_EQ(inputMessage(replaced(kGood, "ks=0.5\"\nvary", "ks=%zz\"\nvary")),
              f + ":4:10: 'target': link: '%' must be followed by two hex digits in '%zz'");
    EXPECT_EQ(inputMessage(replaced(kGood, "[\"shading\"]", "[\"shading\", \"kd\"]")),
              f + ":5:20: 'vary' lists 'kd', which the target does not set");
    EXPECT_EQ(inputMessage(replaced(kGood, "[\"shading\"]", "[\"shading\", \"shading\"]")),
              f + ":5:20: 'vary' lists 'shading' twice");
    EXPECT_EQ(inputMessage(replaced(kGood, "[\"shading\"]", "[]")),
              f + ":5:8: 'vary' must be an array of option names, at least one");
    EXPECT_EQ(inputMessage(replaced(kGood, "gouraud&ks=0.5", "gouraud&ks=0.6")),
              f + ":4:10: the target sets 'ks' differently from the start; list it in 'vary' or "
                  "make them equal");
    EXPECT_EQ(inputMessage(replaced(kGood, "title = \"T\"", "title = \"T")),
              f + ":1:11: Error while parsing string: unescaped control characters other than TAB "
                  "(U+0009) are explicitly prohibited");
}

TEST(ExerciseFile, AMissingFileIsAnInputError) {
    try {
        loadExerciseFile("no/such.exercise.toml");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(
            std::string(e.what()).rfind("no/such.exercise.toml: cannot read the exercise file", 0),
            0u)
            << e.what();
    }
}

Image renderArgs(const Args& args) {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    return render(command.scene, loadSceneMeshes(command.scene));
}

// Every shipped exercise: the target renders, the start does not already match it, and the
// start with the revealed values (what the student can set with the controls) matches exactly.
TEST(ExerciseFile, EveryShippedExerciseIsSolvedExactlyByItsRevealedValues) {
    std::vector<std::string> files = exerciseFiles(SHADELAB_SOURCE_DIR "/scenes/exercises");
    ASSERT_GE(files.size(), 4u);
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        Exercise exercise = loadExerciseFile(file);
        Image target = renderArgs(targetArgs(exercise));
        ASSERT_GT(target.width, 0);
        ImageScore start = scoreImages(target, renderArgs(startArgs(exercise)));
        EXPECT_TRUE(start.sameSize);
        EXPECT_LT(start.matching, 0.95) << "the start is already close to the target";
        ImageScore solved = scoreImages(target, renderArgs(solutionArgs(exercise)));
        EXPECT_TRUE(solved.exact);
        EXPECT_NE(imageScoreJson(solved).find("\"matching\":100.0"), std::string::npos);
    }
}

}  // namespace
}  // namespace shadelab
