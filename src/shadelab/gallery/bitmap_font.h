// A 5x7 bitmap font for printable ASCII, drawn into an Image for the gallery's titles, labels and
// plot axes. Each glyph sits in a 6x9 cell (one column and two rows of spacing), times scale.
#pragma once

#include <string_view>

#include "shadelab/core/vec_math.h"
#include "shadelab/image/image.h"

namespace shadelab {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kCellWidth = 6, kCellHeight = 9;

// Rows of a glyph, top first; bit 4 is the leftmost column. Characters outside 32..126 draw '?'.
const unsigned char* glyphRows(char c);

// Size in pixels of text drawn at scale: the widest line times kCellWidth, the line count times
// kCellHeight ('\n' starts a new line), both times scale. The last column and rows of spacing
// are included.
int textWidth(std::string_view text, int scale);
int textHeight(std::string_view text, int scale);

// Draws text with its top-left corner at pixel (x, y); pixels outside the image are skipped.
// colour is linear RGB in [0, 1].
void drawText(Image& image, int x, int y, std::string_view text, Vec3 colour, int scale);

}  // namespace shadelab
