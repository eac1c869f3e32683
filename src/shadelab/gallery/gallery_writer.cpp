// The gallery's index.html.
#include "shadelab/gallery/gallery_writer.h"

namespace shadelab {
namespace {

std::string escapeHtml(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace

std::string galleryIndexHtml(const std::vector<GalleryEntry>& entries,
                             const std::string& sceneLinkPrefix) {
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>Shadelab gallery</title>\n<style>\n"
        "body { font-family: sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em; "
        "color: #222; }\nfigure { margin: 0 0 3em 0; }\nimg { max-width: 100%; "
        "border: 1px solid #ccc; }\nfigcaption { margin-top: 0.5em; line-height: 1.4; }\n"
        "code { background: #f2f2f2; padding: 0 0.2em; }\n</style>\n</head>\n<body>\n"
        "<h1>Shadelab gallery</h1>\n"
        "<p>The figures of the lecture on illumination and shading, rendered by Shadelab. Each "
        "is made from a scene file (named under it) and the parameter values written under its "
        "panels; <code>shadelab gallery -o DIR</code> makes them all again.</p>\n";
    for (const GalleryEntry& e : entries) {
        html += "<figure id=\"" + escapeHtml(e.name) + "\">\n<h2>" + escapeHtml(e.title) +
                "</h2>\n<img src=\"" + escapeHtml(e.name) + ".png\" alt=\"" + escapeHtml(e.title) +
                "\">\n<figcaption>" + escapeHtml(e.caption);
        if (!e.sceneFile.empty()) {
            std::string file = escapeHtml(e.sceneFile);
            html += " Scene file: ";
            html += sceneLinkPrefix.empty() ? "<code>scenes/gallery/" + file + "</code>"
                                            : "<a href=\"" + escapeHtml(sceneLinkPrefix) + file +
                                                  "\"><code>" + file + "</code></a>";
            html += ".";
        }
        html += "</figcaption>\n</figure>\n";
    }
    html += "</body>\n</html>\n";
    return html;
}

}  // namespace shadelab
