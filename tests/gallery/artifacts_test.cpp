// Figures 9, 11 and 12 (Mach bands, T-junctions, vertex normals), the generated mesh files
// they use, and the command-line side: `mesh check`, `mesh repair`, `render --show-tjunctions`
// and `gallery`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gallery/gallery_test_support.h"
#include "shadelab/gallery/gallery_meshes.h"
#include "shadelab/gallery/plot.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_writer.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::expectFigureMatchesGolden;
using testing::galleryOptions;

const Image& panel(const Figure& f, int section, int index) {
    return f.sections.at(section).panels.at(index).image;
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(GalleryMeshes, StoredFilesAreTheGeneratorsOutput) {
    for (const GalleryMeshFile& m : galleryMeshFiles()) {
        fs::path path = fs::path(galleryOptions().scenesDir) / m.file;
        std::string text = formatObj(m.mesh, m.comment);
        if (std::getenv("SHADELAB_UPDATE_GOLDEN")) {
            std::ofstream(path, std::ios::binary) << text;
            continue;
        }
        EXPECT_EQ(slurp(path), text) << path << " differs from its generator";
    }
}

TEST(GalleryMeshes, TheTJunctionMeshHasExactlyItsThreeTJunctions) {
    MeshReport r = checkMesh(makeTJunctionMesh());
    ASSERT_EQ(r.tJunctions.size(), 3u);
    for (const TJunction& t : r.tJunctions) EXPECT_EQ(makeTJunctionMesh().positions[t.vertex].x, 0);
    // Both are open surfaces by design.
    EXPECT_TRUE(checkMesh(makeMachFacets(), {.allowOpen = true}).clean());
    EXPECT_TRUE(checkMesh(makeCorrugatedSheet(true), {.allowOpen = true}).clean());
}

TEST(GalleryFigures, FlatShadingStepsAndThePerceivedCurveOvershootsAtEveryEdge) {
    Figure f = makeFigure("09_mach_bands", galleryOptions());
    expectFigureMatchesGolden(f);
    const Image& flat = panel(f, 0, 0);
    const Image& gouraud = panel(f, 0, 2);
    IntensityProfile pf = measureProfile(flat, flat.height / 2, 2);
    IntensityProfile pg = measureProfile(gouraud, gouraud.height / 2, 2);
    ASSERT_GT(pf.real.size(), 100u);
    int steps = 0;
    float largestFlatJump = 0, largestGouraudJump = 0;
    for (std::size_t i = 1; i < pf.real.size(); ++i) {
        float jump = std::fabs(pf.real[i] - pf.real[i - 1]);
        largestFlatJump = std::max(largestFlatJump, jump);
        if (jump >= 4) {
            ++steps;
            // Lateral inhibition: past the edge the perceived curve leaves the real one, above
            // it on the bright side and below it on the dark side.
            std::size_t bright = pf.real[i] > pf.real[i - 1] ? i : i - 1;
            std::size_t dark = bright == i ? i - 1 : i;
            EXPECT_GT(pf.perceived[bright] - pf.real[bright], 1.5f) << "edge at " << i;
            EXPECT_LT(pf.perceived[dark] - pf.real[dark], -1.5f) << "edge at " << i;
        } else {
            EXPECT_LE(jump, 1.0f) << "flat shading is constant within a facet (" << i << ")";
        }
    }
    EXPECT_GE(steps, 5) << "visible facet edges";
    for (std::size_t i = 1; i < pg.real.size(); ++i)
        largestGouraudJump = std::max(largestGouraudJump, std::fabs(pg.real[i] - pg.real[i - 1]));
    EXPECT_LE(largestGouraudJump, 3.0f) << "Gouraud is continuous";
    EXPECT_GT(largestFlatJump, 3 * largestGouraudJump);
}

// The largest colour jump between the two pixel columns either side of x = 0 of the
// T-junction mesh, over the rows of its edge (away from the corners).
float seamJump(const Image& image, const Camera& camera) {
    PixelPoint top = projectToPixel(camera, image.width, image.height, {0, 0.9f, 0});
    PixelPoint bottom = projectToPixel(camera, image.width, image.height, {0, -0.9f, 0});
    int x = static_cast<int>(std::lround(top.x));  // pixel centres x - 0.5 and x + 0.5
    float worst = 0;
    for (int y = static_cast<int>(top.y); y <= static_cast<int>(bottom.y); ++y)
        worst = std::max(worst, std::fabs(pixelGrey(image, x, y) - pixelGrey(image, x - 1, y)));
    return worst;
}

// The same measure one column further right, inside the right half: the ordinary change
// between neighbouring columns there.
float neighbourJump(const Image& image, const Camera& camera) {
    PixelPoint top = projectToPixel(camera, image.width, image.height, {0, 0.9f, 0});
    PixelPoint bottom = projectToPixel(camera, image.width, image.height, {0, -0.9f, 0});
    int x = static_cast<int>(std::lround(top.x)) + 1;
    float worst = 0;
    for (int y = static_cast<int>(top.y); y <= static_cast<int>(bottom.y); ++y)
        worst = std::max(worst, std::fabs(pixelGrey(image, x, y) - pixelGrey(image, x - 1, y)));
    return worst;
}

TEST(GalleryFigures, TheTJunctionSeamDisappearsAfterRepair) {
    GalleryOptions options = galleryOptions();
    Figure f = makeFigure("11_tjunction", options);
    expectFigureMatchesGolden(f);
    Camera camera = *loadSceneFile(options.scenesDir + "/" + f.sceneFile).camera;
    float before = seamJump(panel(f, 0, 0), camera);
    float after = seamJump(panel(f, 0, 3), camera);
    float ordinary = neighbourJump(panel(f, 0, 3), camera);
    EXPECT_GT(before, 40.0f);
    EXPECT_LE(after, ordinary + 2.0f) << "after repair the edge is like any other column";
    EXPECT_LT(after, before / 4);
}

TEST(GalleryFigures, AveragedNormalsFlattenTheCorrugationAndSubdivisionRestoresIt) {
    Figure f = makeFigure("12_vertex_normals", galleryOptions());
    expectFigureMatchesGolden(f);
    // Variation of grey along the middle row over the sheet: facets (flat shading) and the
    // subdivided sheet vary strongly between ridges and valleys, the averaged one hardly.
    auto rowVariation = [](const Image& image) {
        IntensityProfile p = measureProfile(image, image.height / 2, 6);
        float total = 0;
        for (std::size_t i = 1; i < p.real.size(); ++i)
            total += std::fabs(p.real[i] - p.real[i - 1]);
        return total;
    };
    float facets = rowVariation(panel(f, 0, 0));
    float averaged = rowVariation(panel(f, 0, 1));
    float subdivided = rowVariation(panel(f, 0, 2));
    EXPECT_LT(averaged * 3, facets) << averaged << " " << facets;
    EXPECT_LT(averaged * 2, subdivided) << averaged << " " << subdivided;
}

TEST(GalleryFigures, AreaWeightingErrsMostAndAngleWeightingWinsAtTheFans) {
    Figure f = makeFigure("12_vertex_normals", galleryOptions());
    ASSERT_EQ(f.sections.size(), 3u);
    ASSERT_EQ(f.sections[2].panels.size(), 8u);
    TriangleMesh cap = makeIrregularCap();
    EXPECT_TRUE(checkMesh(cap, {.allowOpen = true}).clean());  // a cap is open
    NormalErrors mean = capNormalErrors(cap, NormalMethod::Mean);
    NormalErrors area = capNormalErrors(cap, NormalMethod::Area);
    NormalErrors angle = capNormalErrors(cap, NormalMethod::Angle);
    // The labels under the error maps print these numbers.
    auto label = [](const NormalErrors& e) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "mean %.2f\nmax  %.2f", e.meanDeg, e.maxDeg);
        return std::string(buffer);
    };
    EXPECT_EQ(f.sections[2].panels[4].label, label(mean));
    EXPECT_EQ(f.sections[2].panels[5].label, label(area));
    EXPECT_EQ(f.sections[2].panels[6].label, label(angle));
    // Area weighting errs most on average, by at least half a degree.
    EXPECT_GT(area.meanDeg, mean.meanDeg + 0.5) << area.meanDeg << " " << mean.meanDeg;
    EXPECT_GT(area.meanDeg, angle.meanDeg + 0.5) << area.meanDeg << " " << angle.meanDeg;
    // Over all interior vertices mean and angle weighting are within half a degree, and every
    // method stays within a few degrees on average.
    EXPECT_NEAR(mean.meanDeg, angle.meanDeg, 0.5);
    for (const NormalErrors* e : {&mean, &area, &angle}) {
        EXPECT_LT(e->meanDeg, 4.0);
        EXPECT_LT(e->maxDeg, 15.0);
    }
    // At the grid vertices (the fans' apexes and the cells' corners) angle weighting beats mean
    // weighting by at least half a degree; its maximum is at an obtuse corner of a rim point.
    double gridMean = 0, gridAngle = 0;
    int grid = 0;
    const std::size_t gridVertices = 9 * 8;  // the first positions: the cell corners
    for (std::size_t v = 0; v < gridVertices; ++v) {
        if (!mean.interior[v]) continue;
        gridMean += static_cast<double>(mean.degrees[v]);
        gridAngle += static_cast<double>(angle.degrees[v]);
        ++grid;
    }
    ASSERT_EQ(grid, 42);
    EXPECT_LT(gridAngle / grid + 0.5, gridMean / grid)
        << gridAngle / grid << " " << gridMean / grid;
    EXPECT_GT(angle.maxDeg, mean.maxDeg);
    double gridAngleMax = 0;
    for (std::size_t v = 0; v < gridVertices; ++v)
        if (angle.interior[v])
            gridAngleMax = std::max(gridAngleMax, static_cast<double>(angle.degrees[v]));
    EXPECT_LT(gridAngleMax, angle.maxDeg);
}

