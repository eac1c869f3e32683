// The lecture's figures, each made from a scene file in scenes/gallery/ (the base scene) and a
// table of per-panel changes in figures.cpp (the parameter that the figure is about). Every
// figure is reproducible from the repository: render its scene file with the flag that the
// panel's label names.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "shadelab/gallery/figure.h"

namespace shadelab {

struct GalleryOptions {
    std::string scenesDir;  // the folder holding the figures' scene files (scenes/gallery)
    int threads = 0;        // render threads, 0 = all cores; images do not depend on it
};

struct FigureSpec {
    std::string name;  // "01_diffuse"
    std::function<Figure(const GalleryOptions&)> make;
};

// Every figure of the gallery in order. Each make() reads its scene file (and the meshes it
// names) and renders the panels; it throws shadelab::Error(Input) when a file is missing.
const std::vector<FigureSpec>& galleryFigures();

// The figure with this name; throws Error(Usage) for an unknown name.
Figure makeFigure(const std::string& name, const GalleryOptions& options);

}  // namespace shadelab
