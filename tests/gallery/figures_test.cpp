// Each figure of the gallery: its composed image matches the stored golden figure, and the
// effect the figure is about holds in numbers on its panels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "gallery/gallery_test_support.h"
#include "shadelab/gallery/gallery_writer.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/scene/scene_file.h"

namespace shadelab {
namespace {

using testing::countAbove;
using testing::expectFigureMatchesGolden;
using testing::galleryOptions;
using testing::meanGrey;
using testing::peak;

const Image& panel(const Figure& f, int section, int index) {
    return f.sections.at(section).panels.at(index).image;
}

TEST(GalleryFigures, EveryFigureSceneFileRendersWithShadelabRender) {
    for (const FigureSpec& spec : galleryFigures(galleryOptions().scenesDir)) {
        Figure f = spec.make(galleryOptions());
        std::string path = galleryOptions().scenesDir + "/" + f.sceneFile;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_NO_THROW(loadSceneFile(path)) << path;
        EXPECT_FALSE(f.caption.empty()) << spec.name;
    }
}

TEST(GalleryFigures, DiffusePeakScalesWithKd) {
    Figure f = makeFigure("01_diffuse", galleryOptions());
    expectFigureMatchesGolden(f);
    const float kd[] = {0.4f, 0.55f, 0.7f, 0.85f, 1.0f};
    for (int i = 0; i < 5; ++i) {
        // A white light, a white sphere, no ambient: the brightest pixel is 255 k_d (N.L = 1).
        EXPECT_NEAR(peak(panel(f, 0, i)), 255.0f * kd[i], 3.0f) << "k_d " << kd[i];
        // Where N.L <= 0 only the black of no ambient remains.
        EXPECT_EQ(panel(f, 0, i).at(130, 120)[0], 0) << "k_d " << kd[i];
    }
}

TEST(GalleryFigures, AmbientLiftsTheUnlitSideByKa) {
    Figure f = makeFigure("02_ambient_diffuse", galleryOptions());
    expectFigureMatchesGolden(f);
    const float ka[] = {0.0f, 0.15f, 0.3f, 0.45f, 0.6f};
    for (int i = 0; i < 5; ++i) {
        // The right of the sphere faces away from the light: I = I_a k_a exactly.
        EXPECT_NEAR(pixelGrey(panel(f, 0, i), 125, 80), 255.0f * ka[i], 1.0f) << "k_a " << ka[i];
    }
}

TEST(GalleryFigures, SpecularSharpensWithNAndBlinnIsWider) {
    Figure f = makeFigure("03_specular", galleryOptions());
    expectFigureMatchesGolden(f);
    // Row 2 is k_s = 0.5; the blue channel is almost all specular (O_d is red).
    int previousPhong = 1 << 30;
    for (int n = 0; n < 5; ++n) {
        int phong = countAbove(panel(f, 0, 10 + n), 2, 60);
        int blinn = countAbove(panel(f, 1, 10 + n), 2, 60);
        EXPECT_LT(phong, previousPhong) << "the Phong highlight shrinks as n grows";
        EXPECT_GT(blinn, phong) << "N.H^n is wider than R.V^n at the same n (column " << n << ")";
        previousPhong = phong;
    }
    // At n = 10 the highlight brightens with k_s.
    EXPECT_LT(peak(panel(f, 0, 2), 2), peak(panel(f, 0, 7), 2));
    EXPECT_LT(peak(panel(f, 0, 7), 2), peak(panel(f, 0, 12), 2));
}

TEST(GalleryFigures, AttenuationDarkensWithDistanceExceptForConstant) {
    Figure f = makeFigure("04_attenuation", galleryOptions());
    expectFigureMatchesGolden(f);
    float first = peak(panel(f, 0, 0));
    for (int i = 1; i < 5; ++i)
        EXPECT_NEAR(peak(panel(f, 0, i)), first, 8.0f) << "(1, 0, 0) does not attenuate";
    for (int row = 1; row < 4; ++row) {
        for (int i = 1; i < 5; ++i)
            EXPECT_LT(peak(panel(f, 0, row * 5 + i)), peak(panel(f, 0, row * 5 + i - 1)))
                << "row " << row << " column " << i;
    }
    // Inverse square: at d = 8 far darker than at d = 2 (f_att 1/12 against 1 at the surface).
    EXPECT_LT(peak(panel(f, 0, 14)), 0.15f * peak(panel(f, 0, 10)));
}

TEST(GalleryFigures, AmbientAloneIsOneFlatColourAndEachTermAddsLight) {
    Figure f = makeFigure("05_terms", galleryOptions());
    if (std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"))
        expectFigureMatchesGolden(f);
    std::set<int> colours;
    const Image& ambient = panel(f, 0, 0);
    for (int y = 0; y < ambient.height; ++y)
        for (int x = 0; x < ambient.width; ++x) {
            const std::uint8_t* p = ambient.at(x, y);
            colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        }
    EXPECT_EQ(colours.size(), 2u) << "background and the one ambient colour";
    EXPECT_LT(meanGrey(panel(f, 0, 0)), meanGrey(panel(f, 0, 1)));
    EXPECT_LT(meanGrey(panel(f, 0, 1)), meanGrey(panel(f, 0, 2)));
}

TEST(GalleryFigures, LightsAddUp) {
    Figure f = makeFigure("06_coloured_lights", galleryOptions());
    expectFigureMatchesGolden(f);
    const Image& all = panel(f, 0, 0);
    int worst = 0;
    for (int y = 0; y < all.height; ++y)
        for (int x = 0; x < all.width; ++x)
            for (int c = 0; c < 3; ++c) {
                int sum = 0;
                for (int i = 0; i < 4; ++i) sum += panel(f, 1, i).at(x, y)[c];
                worst = std::max(worst, std::abs(sum - all.at(x, y)[c]));
            }
    // Each of the five images rounds to 8 bits once.
    EXPECT_LE(worst, 2);
    EXPECT_GT(peak(panel(f, 1, 1), 0), 100) << "the red light alone is visible";
    EXPECT_EQ(peak(panel(f, 1, 1), 1), 0) << "and adds no green";
}

TEST(GalleryFigures, GouraudApproachesPhongOnTheFineSphere) {
    Figure f = makeFigure("07_shading_methods", galleryOptions());
    expectFigureMatchesGolden(f);
    double coarse = compareImages(panel(f, 0, 1), panel(f, 0, 2)).psnrDb;
    double fine = compareImages(panel(f, 0, 4), panel(f, 0, 5)).psnrDb;
    EXPECT_GT(fine, coarse + 5.0) << "coarse " << coarse << " dB, fine " << fine << " dB";
    // Flat shading: one colour per visible face.
    std::set<int> colours;
    const Image& flat = panel(f, 0, 0);
    for (int y = 0; y < flat.height; ++y)
        for (int x = 0; x < flat.width; ++x) {
            const std::uint8_t* p = flat.at(x, y);
            colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        }
    EXPECT_LT(colours.size(), 80u);
}

TEST(GalleryFigures, GouraudMissesTheHighlightInsideATriangleAndSpreadsTheOneOnAVertex) {
    GalleryOptions options = galleryOptions();
    Figure f = makeFigure("08_gouraud_highlight", options);
    expectFigureMatchesGolden(f);
    Scene scene = loadSceneFile(options.scenesDir + "/" + f.sceneFile);
    // The highlight of the second row falls at the centroid (2/3, 1/3, 0) of a triangle.
    PixelPoint c = projectToPixel(*scene.camera, scene.options.width, scene.options.height,
                                  {2.0f / 3.0f, 1.0f / 3.0f, 0});
    int x = static_cast<int>(c.x), y = static_cast<int>(c.y);
    float gouraud = peak(panel(f, 0, 2), -1, x - 6, y - 6, x + 6, y + 6);
    float phong = peak(panel(f, 0, 3), -1, x - 6, y - 6, x + 6, y + 6);
    EXPECT_GT(phong - gouraud, 100.0f) << "Phong " << phong << ", Gouraud " << gouraud;
    // On the vertex, Gouraud spreads the highlight over its six triangles: far more bright
    // pixels than Phong's round highlight.
    int spread = countAbove(panel(f, 0, 0), 0, 120);
    int round = countAbove(panel(f, 0, 1), 0, 120);
    EXPECT_GT(spread, 3 * round) << "Gouraud " << spread << ", Phong " << round;
}

TEST(GalleryFigures, ScreenInterpolationDiffersOnlyOnTheRecedingPlane) {
    Figure f = makeFigure("10_interpolation", galleryOptions());
    expectFigureMatchesGolden(f);
    ImageDifference receding = compareImages(panel(f, 0, 0), panel(f, 0, 1));
    ImageDifference facing = compareImages(panel(f, 0, 3), panel(f, 0, 4));
    EXPECT_GE(receding.maxChannelDifference, 60);
    EXPECT_GT(receding.fractionOverThreshold, 0.2);
    EXPECT_LE(facing.maxChannelDifference, 1) << "equal w: the weights agree to rounding";
}

TEST(GalleryIndex, LinksEveryFigureRelativelyWithItsCaption) {
    std::string html = galleryIndexHtml({{"01_x", "T <1>", "cap & more", "01_x.toml"}}, "");
    EXPECT_NE(html.find("<img src=\"01_x.png\""), std::string::npos);
    EXPECT_NE(html.find("T &lt;1&gt;"), std::string::npos);
    EXPECT_NE(html.find("cap &amp; more"), std::string::npos);
    EXPECT_NE(html.find("scenes/gallery/01_x.toml"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