// --- the command line ---------------------------------------------------------------------

struct CliRun {
    int exitCode = 0;
    std::string out, err;
};

CliRun runCli(const std::string& args) {
    // One folder per test: CTest runs the tests in parallel processes.
    fs::path dir = fs::path(::testing::TempDir()) /
                   (std::string("shadelab_cli_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    std::string command = std::string("'") + SHADELAB_CLI_PATH + "' " + args + " > '" +
                          (dir / "out").string() + "' 2> '" + (dir / "err").string() + "'";
    int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, slurp(dir / "out"), slurp(dir / "err")};
}

std::string tjunctionObj() { return galleryOptions().scenesDir + "/meshes/tjunction.obj"; }

TEST(MeshCommand, CheckListsTheTJunctionsWithPositions) {
    CliRun r = runCli("mesh check '" + tjunctionObj() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("T-junctions: 3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(0, 0, 0) on edge 1-2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vertices: 14"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bounds: (-1, -1, 0) to (1, 1, 0)"), std::string::npos) << r.out;
    EXPECT_EQ(runCli("mesh check '" + tjunctionObj() + "' --strict").exitCode, 6);
    CliRun clean = runCli("mesh check sphere:8:16 --strict");
    EXPECT_EQ(clean.exitCode, 0) << clean.out;
    EXPECT_NE(clean.out.find("no problems found"), std::string::npos);
    EXPECT_EQ(runCli("mesh check").exitCode, 2);
    EXPECT_EQ(runCli("mesh check /no/such.obj").exitCode, 3);
}

TEST(MeshCommand, HolesAreAProblemUnlessOpenSurfacesAreAllowed) {
    const std::string holed = "/usr/share/assimp/models/STL/sphereWithHole.stl";
    if (!fs::exists(holed)) GTEST_SKIP() << holed << " not installed (assimp-testmodels)";
    CliRun r = runCli("mesh check '" + holed + "' --strict");
    EXPECT_EQ(r.exitCode, 6) << r.out;
    EXPECT_NE(r.out.find("boundary edges: 9\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the surface is open (9 boundary edges)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("no problems found"), std::string::npos) << r.out;
    r = runCli("mesh check '" + holed + "' --strict --allow-open");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("no problems found"), std::string::npos) << r.out;
    // The plane primitive is open by design; the flat sheet of T-junctions is not accepted
    // as open for its T-junctions.
    r = runCli("mesh check plane:4 --strict");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(runCli("mesh check '" + tjunctionObj() + "' --strict --allow-open").exitCode, 6);
}

TEST(MeshCommand, RepairWritesAMeshThatPassesCheck) {
    fs::path out = fs::path(::testing::TempDir()) / "repaired_tjunction.ply";
    fs::remove(out);
    CliRun r = runCli("mesh repair '" + tjunctionObj() + "' -o '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("split T-junctions: 3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("after repair: 12 vertices"), std::string::npos) << r.out;
    // The T-junction mesh is a flat open sheet: repair does not close it.
    MeshReport after = checkMesh(loadMesh(out.string()), {.allowOpen = true});
    EXPECT_TRUE(after.clean());
    CliRun again = runCli("mesh check '" + out.string() + "' --strict --allow-open");
    EXPECT_EQ(again.exitCode, 0) << again.out;
    EXPECT_EQ(runCli("mesh repair '" + tjunctionObj() + "' -o x.stl").exitCode, 2);
    EXPECT_EQ(runCli("mesh repair '" + tjunctionObj() + "' -o '" + tjunctionObj() + "'").exitCode,
              2);
}

TEST(RenderCommand, ShowTJunctionsMarksThem) {
    fs::path out = fs::path(::testing::TempDir()) / "tjunctions_marked.png";
    std::string scene = galleryOptions().scenesDir + "/11_tjunction.toml";
    CliRun r = runCli("render --scene '" + scene + "' --show-tjunctions -o '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("T-junctions marked: 3"), std::string::npos) << r.err;
    // The marker colour (magenta) appears at the middle T-junction's pixel.
    Image image = readPng(out.string());
    Camera camera = *loadSceneFile(scene).camera;
    PixelPoint p = projectToPixel(camera, image.width, image.height, {0, 0, 0});
    const std::uint8_t* centre = image.at(static_cast<int>(p.x), static_cast<int>(p.y));
    EXPECT_EQ(centre[0], 255);
    EXPECT_LT(centre[1], 60);
}

TEST(GalleryCommand, WritesTheFiguresAndAnIndex) {
    fs::path dir = fs::path(::testing::TempDir()) / "gallery_cli";
    fs::remove_all(dir);
    CliRun r = runCli("gallery -o '" + dir.string() + "' --only 01_");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "01_diffuse.png"));
    std::string html = slurp(dir / "index.html");
    EXPECT_NE(html.find("src=\"01_diffuse.png\""), std::string::npos);
    EXPECT_EQ(runCli("gallery").exitCode, 2);
    EXPECT_EQ(runCli("gallery -o '" + dir.string() + "' --only nothing").exitCode, 2);
}

TEST(GalleryCommand, AnOnlyThatMatchesNothingWritesNothing) {
    fs::path dir = fs::path(::testing::TempDir()) / "gallery_only_nothing";
    fs::remove_all(dir);
    CliRun r = runCli("gallery -o '" + dir.string() + "' --only zzz");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no figure matches 'zzz'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir));
    fs::create_directories(dir);
    EXPECT_EQ(runCli("gallery -o '" + dir.string() + "' --only zzz").exitCode, 2);
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab
