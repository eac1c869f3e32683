// The lecture's figures: each a data file in scenes/gallery/ (NAME.sheet.toml, a sweep over a
// scene file with a [sheet] table) that batch/gallery_figures.h makes into a Figure, with the
// special panels of gallery/special_panels.h where a figure needs them. Every panel that is a
// render is reproducible from the repository: render the sweep's scene file with the flags that
// the panel's row and column name.
#pragma once

#include <functional>
#include <string>

#include "shadelab/gallery/figure.h"

namespace shadelab {

struct GalleryOptions {
    std::string scenesDir;  // the folder holding the figures' files (scenes/gallery)
    int threads = 0;        // render threads, 0 = all cores; images do not depend on it
};

struct FigureSpec {
    std::string name;  // "01_diffuse": the file NAME.sheet.toml
    std::function<Figure(const GalleryOptions&)> make;
};

}  // namespace shadelab
