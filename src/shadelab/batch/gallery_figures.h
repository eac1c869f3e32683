// The gallery's figures as data files: every NAME.sheet.toml of the scenes folder is a sweep
// with a [sheet] table (contact_sheet.h), and `shadelab gallery` makes each into a Figure, adds
// the special panels of gallery/special_panels.h to the figures that have them (the Mach-band
// plots, difference images, T-junction zooms and normal-error maps of figures 9-12), and writes
// NAME.png and index.html. This is the batch layer because reading a sweep is; the gallery
// library below it composes figures and draws the special panels (contact_sheet.h explains the
// layering).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "shadelab/gallery/figure.h"
#include "shadelab/gallery/figures.h"
#include "shadelab/gallery/gallery_writer.h"

namespace shadelab {

// The figures of a scenes folder: its *.sheet.toml files, sorted by name ("01_diffuse" for
// 01_diffuse.sheet.toml). Each make() reads its file, renders the panels in this process and
// throws Error(Input) naming the file when it (or a scene or mesh it names) is missing or bad.
std::vector<FigureSpec> galleryFigures(const std::string& scenesDir);

// The figure NAME of the scenes folder; throws Error(Usage) when there is no NAME.sheet.toml.
Figure makeFigure(const std::string& name, const GalleryOptions& options);

// Makes every figure whose name contains `only` (all when empty), writes DIR/NAME.png and
// DIR/index.html (creating DIR), calling progress(name) after each figure. Returns the entries
// written. Throws Error(Output) when a file cannot be written, Error(Input) for a missing scene,
// Error(Usage) when no figure matches (before anything is written).
std::vector<GalleryEntry> writeGallery(const std::string& dir, const GalleryOptions& options,
                                       const std::string& only, const std::string& sceneLinkPrefix,
                                       const std::function<void(const std::string&)>& progress);

}  // namespace shadelab
