// Writing the gallery: one PNG per figure and an index page with captions.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "shadelab/gallery/figure.h"
#include "shadelab/gallery/figures.h"

namespace shadelab {

struct GalleryEntry {
    std::string name, title, caption, sceneFile;
};

// The index page: relative links to NAME.png, each with its title, caption and scene file
// (linked as sceneLinkPrefix + sceneFile when the prefix is not empty).
std::string galleryIndexHtml(const std::vector<GalleryEntry>& entries,
                             const std::string& sceneLinkPrefix);

// Makes every figure whose name contains `only` (all when empty), writes DIR/NAME.png and
// DIR/index.html (creating DIR), calling progress(name) after each figure. Returns the entries
// written. Throws Error(Output) when a file cannot be written, Error(Input) for a missing scene.
std::vector<GalleryEntry> writeGallery(const std::string& dir, const GalleryOptions& options,
                                       const std::string& only, const std::string& sceneLinkPrefix,
                                       const std::function<void(const std::string&)>& progress);

}  // namespace shadelab
