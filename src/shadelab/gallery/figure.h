// A gallery figure: a title over one or more sections, each a grid of labelled panels (rendered
// scenes, difference images, zooms or plots), composed into one Image with the labels drawn in.
#pragma once

#include <string>
#include <vector>

#include "shadelab/image/image.h"

namespace shadelab {

struct Panel {
    Image image;
    std::string label;  // drawn under the panel; '\n' separates lines
};

struct FigureSection {
    std::string heading;                 // drawn over the grid; may be empty
    int columns = 1;                     // panels fill the grid row by row
    std::vector<std::string> rowLabels;  // drawn left of each row; empty or one per row
    std::vector<Panel> panels;
};

struct Figure {
    std::string name;        // file stem: "01_diffuse" gives 01_diffuse.png
    std::string title;       // drawn at the top of the image
    std::string caption;     // HTML-escaped text for the index page: what it shows, how it is made
    std::string sceneFile;   // the scene file the figure is made from, relative to the scenes dir
    int sectionsPerRow = 1;  // sections are laid out left to right, this many to a row
    std::vector<FigureSection> sections;
};

// The figure as one image: white background, dark text at scale 2, the title at the top.
Image composeFigure(const Figure& figure);

// The panel in section `section` whose label is `label`; throws std::out_of_range if none.
const Panel& findPanel(const Figure& figure, int section, const std::string& label);

}  // namespace shadelab
