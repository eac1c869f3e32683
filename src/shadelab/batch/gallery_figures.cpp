// The gallery from its data files (gallery_figures.h): each panel is its job's command line
// parsed as `shadelab render` parses it and rendered in this process, each mesh loaded once per
// figure; then the sheet's layout, the figure's special panels, and the files.
#include "shadelab/batch/gallery_figures.h"

#include <algorithm>
#include <filesystem>

#include "shadelab/batch/contact_sheet.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/gallery/figure_panels.h"
#include "shadelab/gallery/special_panels.h"
#include "shadelab/image/png_io.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

constexpr std::string_view kSheetSuffix = ".sheet.toml";

// Figure 5 shows the Stanford bunny of Debian's glmark2-data; without it, a torus, and the
// caption says so.
constexpr const char* kTermsFallbackMesh = "torus:1:0.4";

void withoutBunny(std::vector<Scene>& scenes, Figure& figure) {
    std::string meshName;
    for (Scene& scene : scenes)
        for (SceneObject& object : scene.objects)
            if (!std::filesystem::exists(object.mesh) &&
                object.mesh.find('/') != std::string::npos) {
                meshName = object.mesh;
                object.mesh = kTermsFallbackMesh;
            }
    if (meshName.empty()) return;
    std::string prefix = "The Stanford bunny (" + meshName + ", 35,947 vertices)";
    if (figure.caption.rfind(prefix, 0) == 0)
        figure.caption = "A torus (the Stanford bunny, " + meshName +
                         ", is not installed on this machine: install Debian's glmark2-data to "
                         "see it)" +
                         figure.caption.substr(prefix.size());
}

Figure figureFromFile(const std::string& name, const GalleryOptions& options) {
    std::filesystem::path dir(options.scenesDir);
    std::string path = (dir / (name + std::string(kSheetSuffix))).string();
    Sweep sweep = loadSweep(path);
    SheetSpec spec = readSheet(sweep);
    SweepJobs jobs(sweep);
    std::vector<Scene> scenes;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        BatchJob job = jobs.job(i);
        if (!job.error.empty()) throw Error(ErrorKind::Input, job.error);
        try {
            scenes.push_back(parseRenderArgs(job.args, RenderCommandKind::Library).scene);
        } catch (const Error& e) {
            throw Error(e.kind(), job.source + ": " + e.what());
        }
        scenes.back().options.threads = options.threads;
    }
    Figure caption;  // the caption before the panels, for withoutBunny
    caption.caption = spec.caption;
    if (name == "05_terms") withoutBunny(scenes, caption);
    detail::PanelRenderer panels(options);
    std::vector<Image> images;
    for (const Scene& scene : scenes) images.push_back(panels.render(scene));
    Figure figure = sheetFigure(sweep, spec, std::move(images));
    figure.name = name;
    figure.caption = caption.caption;
    if (std::filesystem::exists(dir / (name + ".toml"))) figure.sceneFile = name + ".toml";
    if (name == "09_mach_bands") addMachBandPlots(figure);
    if (name == "10_interpolation") addDifferencePanels(figure, "10_facing.toml", options);
    if (name == "11_tjunction") addTJunctionRepair(figure, scenes.at(0), options);
    if (name == "12_vertex_normals") addVertexNormalFixes(figure, scenes.at(1), options);
    return figure;
}

}  // namespace

std::vector<FigureSpec> galleryFigures(const std::string& scenesDir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(scenesDir, ec)) {
        std::string file = entry.path().filename().string();
        if (file.size() > kSheetSuffix.size() &&
            file.compare(file.size() - kSheetSuffix.size(), kSheetSuffix.size(), kSheetSuffix) == 0)
            names.push_back(file.substr(0, file.size() - kSheetSuffix.size()));
    }
    if (ec) throw Error(ErrorKind::Input, scenesDir + ": cannot list the folder: " + ec.message());
    std::sort(names.begin(), names.end());
    std::vector<FigureSpec> specs;
    for (const std::string& name : names)
        specs.push_back(
            {name, [name](const GalleryOptions& o) { return figureFromFile(name, o); }});
    return specs;
}

Figure makeFigure(const std::string& name, const GalleryOptions& options) {
    std::filesystem::path file =
        std::filesystem::path(options.scenesDir) / (name + std::string(kSheetSuffix));
    if (!std::filesystem::exists(file))
        throw Error(ErrorKind::Usage, "unknown figure '" + name + "' (no " + file.string() + ")");
    return figureFromFile(name, options);
}

std::vector<GalleryEntry> writeGallery(const std::string& dir, const GalleryOptions& options,
                                       const std::string& only, const std::string& sceneLinkPrefix,
                                       const std::function<void(const std::string&)>& progress) {
    auto matches = [&](const FigureSpec& spec) {
        return only.empty() || spec.name.find(only) != std::string::npos;
    };
    // Checked before anything is written, so that a mistyped name leaves the folder untouched.
    const std::vector<FigureSpec> figures = galleryFigures(options.scenesDir);
    if (std::none_of(figures.begin(), figures.end(), matches))
        throw Error(ErrorKind::Usage,
                    "gallery: no figure matches '" + only + "' (see 'shadelab gallery --list')");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(ErrorKind::Output, dir + ": cannot create the folder: " + ec.message());
    std::vector<GalleryEntry> entries;
    for (const FigureSpec& spec : figures) {
        if (!matches(spec)) continue;
        Figure figure = spec.make(options);
        writePng(composeFigure(figure),
                 (std::filesystem::path(dir) / (spec.name + ".png")).string());
        entries.push_back({figure.name, figure.title, figure.caption, figure.sceneFile});
        if (progress) progress(spec.name);
    }
    std::string html = galleryIndexHtml(entries, sceneLinkPrefix);
    writeOutputFile((std::filesystem::path(dir) / "index.html").string(), html.data(), html.size());
    return entries;
}

}  // namespace shadelab
