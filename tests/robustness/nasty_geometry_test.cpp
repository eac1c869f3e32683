// Geometry that is legal but nasty, rendered by the real `shadelab render`: it must end with
// exit 0, no signal and no hang, count what it skipped, and draw exactly what the sound part of
// the input draws. (A NaN cannot reach an 8-bit PNG as such, so the checks are that images are
// what they should be: equal to the image without the nasty part, the background where
// nothing is visible, covered where everything is, and the same for any thread count.)
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "robustness/cli_process.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

using testing::CliRun;
using testing::runCli;
using testing::ScratchDir;

// The unit square in the plane z = 0, facing +Z, as two triangles: what the camera below sees.
constexpr const char* kSquare =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
    "f 1 2 3\nf 1 3 4\n";
// Looking at the square from +Z, with a light at the camera, on a small image.
const std::vector<std::string> kView = {"--eye",   "0,0,3",     "--target", "0,0,0",
                                        "--size",  "64x48",     "--light",  "position=0,0,3",
                                        "--stats", "--threads", "2"};

struct Counters {
    long in = -1, culled = -1, clipped = -1, outside = -1, skipped = -1;
};

// The --stats line "triangles: N in, N culled, N clipped, N outside, N skipped (non-finite)".
Counters countersOf(const std::string& err) {
    Counters c;
    std::size_t at = err.find("triangles: ");
    if (at != std::string::npos)
        std::sscanf(err.c_str() + at,
                    "triangles: %ld in, %ld culled, %ld clipped, %ld outside, %ld", &c.in,
                    &c.culled, &c.clipped, &c.outside, &c.skipped);
    return c;
}

class NastyGeometry : public ::testing::Test {
protected:
    ScratchDir scratch_{::testing::UnitTest::GetInstance()->current_test_info()->name()};

    // Renders with the given arguments to a new PNG; expects success and returns the image.
    Image render(std::vector<std::string> args, const std::string& png, CliRun* runOut = nullptr) {
        args.insert(args.begin(), "render");
        args.push_back("-o");
        args.push_back(scratch_.file(png));
        CliRun run = runCli(args, scratch_.path());
        EXPECT_TRUE(run.exited) << "signal " << run.signal << (run.hung ? " (hung)" : "");
        EXPECT_EQ(run.exitCode, 0) << run.err;
        if (runOut) *runOut = run;
        if (run.exitCode != 0) return {};
        return readPng(scratch_.file(png));
    }

    // Renders mesh text (an OBJ) with the standard view plus extra arguments.
    Image renderObj(const std::string& name, const std::string& obj, CliRun* run = nullptr,
                    std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {scratch_.write(name + ".obj", obj)};
        args.insert(args.end(), kView.begin(), kView.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return render(args, name + ".png", run);
    }

    // The same scene on one thread must give the same bytes.
    void expectSameOnOneThread(const std::string& name, std::vector<std::string> args,
                               const Image& expected) {
        for (std::string& a : args)
            if (a == "2") a = "1";  // --threads 2 -> --threads 1
        Image one = render(args, name + "_1.png");
        EXPECT_EQ(one.pixels, expected.pixels) << name << ": differs on one thread";
    }

    std::string square_ = kSquare;
};

int nonBackgroundPixels(const Image& image) {
    int n = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3)
        n += image.pixels[i] || image.pixels[i + 1] || image.pixels[i + 2];
    return n;
}

TEST_F(NastyGeometry, FacesWithNonFiniteCoordinatesAreSkippedCountedAndLeaveNoMark) {
    CliRun run;
    Image clean = renderObj("clean", square_);
    Image nasty = renderObj("nasty",
                            square_ +
                                "v nan 0 0\nv 0 inf 0\nv 0 0 -inf\nv 0.5 0.5 1e39\n"
                                "f 1 2 5\nf 6 2 3\nf 7 3 4\nf 1 8 3\n",
                            &run);
    Counters c = countersOf(run.err);
    EXPECT_EQ(c.in, 6);
    EXPECT_EQ(c.skipped, 4) << run.err;  // 1e39 is beyond float range: infinite
    EXPECT_EQ(nasty.pixels, clean.pixels);
    EXPECT_GT(nonBackgroundPixels(clean), 64 * 48 / 4);
}

