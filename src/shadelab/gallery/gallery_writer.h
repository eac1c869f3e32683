// The gallery's index page (writeGallery, which makes the figures from their data files, is in
// batch/gallery_figures.h).
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct GalleryEntry {
    std::string name, title, caption, sceneFile;
};

// The index page: relative links to NAME.png, each with its title, caption and scene file
// (linked as sceneLinkPrefix + sceneFile when the prefix is not empty).
std::string galleryIndexHtml(const std::vector<GalleryEntry>& entries,
                             const std::string& sceneLinkPrefix);

}  // namespace shadelab
