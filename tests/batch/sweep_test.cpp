// The sweep file: its expansion (order, count, arguments), the output templates, turntables,
// globs and table values, and the errors a user meets, each naming the file and the line.
#include "shadelab/batch/sweep.h"

#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shadelab/core/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using Args = std::vector<std::string>;

class SweepTest : public ::testing::Test {
protected:
    void SetUp() override {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / ("shadelab_sweep_" + std::string(test->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        fs::path path = dir_ / name;
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }
    SweepJobs load(const std::string& text) { return SweepJobs(loadSweep(write("s.toml", text))); }
    // The message loadSweep throws for text (an Error(Input) unless kind says otherwise).
    std::string errorOf(const std::string& text, ErrorKind kind = ErrorKind::Input) {
        try {
            loadSweep(write("s.toml", text));
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), kind) << e.what();
            return e.what();
        }
        ADD_FAILURE() << "no error for:\n" << text;
        return "";
    }
    std::string file() const { return (dir_ / "s.toml").string(); }

    fs::path dir_;
};

TEST_F(SweepTest, MeshOutermostThenViewsThenSweepWithTheLastVaryingFastest) {
    SweepJobs jobs = load(R"(
mesh = ["sphere:8:16", "cube"]
output = "{mesh}/{azimuth}_{shininess}.png"
[options]
size = [32, 24]
[views]
azimuth = [0, 45]
[sweep]
shininess = [4, 16, 64]
)");
    ASSERT_EQ(jobs.size(), 12u);
    EXPECT_EQ(jobs.job(0).args,
              (Args{"--size=32x24", "--azimuth=0", "--shininess=4", "--", "sphere:8:16"}));
    EXPECT_EQ(jobs.job(0).output, "sphere-8-16/0_4.png");
    EXPECT_EQ(jobs.job(1).output, "sphere-8-16/0_16.png");
    EXPECT_EQ(jobs.job(3).output, "sphere-8-16/45_4.png");
    EXPECT_EQ(jobs.job(6).output, "cube/0_4.png");
    EXPECT_EQ(jobs.job(11).output, "cube/45_64.png");
    EXPECT_EQ(jobs.job(11).args,
              (Args{"--size=32x24", "--azimuth=45", "--shininess=64", "--", "cube"}));
    EXPECT_EQ(jobs.job(11).index, 11u);
    EXPECT_EQ(jobs.job(11).groupKey, "cube");
    EXPECT_EQ(jobs.job(7).source, file() + ": job 7");
    EXPECT_EQ(sweepCoordinates(jobs.sweep(), 7), (std::vector<std::size_t>{1, 0, 1}));
}

TEST_F(SweepTest, AxesFollowTheFileOrderNotTheAlphabet) {
    SweepJobs jobs = load(R"(
output = "{index}.png"
[sweep]
shininess = [4, 16]
ks = [0.2, 0.5]
ambient = [0, 0.1]
)");
    std::vector<std::string> names;
    for (const SweepAxis& axis : jobs.sweep().axes) names.push_back(axis.name);
    EXPECT_EQ(names, (std::vector<std::string>{"shininess", "ks", "ambient"}));
    EXPECT_EQ(jobs.job(1).args, (Args{"--shininess=4", "--ks=0.2", "--ambient=0.1"}));
    EXPECT_EQ(jobs.job(0).groupKey, "");  // neither mesh nor scene: the demo scene
}

TEST_F(SweepTest, ValuesBecomeTheCommandLinesText) {
    SweepJobs jobs = load(R"(
output = "{index}.png"
[options]
two_sided = true
srgb = false
eye = [1, 2.5, -3]
size = "64x48"
ks = 0.1
terms = ["ambient", "diffuse"]
light = [{ type = "point", position = [1, 2, 3] }, "position=-1,2,3 diffuse=1,0,0"]
)");
    ASSERT_EQ(jobs.size(), 1u);
    EXPECT_EQ(jobs.job(0).args,
              (Args{"--two-sided=on", "--srgb=off", "--eye=1,2.5,-3", "--size=64x48", "--ks=0.1",
                    "--terms=ambient,diffuse", "--light=type=point position=1,2,3",
                    "--light=position=-1,2,3 diffuse=1,0,0"}));
}