TEST_F(NastyGeometry, ZeroAreaSliverAndCoincidentTrianglesDrawNothingExtra) {
    CliRun run;
    Image clean = renderObj("clean", square_);
    // In front of the square: three equal corners, three collinear ones, a sliver a ten-
    // millionth high, two corners at the same place (vertices 5 and 6 coincide).
    Image nasty = renderObj("nasty",
                            square_ +
                                "v 0.2 0.2 0.5\nv 0.2 0.2 0.5\nv 0.6 0.2 0.5\nv 0.4 0.2 0.5\n"
                                "v -0.8 0.3 0.5\nv 0.8 0.3 0.5\nv 0 0.3000001 0.5\n"
                                "f 5 5 5\nf 5 6 7\nf 5 8 7\nf 9 10 11\nf 5 6 6\n",
                            &run);
    EXPECT_EQ(countersOf(run.err).in, 7);
    EXPECT_EQ(nasty.pixels, clean.pixels);
    for (const char* shading : {"flat", "gouraud", "phong"})
        for (const char* normals : {"mean", "area", "angle"}) {
            Image again = renderObj("again", square_ + "v 0 0 0.5\nf 5 5 5\nf 1 5 5\n", nullptr,
                                    {"--shading", shading, "--normals", normals, "--crease", "30"});
            EXPECT_EQ(nonBackgroundPixels(again), nonBackgroundPixels(clean)) << shading;
        }
}

TEST_F(NastyGeometry, ZeroLengthNormalsInTheFileFallBackToComputedOnes) {
    Image computed = renderObj("computed", square_, nullptr, {"--shading", "gouraud"});
    Image zero = renderObj("zero",
                           "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 0\n"
                           "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n",
                           nullptr, {"--shading", "gouraud"});
    EXPECT_EQ(zero.pixels, computed.pixels);
    EXPECT_GT(nonBackgroundPixels(zero), 0);
}

TEST_F(NastyGeometry, CoordinatesOf1e30RenderFramedOrThrough) {
    const std::string huge =
        "v -1e30 -1e30 -1e30\nv 1e30 -1e30 -1e30\nv 0 1e30 -1e30\nv 0 0 1e30\n"
        "f 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    // Framed automatically: renders, the same on any thread count. (What it shows is up to
    // the renderer's framing, which squares distances: beyond 1e19 it frames a unit sphere.)
    std::vector<std::string> framed = {scratch_.write("huge.obj", huge), "--size", "64x48",
                                       "--threads", "2"};
    Image image = render(framed, "framed.png");
    expectSameOnOneThread("framed", framed, image);
    // Seen from 5e30 away: the faces are drawn (the projection used to overflow for such near
    // and far planes, and skip every face as non-finite).
    std::vector<std::string> outside = {scratch_.file("huge.obj"),
                                        "--eye",
                                        "0,0,5e30",
                                        "--target",
                                        "0,0,0",
                                        "--near",
                                        "1e29",
                                        "--far",
                                        "1e31",
                                        "--size",
                                        "64x48",
                                        "--threads",
                                        "2"};
    image = render(outside, "outside.png");
    EXPECT_GT(nonBackgroundPixels(image), 64 * 48 / 20);
    expectSameOnOneThread("outside", outside, image);
    // Seen from the origin, which is inside the tetrahedron: every pixel is a face.
    Image inside = render({scratch_.file("huge.obj"), "--eye", "0,0,0", "--target", "0,0,-1",
                           "--near", "1e26", "--far", "1e31", "--size", "64x48"},
                          "inside.png");
    EXPECT_EQ(nonBackgroundPixels(inside), 64 * 48);
}

TEST_F(NastyGeometry, TrianglesWhollyBehindTheCameraAreCountedOutside) {
    CliRun run;
    Image image = renderObj("behind",
                            "v -1 -1 5\nv 1 -1 5\nv 0 1 5\nv -1 -1 4\nv 1 -1 4\nv 0 1 4\n"
                            "f 1 2 3\nf 4 5 6\n",
                            &run);
    EXPECT_EQ(countersOf(run.err).outside, 2) << run.err;
    EXPECT_EQ(nonBackgroundPixels(image), 0);
}

