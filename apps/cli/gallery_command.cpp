// `shadelab gallery -o DIR [--scenes DIR] [--only NAME] [--threads N] [--scene-links PREFIX]`.
#include "cli/gallery_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "shadelab/batch/gallery_figures.h"
#include "shadelab/batch/gallery_json.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"

namespace shadelab {
namespace {

constexpr const char* kGalleryHelp =
    "usage: shadelab gallery -o DIR [options]\n"
    "Writes each figure of the lecture on illumination and shading as DIR/NAME.png, with its\n"
    "labels drawn in, and DIR/index.html with a caption for each. The figures are the files\n"
    "NAME.sheet.toml of the scenes folder: sweeps with a contact sheet (docs/batch.md).\n"
    "  -o, --output DIR        the folder to write (created if missing)\n"
    "  --scenes DIR            the figures' files                     [scenes/gallery of the\n"
    "                          source tree, else ./scenes/gallery]\n"
    "  --only TEXT             only the figures whose name contains TEXT (e.g. 08)\n"
    "  --threads N             render threads, 0 = all cores          [0]\n"
    "  --scene-links PREFIX    link each caption's scene file as PREFIX + file\n"
    "  --list                  print the figure names and exit\n"
    "  --list-json             print the figures as JSON for the web page (figures.json)\n"
    "                          and exit\n"
    "  --path-prefix PREFIX    with --list-json: put PREFIX before the paths of the scenes\n"
    "                          folder's files, which are written relative to it\n";

std::string defaultScenesDir() {
#ifdef SHADELAB_SCENES_DIR
    if (std::filesystem::is_directory(SHADELAB_SCENES_DIR)) return SHADELAB_SCENES_DIR;
#endif
    return "scenes/gallery";
}

}  // namespace

int runGalleryCommand(const std::vector<std::string>& args) {
    std::string outputDir, only, links;
    bool list = false;
    bool listJson = false;  // the web page's figures.json (gallery_json.h)
    std::string pathPrefix;
    GalleryOptions options;
    options.scenesDir = defaultScenesDir();
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw Error(ErrorKind::Usage, a + ": missing value");
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << kGalleryHelp;
            return 0;
        } else if (a == "--list") {
            list = true;
        } else if (a == "--list-json") {
            listJson = true;
        } else if (a == "--path-prefix") {
            pathPrefix = value();
        } else if (a == "-o" || a == "--output") {
            outputDir = value();
        } else if (a == "--scenes") {
            options.scenesDir = value();
        } else if (a == "--only") {
            only = value();
        } else if (a == "--scene-links") {
            links = value();
        } else if (a == "--threads") {
            const std::string& v = value();
            char* end = nullptr;
            long n = std::strtol(v.c_str(), &end, 10);
            if (v.empty() || *end != '\0' || n < 0 || n > 1024)
                throw Error(ErrorKind::Usage, "--threads: expected 0..1024, got '" + v + "'");
            options.threads = static_cast<int>(n);
        } else {
            throw Error(ErrorKind::Usage, "gallery: unknown argument '" + a + "'");
        }
    }
    if (!std::filesystem::is_directory(options.scenesDir))
        throw Error(ErrorKind::Input,
                    options.scenesDir + ": no such folder (give the scene files with --scenes)");
    // The figures are the folder's NAME.sheet.toml files, so --list names those of --scenes.
    if (listJson) {
        std::cout << galleryFiguresJson(options.scenesDir, pathPrefix);
        return 0;
    }
    if (list) {
        for (const FigureSpec& spec : galleryFigures(options.scenesDir))
            std::cout << spec.name << "\n";
        return 0;
    }
    if (outputDir.empty()) throw Error(ErrorKind::Usage, "gallery: -o DIR is required");
    auto start = std::chrono::steady_clock::now();
    auto entries = writeGallery(outputDir, options, only, links, [&](const std::string& name) {
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "%6.2f s  %s/%s.png\n", s, outputDir.c_str(), name.c_str());
    });
    std::fprintf(stderr, "wrote %zu figures and %s/index.html\n", entries.size(),
                 outputDir.c_str());
    return 0;
}

}  // namespace shadelab