TEST_F(SweepTest, TemplatesPadTheIndexAndKeepBracesWhenDoubled) {
    SweepJobs jobs = load(R"(
mesh = "sphere"
output = "{{x}}/./{mesh}-{index}-{index:04}-{index:010}-{shading}.png"
[sweep]
shading = ["flat", "phong"]
)");
    EXPECT_EQ(jobs.job(1).output, "{x}/sphere-1-0001-0000000001-phong.png");
}

TEST_F(SweepTest, ASlashInAValueDoesNotStartAFolder) {
    SweepJobs jobs = load(R"(
output = "{lighting}/{index}.png"
[sweep]
lighting = [{ label = "red/green", options = { ambient = 0 } }]
)");
    EXPECT_EQ(jobs.job(0).output, "red_green/0.png");
}

TEST_F(SweepTest, ATurntableSpreadsTheAzimuthsOverAFullTurn) {
    SweepJobs jobs = load(R"(
output = "{elevation}/{azimuth}.png"
[views]
turntable = 36
elevation = [20]
)");
    ASSERT_EQ(jobs.size(), 36u);
    EXPECT_EQ(jobs.sweep().axes[0].name, "azimuth");
    EXPECT_EQ(jobs.job(0).args, (Args{"--azimuth=0", "--elevation=20"}));
    EXPECT_EQ(jobs.job(35).output, "20/350.png");

    SweepJobs seven = load("output = \"{azimuth}.png\"\n[views]\nturntable = 7\n");
    std::string text = seven.job(1).args[0].substr(std::string("--azimuth=").size());
    double value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    EXPECT_EQ(value, 360.0 / 7);  // the shortest text that reads back to the same double
    EXPECT_EQ(text, "51.42857142857143");
}

TEST_F(SweepTest, GlobsAreSortedFilesRelativeToTheSweepFile) {
    write("parts/b.stl", "");
    write("parts/a.stl", "");
    write("parts/c.obj", "");
    fs::create_directories(dir_ / "parts/folder.stl");
    SweepJobs jobs = load(R"(
mesh = ["parts/*.stl", "bunny.obj", "torus:1:0.3"]
output = "{mesh}.png"
)");
    ASSERT_EQ(jobs.size(), 4u);
    EXPECT_EQ(jobs.job(0).args, (Args{"--", (dir_ / "parts/a.stl").string()}));
    EXPECT_EQ(jobs.job(1).args, (Args{"--", (dir_ / "parts/b.stl").string()}));
    EXPECT_EQ(jobs.job(2).args, (Args{"--", (dir_ / "bunny.obj").string()}));
    EXPECT_EQ(jobs.job(2).output, "bunny.png");
    EXPECT_EQ(jobs.job(2).groupKey, (dir_ / "bunny.obj").string());
    EXPECT_EQ(jobs.job(3).args, (Args{"--", "torus:1:0.3"}));
    EXPECT_EQ(jobs.job(3).output, "torus-1-0.3.png");

    EXPECT_EQ(errorOf("mesh = \"parts/*.ply\"\noutput = \"{mesh}.png\"\n"),
              file() + ":1:8: 'mesh' pattern 'parts/*.ply' matches no file");
}

TEST_F(SweepTest, TheSceneIsRelativeToTheSweepFileAndGroupsItsJobs) {
    SweepJobs jobs = load("scene = \"base.toml\"\noutput = \"{ks}.png\"\n[sweep]\nks = [0.2]\n");
    std::string scene = (dir_ / "base.toml").string();
    EXPECT_EQ(jobs.job(0).args, (Args{"--scene=" + scene, "--ks=0.2"}));
    EXPECT_EQ(jobs.job(0).groupKey, scene);
}

