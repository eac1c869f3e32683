// Layout of figure.h: every grid column is as wide as its widest panel (or label), every row as
// tall as its tallest panel plus its tallest label; sections flow left to right, then down.
#include "shadelab/gallery/figure.h"

#include <algorithm>
#include <stdexcept>

#include "shadelab/gallery/bitmap_font.h"
#include "shadelab/gallery/canvas.h"

namespace shadelab {
namespace {

constexpr int kTextScale = 2;
constexpr int kGap = 8;      // between panels
constexpr int kMargin = 16;  // around the figure and between sections
const Vec3 kBackground{1, 1, 1};
const Vec3 kInk{0.08f, 0.08f, 0.1f};

struct SectionLayout {
    std::vector<int> columnWidths, rowHeights, labelHeights;
    int rowLabelWidth = 0, headingHeight = 0, width = 0, height = 0;
};

SectionLayout layOut(const FigureSection& section) {
    SectionLayout l;
    int columns = std::max(section.columns, 1);
    int rows = (static_cast<int>(section.panels.size()) + columns - 1) / columns;
    l.columnWidths.assign(columns, 0);
    l.rowHeights.assign(rows, 0);
    l.labelHeights.assign(rows, 0);
    for (std::size_t i = 0; i < section.panels.size(); ++i) {
        const Panel& p = section.panels[i];
        int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
        l.columnWidths[c] =
            std::max({l.columnWidths[c], p.image.width, textWidth(p.label, kTextScale)});
        l.rowHeights[r] = std::max(l.rowHeights[r], p.image.height);
        l.labelHeights[r] = std::max(l.labelHeights[r], textHeight(p.label, kTextScale));
    }
    for (const std::string& label : section.rowLabels)
        l.rowLabelWidth = std::max(l.rowLabelWidth, textWidth(label, kTextScale) + kGap);
    l.headingHeight = section.heading.empty() ? 0 : textHeight(section.heading, kTextScale) + 4;
    l.width = l.rowLabelWidth;
    for (int w : l.columnWidths) l.width += w + kGap;
    l.width = std::max(l.width - kGap, textWidth(section.heading, kTextScale));
    l.height = l.headingHeight;
    for (int r = 0; r < rows; ++r) l.height += l.rowHeights[r] + l.labelHeights[r] + kGap;
    l.height -= rows > 0 ? kGap : 0;
    return l;
}

void drawSection(Image& image, const FigureSection& section, const SectionLayout& l, int x0,
                 int y0) {
    drawText(image, x0, y0, section.heading, kInk, kTextScale);
    int columns = std::max(section.columns, 1);
    int y = y0 + l.headingHeight;
    for (std::size_t r = 0; r < l.rowHeights.size(); ++r) {
        if (r < section.rowLabels.size()) {
            const std::string& label = section.rowLabels[r];
            int labelY = y + (l.rowHeights[r] - textHeight(label, kTextScale)) / 2;
            drawText(image, x0, labelY, label, kInk, kTextScale);
        }
        int x = x0 + l.rowLabelWidth;
        for (int c = 0; c < columns; ++c) {
            std::size_t i = r * static_cast<std::size_t>(columns) + static_cast<std::size_t>(c);
            if (i < section.panels.size()) {
                const Panel& p = section.panels[i];
                int px = x + (l.columnWidths[c] - p.image.width) / 2;
                blit(image, p.image, px, y);
                int lx = x + (l.columnWidths[c] - textWidth(p.label, kTextScale)) / 2;
                drawText(image, lx, y + l.rowHeights[r] + 3, p.label, kInk, kTextScale);
            }
            x += l.columnWidths[c] + kGap;
        }
        y += l.rowHeights[r] + l.labelHeights[r] + kGap;
    }
}

}  // namespace

Image composeFigure(const Figure& figure) {
    std::vector<SectionLayout> layouts;
    for (const FigureSection& s : figure.sections) layouts.push_back(layOut(s));
    int perRow = std::max(figure.sectionsPerRow, 1);
    // Rows of sections: their widths add up, their heights take the maximum.
    std::vector<int> rowWidths, rowHeights;
    for (std::size_t i = 0; i < layouts.size(); ++i) {
        if (i % static_cast<std::size_t>(perRow) == 0) {
            rowWidths.push_back(0);
            rowHeights.push_back(0);
        }
        rowWidths.back() += layouts[i].width + (i % perRow ? 2 * kMargin : 0);
        rowHeights.back() = std::max(rowHeights.back(), layouts[i].height);
    }
    int titleHeight = textHeight(figure.title, kTextScale) + kMargin / 2;
    int width = textWidth(figure.title, kTextScale);
    for (int w : rowWidths) width = std::max(width, w);
    int height = titleHeight;
    for (int h : rowHeights) height += h + kMargin;
    Image image = filledImage(width + 2 * kMargin, height + kMargin, kBackground);
    drawText(image, kMargin, kMargin, figure.title, kInk, kTextScale);
    int y = kMargin + titleHeight, x = kMargin;
    for (std::size_t i = 0; i < layouts.size(); ++i) {
        std::size_t row = i / static_cast<std::size_t>(perRow);
        if (i % static_cast<std::size_t>(perRow) == 0 && i > 0) {
            y += rowHeights[row - 1] + kMargin;
            x = kMargin;
        }
        drawSection(image, figure.sections[i], layouts[i], x, y);
        x += layouts[i].width + 2 * kMargin;
    }
    return image;
}

const Panel& findPanel(const Figure& figure, int section, const std::string& label) {
    for (const Panel& p : figure.sections.at(static_cast<std::size_t>(section)).panels)
        if (p.label == label) return p;
    throw std::out_of_range("no panel '" + label + "' in figure " + figure.name);
}

}  // namespace shadelab