TEST_F(NastyGeometry, ATriangleCrossingTheNearPlaneIsClippedAndDrawn) {
    CliRun run;
    // A floor from behind the camera (z = 10) to far in front (z = -50).
    std::vector<std::string> args = {
        scratch_.write("floor.obj", "v -5 -1 10\nv 5 -1 10\nv 0 -1 -50\nf 1 2 3\n"),
        "--eye",
        "0,0,3",
        "--target",
        "0,0,0",
        "--size",
        "64x48",
        "--stats",
        "--threads",
        "2"};
    Image image = render(args, "floor.png", &run);
    EXPECT_EQ(countersOf(run.err).clipped, 1) << run.err;
    EXPECT_GT(nonBackgroundPixels(image), 64 * 48 / 8);
    expectSameOnOneThread("floor", args, image);
}

TEST_F(NastyGeometry, ACameraInsideAClosedMeshSeesItAllAround) {
    Image image = render(
        {"cube", "--eye", "0.1,0.2,0.3", "--target", "1,0.2,0.3", "--size", "64x48"}, "inside.png");
    EXPECT_EQ(nonBackgroundPixels(image), 64 * 48);
}

TEST_F(NastyGeometry, ATriangleThousandsOfTimesLargerThanTheScreenCoversIt) {
    std::vector<std::string> args = {
        scratch_.write("big.obj", "v -1e4 -1e4 0\nv 1e4 -1e4 0\nv 0 1e4 0\nf 1 2 3\n")};
    args.insert(args.end(), kView.begin(), kView.end());
    args.insert(args.end(), {"--shading", "flat", "--light", "type=directional direction=0,0,-1"});
    Image image = render(args, "big.png");
    EXPECT_EQ(nonBackgroundPixels(image), 64 * 48);
    // Flat, lit head-on by a directional light: one colour everywhere.
    for (std::size_t i = 3; i < image.pixels.size(); ++i)
        ASSERT_EQ(image.pixels[i], image.pixels[i % 3]) << "pixel " << i / 3;
    expectSameOnOneThread("big", args, image);
}

TEST_F(NastyGeometry, ThousandsOfLightsFromASceneFileRender) {
    std::string scene = "[output]\nsize = [32, 24]\n[render]\nthreads = 2\n";
    for (int i = 0; i < 3000; ++i)
        scene += "[[light]]\nposition = [" + std::to_string(i % 17 - 8) + ", " +
                 std::to_string(i % 5) + ", 4]\nintensity = 0.001\n";
    scene += "[[object]]\nmesh = \"sphere:8:16\"\n";
    Image image = render({"--scene", scratch_.write("lights.toml", scene)}, "lights.png");
    EXPECT_GT(nonBackgroundPixels(image), 32 * 24 / 4);
    Image one = render({"--scene", scratch_.file("lights.toml"), "--threads", "1"}, "one.png");
    EXPECT_EQ(one.pixels, image.pixels);
}

TEST_F(NastyGeometry, DegenerateCamerasAreRefusedWithAUsageErrorAndAMessage) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--eye", "0,0,5", "--target", "0,0,5"}, "eye and target are the same point"},
        {{"--eye", "0,0,5", "--target", "0,0,0", "--up", "0,0,1"},
         "up is parallel to the view direction"},
        {{"--eye", "0,0,5", "--target", "0,0,0", "--up", "0,0,0"}, "up must not be the zero"},
        {{"--fov", "0"}, "--fov"},
        {{"--fov", "180"}, "--fov"},
        {{"--eye", "0,0,5", "--near", "-1"}, "--near"},
        {{"--eye", "0,0,5", "--near", "2", "--far", "1"}, "far must be greater than near"},
    };
    for (const auto& [flags, message] : cases) {
        std::vector<std::string> args = {"render", "cube", "-o", scratch_.file("a.png")};
        args.insert(args.end(), flags.begin(), flags.end());
        CliRun run = runCli(args, scratch_.path());
        EXPECT_EQ(run.exitCode, 2) << flags[0] << ": " << run.err;
        EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
        EXPECT_FALSE(std::filesystem::exists(scratch_.file("a.png")));
    }
}

}  // namespace
}  // namespace shadelab