TEST_F(SweepTest, TableValuesSetALabelOrSeveralOptions) {
    SweepJobs jobs = load(R"(
output = "{ks}_{lighting}.png"
[sweep]
ks = [{ value = 0.2, label = "k_s = 0.2" }, 0.5]
lighting = [{ label = "red alone", options = { ambient = 0, light = ["position=-3,3,3 diffuse=1,0,0"] } },
            { label = "white", options = { light = "position=3,3,3" } }]
)");
    const Sweep& sweep = jobs.sweep();
    ASSERT_EQ(sweep.axes.size(), 2u);
    EXPECT_EQ(sweep.axes[0].values[0].text, "0.2");
    EXPECT_EQ(sweep.axes[0].values[0].label, "k_s = 0.2");
    EXPECT_EQ(sweep.axes[0].values[1].label, "0.5");
    EXPECT_EQ(sweep.axes[1].name, "lighting");
    EXPECT_EQ(sweep.axes[1].values[0].label, "red alone");
    EXPECT_EQ(jobs.job(0).args,
              (Args{"--ks=0.2", "--ambient=0", "--light=position=-3,3,3 diffuse=1,0,0"}));
    EXPECT_EQ(jobs.job(0).output, "0.2_red alone.png");
    EXPECT_EQ(jobs.job(3).args, (Args{"--ks=0.5", "--light=position=3,3,3"}));
}

TEST_F(SweepTest, TheSheetTableIsKeptForTheContactSheet) {
    SweepJobs jobs = load(R"(
[sweep]
ks = [0.2, 0.5]
[sheet]
columns = "ks"
anything = { the = "sheet's business" }
)");
    ASSERT_TRUE(jobs.sweep().sheet.has_value());
    EXPECT_EQ(jobs.sweep().sheet->at_path("columns").value_or(std::string()), "ks");
    EXPECT_EQ(jobs.job(1).output, "");  // no template: the panels are rendered in memory
}

