// Contact sheets: a sweep's [sheet] laid out as one image. The sheet that `shadelab batch`
// writes is the composition of the images `shadelab render` writes for each job; the labels
// name the flag and value unless a template says otherwise; a bad [sheet] is refused naming
// the file and the key; reruns keep the sheet, and a sheet with a failed panel is not written.
#include "shadelab/batch/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/shell_cli_fixture.h"
#include "shadelab/batch/gallery_figures.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/core/error.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::ShellCliTest;

class ContactSheetTest : public ShellCliTest {
protected:
    // A sweep file: `body` after a small sphere's fixed options.
    std::string sweepFile(const std::string& body, const std::string& name = "s.toml") {
        write(name, "mesh = \"sphere:8:16\"\n[options]\nsize = [24, 20]\n" + body);
        return path(name);
    }
    // The message of readSheet's error for the sweep, or "" when it reads.
    std::string sheetError(const std::string& body) {
        try {
            readSheet(loadSweep(sweepFile(body)));
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
            return e.what();
        }
        return "";
    }
    Figure figureOf(const std::string& body) {
        Sweep sweep = loadSweep(sweepFile(body));
        std::vector<Image> images(SweepJobs(sweep).size());
        for (Image& image : images) image = filledImage(4, 4, {0, 0, 0});
        return sheetFigure(sweep, readSheet(sweep), std::move(images));
    }
    static std::string quoted(const std::string& text) { return "'" + text + "'"; }
};

std::vector<std::string> labels(const FigureSection& section) {
    std::vector<std::string> out;
    for (const Panel& p : section.panels) out.push_back(p.label);
    return out;
}

TEST_F(ContactSheetTest, TheSheetIsTheRendersOfShadelabRenderLaidOut) {
    std::string file = sweepFile(R"toml(
[views]
azimuth = [0, 60]
[sweep]
ks = [0.2, 0.8]
shininess = [4, 64, 256]
[sheet]
title = "a sheet"
sections = "azimuth"
)toml");
    RunResult batch = run("batch " + quoted(file) + " -o " + quoted(path("out")));
    ASSERT_EQ(batch.exitCode, 0) << batch.err;
    EXPECT_NE(batch.err.find("12 jobs: 12 ok"), std::string::npos) << batch.err;
    // No output template: the panels are only in the sheet.
    EXPECT_TRUE(fs::exists(dir_ / "out/sheet.png"));
    EXPECT_TRUE(fs::exists(dir_ / "out/report.jsonl"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 2);

    Sweep sweep = loadSweep(file);
    SweepJobs jobs(sweep);
    std::vector<Image> renders;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        std::string command = "render -o " + quoted(path("r.png"));
        for (const std::string& arg : jobs.job(i).args) command += " " + quoted(arg);
        RunResult render = run(command);
        ASSERT_EQ(render.exitCode, 0) << command << "\n" << render.err;
        renders.push_back(readPng(path("r.png")));
    }
    Figure figure = sheetFigure(sweep, readSheet(sweep), renders);
    // Sections by azimuth, rows by ks, columns by shininess; each panel is its job's render.
    ASSERT_EQ(figure.sections.size(), 2u);
    EXPECT_EQ(figure.sections[1].heading, "--azimuth 60");
    EXPECT_EQ(figure.sections[0].rowLabels, (std::vector<std::string>{"--ks 0.2", "--ks 0.8"}));
    EXPECT_EQ(figure.sections[0].columns, 3);
    EXPECT_EQ(figure.sections[1].panels[4].label, "--shininess 64");
    EXPECT_EQ(figure.sections[1].panels[4].image.pixels, renders[10].pixels);
    EXPECT_EQ(figure.sectionsPerRow, 2);
    Image expected = composeFigure(figure);
    Image written = readPng(path("out/sheet.png"));
    ASSERT_EQ(written.width, expected.width);
    ASSERT_EQ(written.height, expected.height);
    EXPECT_TRUE(written.pixels == expected.pixels) << "the sheet is not the renders composed";
}

TEST_F(ContactSheetTest, WithATemplateThePanelsAreFilesAndARerunKeepsOrRemakesTheSheet) {
    write("s.toml", R"toml(
mesh = "sphere:8:16"
output = "p/{shininess}.png"
[options]
size = [24, 20]
[sweep]
shininess = [4, 64]
[sheet]
output = "sheets/shine.png"
label = "n = {shininess}"
)toml");
    std::string file = path("s.toml");
    std::string command = "batch " + quoted(file) + " -o " + quoted(path("out"));
    RunResult first = run(command);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    for (const char* name : {"out/p/4.png", "out/p/64.png", "out/sheets/shine.png"})
        EXPECT_TRUE(fs::exists(dir_ / name)) << name;
    std::string sheet = testing::slurp(dir_ / "out/sheets/shine.png");
    // A rerun skips every job and keeps the sheet; without the sheet it is made again from the
    // panel files, the same bytes.
    RunResult again = run(command);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.err.find("2 skipped"), std::string::npos) << again.err;
    EXPECT_NE(again.err.find("kept"), std::string::npos) << again.err;
    fs::remove(dir_ / "out/sheets/shine.png");
    RunResult remade = run(command);
    ASSERT_EQ(remade.exitCode, 0) << remade.err;
    EXPECT_NE(remade.err.find("2 skipped"), std::string::npos) << remade.err;
    EXPECT_EQ(testing::slurp(dir_ / "out/sheets/shine.png"), sheet);
}

TEST_F(ContactSheetTest, AFailedPanelMeansNoSheetAndShardsNeedATemplate) {
    write("bad.toml", R"toml(
mesh = ["sphere:8:16", "missing.obj"]
[options]
size = [24, 20]
[sheet]
)toml");
    RunResult bad = run("batch " + quoted(path("bad.toml")) + " -o " + quoted(path("out")));
    EXPECT_EQ(bad.exitCode, 3) << bad.err;
    EXPECT_NE(bad.err.find("missing.obj"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("sheet.png: not made: 1 of 2 panels failed"), std::string::npos)
        << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "out/sheet.png"));

    std::string file = sweepFile("[sweep]\nks = [0.2, 0.5]\n[sheet]\n");
    RunResult shard = run("batch " + quoted(file) + " --shard 0/2 -o " + quoted(path("o2")));
    EXPECT_EQ(shard.exitCode, 2) << shard.err;
    EXPECT_NE(shard.err.find("--shard: a contact sheet needs every panel"), std::string::npos)
        << shard.err;
}

TEST_F(ContactSheetTest, AGalleryFigureFileThroughShadelabBatchIsTheGallerysFigure) {
    // Figures 1-8 are data only: the sheet of `shadelab batch` is the gallery's PNG.
    std::string file = std::string(SHADELAB_SOURCE_DIR) + "/scenes/gallery/03_specular.sheet.toml";
    RunResult batch = run("batch " + quoted(file) + " -o " + quoted(path("out")));
    ASSERT_EQ(batch.exitCode, 0) << batch.err;
    GalleryOptions options;
    options.scenesDir = std::string(SHADELAB_SOURCE_DIR) + "/scenes/gallery";
    writePng(composeFigure(makeFigure("03_specular", options)), path("gallery.png"));
    EXPECT_EQ(testing::slurp(dir_ / "out/03_specular.png"), testing::slurp(dir_ / "gallery.png"));
}

TEST_F(ContactSheetTest, DefaultLabelsNameTheFlagAndValueOrTheFileLabel) {
    Figure f = figureOf(R"toml(
[views]
elevation = [20]
[sweep]
specular = [{ value = "phong", label = "Phong" }, "blinn"]
ks = [0.1, 0.5]
shininess = [8, 32]
[sheet]
)toml");
    // The last axis with several values is the columns, the one before the rows, the one
    // before that the sections; a single value (elevation) is left out.
    ASSERT_EQ(f.sections.size(), 2u);
    EXPECT_EQ(f.sections[0].heading, "Phong");
    EXPECT_EQ(f.sections[1].heading, "--specular blinn");
    EXPECT_EQ(f.sections[0].rowLabels, (std::vector<std::string>{"--ks 0.1", "--ks 0.5"}));
    EXPECT_EQ(labels(f.sections[0]), (std::vector<std::string>{"--shininess 8", "--shininess 32",
                                                               "--shininess 8", "--shininess 32"}));
    EXPECT_EQ(f.title, "s");

    // Templates: {axis} is the value's text, {axis.label} its label; {{ }} are braces.
    Figure t = figureOf(R"toml(
[sweep]
specular = [{ value = "phong", label = "Phong" }, "blinn"]
ks = [0.1, 0.5]
[sheet]
title = "T"
rows = "specular"
label = "{{k_s}} {ks}"
row_label = "{specular.label}\n({specular})"
)toml");
    ASSERT_EQ(t.sections.size(), 1u);
    EXPECT_EQ(t.sections[0].rowLabels,
              (std::vector<std::string>{"Phong\n(phong)", "blinn\n(blinn)"}));
    EXPECT_EQ(labels(t.sections[0]),
              (std::vector<std::string>{"{k_s} 0.1", "{k_s} 0.5", "{k_s} 0.1", "{k_s} 0.5"}));

    // columns = N: the panels in job order, N to a row, each labelled with every axis.
    Figure n = figureOf(R"toml(
[sweep]
ks = [0.1, 0.5]
shininess = [8, 32, 64]
[sheet]
columns = 4
row_labels = ["a", "b"]
)toml");
    ASSERT_EQ(n.sections.size(), 1u);
    EXPECT_EQ(n.sections[0].columns, 4);
    EXPECT_EQ(n.sections[0].panels.size(), 6u);
    EXPECT_EQ(n.sections[0].panels[3].label, "--ks 0.5\n--shininess 8");
    EXPECT_EQ(n.sections[0].rowLabels, (std::vector<std::string>{"a", "b"}));

    // A mesh shows its name; [[sheet.section]] splits the jobs in order.
    Figure m = figureOf(R"toml(
[sweep]
ks = [0.1, 0.5, 0.9]
[sheet]
[[sheet.section]]
heading = "first"
panels = 1
[[sheet.section]]
heading = "rest"
panels = 2
)toml");
    ASSERT_EQ(m.sections.size(), 2u);
    EXPECT_EQ(m.sections[1].heading, "rest");
    EXPECT_EQ(labels(m.sections[1]), (std::vector<std::string>{"--ks 0.5", "--ks 0.9"}));
    write("m.toml", "mesh = [\"sphere:8:16\", \"torus:1:0.3\"]\n[sheet]\n");
    Sweep meshes = loadSweep(path("m.toml"));
    Figure mf = sheetFigure(meshes, readSheet(meshes),
                            {filledImage(2, 2, {0, 0, 0}), filledImage(2, 2, {0, 0, 0})});
    EXPECT_EQ(labels(mf.sections[0]), (std::vector<std::string>{"sphere-8-16", "torus-1-0.3"}));
}

