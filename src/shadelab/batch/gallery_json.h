// The gallery's figures as data for the web page's live figures (`shadelab gallery
// --list-json`): read with the same sweep and [sheet] readers that make the PNG gallery
// (sweep.h, contact_sheet.h), so the page and the PNGs cannot disagree about a figure.
#pragma once

#include <string>

namespace shadelab {

// One JSON document {"figures": [...]} for the figures of scenesDir (galleryFigures' order).
// Each figure: "name", "title", "caption" (the sheet's, plain text), "scene" (the figure's scene
// file, or null), "special" (for figures 9-12, what their extra panels show; else null), "axes"
// ([{"name", "values": [{"text", "label", "options": [[key, text], ...]}], "continuous": null
// or {"option", "min", "max", "logarithmic"} when every value sets the one number option}]),
// "panels" ([{"at": [value index per axis], "label", "args": render arguments, "fragment"}], in
// job order) and "files" (the files under scenesDir the panels read: scene files and meshes).
// Paths under scenesDir are written relative to it with pathPrefix in front ("files/gallery/"
// gives "files/gallery/03_specular.toml"); other paths (the bunny of figure 5) stay as they are
// and are listed in "external". Throws Error(Input) for a bad sheet, as `shadelab gallery` does.
std::string galleryFiguresJson(const std::string& scenesDir, const std::string& pathPrefix);

// What the extra panels of a figure show that a render of its scene does not ("" for none): the
// plots, difference images and zooms of figures 9-12, which only the PNG gallery has.
std::string gallerySpecialPanels(const std::string& name);

}  // namespace shadelab