TEST_F(SweepTest, ALongSweepIsExpandedOnDemand) {
    SweepJobs jobs = load(R"(
output = "{index:05}_{shininess}.png"
[views]
azimuth = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
elevation = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
[sweep]
shininess = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
ks = [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
)");
    ASSERT_EQ(jobs.size(), 10000u);
    EXPECT_EQ(jobs.job(9999).output, "09999_10.png");
    EXPECT_EQ(jobs.job(1234).args,
              (Args{"--azimuth=1", "--elevation=2", "--shininess=4", "--ks=0.4"}));
}

TEST_F(SweepTest, NamesThatLeaveTheBatchFolderAreRefused) {
    EXPECT_EQ(errorOf("output = \"../{index}.png\"\n"),
              file() +
                  ":1:10: 'output' gives job 0 (the only job) the name '../0.png', which "
                  "leaves the batch folder");
    EXPECT_EQ(errorOf("output = \"/tmp/{index}.png\"\n"),
              file() +
                  ":1:10: 'output' gives job 0 (the only job) the name '/tmp/0.png', which "
                  "is absolute: outputs go under the batch folder");
    // A value can make a name leave too: "a/../.." is normalised before it is checked.
    EXPECT_EQ(errorOf(R"(output = "a/{l}/../../x.png"
[sweep]
l = [{ label = "b", options = { ks = 0 } }, { label = "..", options = { ks = 1 } }]
)"),
              file() +
                  ":1:10: 'output' gives job 1 (l ..) the name '../../x.png', which leaves "
                  "the batch folder");
}

TEST_F(SweepTest, TwoJobsWithOneOutputAreRefusedNamingBoth) {
    EXPECT_EQ(errorOf(R"(mesh = ["sphere", "cube"]
output = "{mesh}.png"
[sweep]
ks = [0.2, 0.5]
)"),
              file() +
                  ":2:10: 'output' gives job 0 (mesh sphere, ks 0.2) and job 1 (mesh "
                  "sphere, ks 0.5) the same name 'sphere.png': put the fields that tell "
                  "them apart in it");
    // A value's "/" is written "_", so "a/x" and "a_x" give one name.
    EXPECT_EQ(errorOf(R"(output = "{l}"
[sweep]
l = [{ label = "a/x", options = { ks = 0 } }, { label = "a_x", options = { ks = 1 } }]
)"),
              file() +
                  ":1:10: 'output' gives job 0 (l a/x) and job 1 (l a_x) the same name "
                  "'a_x': put the fields that tell them apart in it");
}

TEST_F(SweepTest, UnknownFieldsKeysAndTablesNameTheFileAndLine) {
    EXPECT_EQ(errorOf("output = \"{shinines}.png\"\n[sweep]\nshininess = [4]\n"),
              file() +
                  ":1:10: 'output': unknown field '{shinines}' (did you mean "
                  "'{shininess}'?); this sweep's fields are {index}, {shininess}");
    EXPECT_EQ(errorOf("output = \"{index}.png\"\n\n[sweep]\nshinyness = [4]\n"),
              file() +
                  ":4:1: unknown option 'shinyness' in [sweep] (did you mean "
                  "'shininess'?)");
    EXPECT_EQ(errorOf("output = \"x.png\"\n[option]\nks = 0\n"),
              file() + ":2:2: unknown table [option] in a sweep (did you mean [options]?)");
    EXPECT_EQ(errorOf("output = \"x.png\"\nks = 0\n"),
              file() +
                  ":2:1: unknown key 'ks' in a sweep (options go in [options], or in "
                  "[sweep] to vary them)");
    EXPECT_EQ(errorOf("output = \"{ks}\"\n[sweep]\nks = [{ value = 1, lable = \"x\" }]\n"),
              file() +
                  ":3:20: unknown key 'lable' in a value of 'ks' in [sweep] (a value "
                  "table takes value, label and options) (did you mean 'label'?)");
    EXPECT_EQ(errorOf("output = \"{index:4}.png\"\n"),
              file() +
                  ":1:10: 'output': '{index:4}': only {index} takes a width, as "
                  "{index:04}");
    EXPECT_EQ(errorOf("output = \"{index.png\"\n"),
              file() +
                  ":1:10: 'output': a '{' without its '}' (write '{{' for the character "
                  "itself)");
}

TEST_F(SweepTest, BadTypesAndValuesAreReportedAtTheirLine) {
    EXPECT_EQ(errorOf("output = \"{index}.png\"\n[sweep]\nshininess = 4\n"),
              file() +
                  ":3:13: 'shininess' in [sweep] must be a list of values, one a job (such "
                  "as [4, 16, 64]), got an integer; a fixed value goes in [options]");
    EXPECT_EQ(errorOf("output = \"{index}.png\"\n[sweep]\nshading = [\"phong\", \"gouraux\"]\n"),
              file() +
                  ":3:21: 'shading' in [sweep]: expected flat, gouraud or phong, got "
                  "'gouraux' (did you mean 'gouraud'?)");
    EXPECT_EQ(errorOf("output = \"{index}.png\"\n[options]\nsize = [10, 10, 10]\n"),
              file() + ":3:8: 'size' in [options] must be [width, height]");
    EXPECT_EQ(errorOf("output = \"{index}.png\"\n[sweep]\nks = []\n"),
              file() + ":3:6: 'ks' in [sweep] must list at least one value");
    EXPECT_EQ(errorOf("[sweep]\nks = [1]\n"),
              file() +
                  ": a sweep needs 'output', the name template of its images (such as "
                  "\"{mesh}/{azimuth}.png\"), or a [sheet]");
    EXPECT_EQ(errorOf("output = \"x\"\n[views]\nturntable = 4\nazimuth = [0]\n"),
              file() +
                  ":3:1: 'turntable' in [views] sets the azimuths: give it or 'azimuth', "
                  "not both");
    EXPECT_EQ(errorOf("output = \"{ks}\"\n[options]\nks = 0\n[sweep]\nks = [1]\n"),
              file() +
                  ":5:1: 'ks' in [sweep] is also in [options] (line 3): give it in one "
                  "place");
    EXPECT_EQ(errorOf("output = \"x\"\nmesh = [\"a.obj\", 3]\n"),
              file() + ":2:18: 'mesh' must be a string, got an integer");
    EXPECT_EQ(errorOf("output = \"x\"\nmesh = [\n"),
              file() + ":2:10: Error while parsing array: encountered end-of-file");
}

TEST_F(SweepTest, AMissingFileIsAnInputError) {
    try {
        loadSweep((dir_ / "nowhere.toml").string());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()), (dir_ / "nowhere.toml").string() +
                                             ": cannot read the sweep file: No such file or "
                                             "directory");
    }
}

}  // namespace
}  // namespace shadelab
