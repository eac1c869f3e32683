// The bitmap font and the figure layout.
#include <gtest/gtest.h>

#include "shadelab/gallery/bitmap_font.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/gallery/figure.h"

namespace shadelab {
namespace {

TEST(BitmapFont, EveryPrintableCharacterButSpaceHasInk) {
    for (int c = 33; c < 127; ++c) {
        const unsigned char* rows = glyphRows(static_cast<char>(c));
        int ink = 0;
        for (int r = 0; r < kGlyphHeight; ++r) ink |= rows[r];
        EXPECT_NE(ink, 0) << "character " << c;
        EXPECT_EQ(ink & ~0x1F, 0) << "character " << c << " is wider than 5 columns";
    }
}

TEST(BitmapFont, TextSizeCountsCellsPerLine) {
    EXPECT_EQ(textWidth("abc", 2), 3 * kCellWidth * 2);
    EXPECT_EQ(textWidth("ab\nabcd", 1), 4 * kCellWidth);
    EXPECT_EQ(textHeight("ab\nabcd", 2), 2 * kCellHeight * 2);
}

TEST(BitmapFont, DrawsInsideTheTextBoxOnly) {
    Image image = filledImage(40, 30, {0, 0, 0});
    drawText(image, 5, 4, "Hg", {1, 1, 1}, 2);
    int inside = 0, outside = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            bool lit = image.at(x, y)[0] == 255;
            bool inBox =
                x >= 5 && x < 5 + textWidth("Hg", 2) && y >= 4 && y < 4 + textHeight("Hg", 2);
            (inBox ? inside : outside) += lit;
        }
    EXPECT_GT(inside, 20);
    EXPECT_EQ(outside, 0);
}

TEST(FigureLayout, PanelsAndLabelsFitTheComposedImage) {
    Figure f;
    f.title = "t";
    FigureSection s;
    s.columns = 2;
    s.rowLabels = {"row"};
    s.panels = {{filledImage(50, 40, {1, 0, 0}), "a"}, {filledImage(50, 40, {0, 1, 0}), "b"}};
    f.sections = {s};
    Image image = composeFigure(f);
    EXPECT_GE(image.width, 100 + textWidth("row", 2));
    EXPECT_GE(image.height, 40 + textHeight("a", 2) + textHeight("t", 2));
    EXPECT_EQ(findPanel(f, 0, "b").image.width, 50);
}

}  // namespace
}  // namespace shadelab