TEST_F(ContactSheetTest, BadSheetKeysAreRefusedNamingTheFileAndTheKey) {
    // The file: three lines of ContactSheetTest::sweepFile, then the text given.
    auto where = [&](const char* position) {
        return path("s.toml") + ":" + position + ": [sheet] ";
    };
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\ncolums = \"ks\"\n"),
              where("7:1") + "colums: unknown key (did you mean 'columns'?)");
    EXPECT_EQ(
        sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\nrows = \"kd\"\n"),
        where("7:1") + "rows: 'kd' is not a swept axis (did you mean 'ks'?) (the axes: mesh, ks)");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\nrows = \"ks\"\ncolumns = \"ks\"\n"),
              where("7:1") + "rows: axis 'ks' is placed twice");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\nlabel = \"{shininess}\"\n"),
              where("7:1") + "label: unknown field {shininess} (the axes: mesh, ks)");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\noutput = \"../up.png\"\n"),
              where("7:1") + "output: '../up.png' leaves the batch folder (give a relative path)");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\nsections_per_row = 0\n"),
              where("7:1") + "sections_per_row: expected a whole number from 1 to 100000");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\nrow_labels = [\"a\", \"b\"]\n"),
              where("7:1") + "row_labels: gives 2 labels for 1 row");
    EXPECT_EQ(sheetError("[sweep]\nka = [0, 1]\nkd = [0, 1]\nks = [0, 1]\nshininess = [1, 2]\n"
                         "[sheet]\n"),
              where("9:1") +
                  "columns: axis 'ka' has no place in the sheet: name it in columns, rows or "
                  "sections (a list of axes is allowed), or give columns = N");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\n[[sheet.section]]\npanels = 3\n"),
              where("7:1") + "section: the sections hold 3 panels, the sweep has 2 jobs");
    EXPECT_EQ(sheetError("[sweep]\nks = [0.1, 0.2]\n[sheet]\n[[sheet.section]]\npanel = 2\n"),
              where("8:1") + "section.panel: unknown key (did you mean 'panels'?)");
    std::string many = "[sweep]\nka = [";
    for (int i = 0; i < 65; ++i) many += std::to_string(i) + (i < 64 ? ", " : "]\nkd = [");
    for (int i = 0; i < 64; ++i) many += std::to_string(i) + (i < 63 ? ", " : "]\n[sheet]\n");
    EXPECT_EQ(sheetError(many), path("s.toml") +
                                    ":7:1: [sheet]: 4160 panels; a sheet holds at "
                                    "most 4096 (split the sweep, or drop the [sheet] "
                                    "and give output = \"...\")");
    // A list of axes is one place: the first varies slowest.
    EXPECT_EQ(sheetError("[sweep]\nka = [0, 1]\nkd = [0, 1]\nks = [0, 1]\nshininess = [1, 2]\n"
                         "[sheet]\nrows = [\"ka\", \"kd\"]\n"),
              "");
}

}  // namespace
}  // namespace shadelab
