// The gallery's figures as the web page's data (gallery_json.h, `shadelab gallery --list-json`):
// each live figure's panels must render what the PNG gallery shows.
#include "shadelab/batch/gallery_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/shell_cli_fixture.h"
#include "shadelab/batch/gallery_figures.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"
#include "shadelab/scene/render_fragment.h"

namespace shadelab {
namespace {

using nlohmann::json;

const std::string kScenes = SHADELAB_SOURCE_DIR "/scenes/gallery";

json figureNamed(const json& document, const std::string& name) {
    for (const json& figure : document["figures"])
        if (figure["name"] == name) return figure;
    ADD_FAILURE() << "no figure " << name;
    return json::object();
}

TEST(GalleryJson, EveryFigureWithItsAxesPanelsAndFiles) {
    json document = json::parse(galleryFiguresJson(kScenes, "gallery/"));
    ASSERT_EQ(document["figures"].size(), galleryFigures(kScenes).size());
    json specular = figureNamed(document, "03_specular");
    EXPECT_EQ(specular["title"],
              "3. Specular reflection: k_s (rows) against shininess n (columns)");
    EXPECT_EQ(specular["scene"], "gallery/03_specular.toml");
    EXPECT_TRUE(specular["special"].is_null());
    ASSERT_EQ(specular["axes"].size(), 3u);
    EXPECT_EQ(specular["axes"][0]["name"], "specular");
    EXPECT_TRUE(specular["axes"][0]["continuous"].is_null());
    EXPECT_EQ(specular["axes"][0]["values"][1]["label"], "Blinn: (N.H)^n");
    EXPECT_EQ(specular["axes"][2]["continuous"],
              json({{"option", "shininess"}, {"min", 3}, {"max", 200}, {"logarithmic", true}}));
    EXPECT_EQ(specular["axes"][1]["continuous"]["min"], 0.1);
    ASSERT_EQ(specular["panels"].size(), 2u * 3u * 5u);
    json panel = specular["panels"][7];  // phong, ks 0.25, shininess 10
    EXPECT_EQ(panel["at"], json({0, 1, 2}));
    EXPECT_EQ(panel["args"], json({"--scene=gallery/03_specular.toml", "--specular=phong",
                                   "--ks=0.25", "--shininess=10"}));
    EXPECT_EQ(panel["fragment"],
              "scene=gallery/03_specular.toml&specular=phong&ks=0.25&shininess=10");
    EXPECT_EQ(specular["files"], json({"gallery/03_specular.toml"}));

    json mach = figureNamed(document, "09_mach_bands");
    EXPECT_FALSE(mach["special"].is_null());
    EXPECT_EQ(mach["files"],
              json({"gallery/09_mach_bands.toml", "gallery/meshes/mach_facets.obj"}));
    // The bunny is not under the scenes folder: the page maps it to its own copy.
    EXPECT_EQ(figureNamed(document, "05_terms")["external"],
              json({"/usr/share/glmark2/models/bunny.obj"}));
}

// The panels' render options, with the scenes folder as the prefix (so they name the files from
// here), render the very images of the PNG gallery's figure, panel for panel in job order.
TEST(GalleryJson, ThePanelsRenderTheGallerysPanels) {
    json document = json::parse(galleryFiguresJson(kScenes, kScenes + "/"));
    for (const std::string name : {"03_specular", "07_shading_methods"}) {
        SCOPED_TRACE(name);
        Figure figure = makeFigure(name, GalleryOptions{kScenes, 0});
        std::vector<const Image*> images;
        for (const FigureSection& section : figure.sections)
            for (const Panel& panel : section.panels) images.push_back(&panel.image);
        json panels = figureNamed(document, name)["panels"];
        ASSERT_EQ(images.size(), panels.size());
        for (std::size_t i = 0; i < panels.size(); ++i) {
            std::vector<std::string> args =
                renderArgsFromFragment(panels[i]["fragment"].get<std::string>());
            RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
            Image image = render(command.scene, loadSceneMeshes(command.scene));
            EXPECT_EQ(image.pixels, images[i]->pixels) << "panel " << i;
        }
    }
}

class GalleryJsonCli : public testing::ShellCliTest {};

TEST_F(GalleryJsonCli, ListJsonPrintsTheDocument) {
    testing::RunResult r =
        run("gallery --scenes '" + kScenes + "' --list-json --path-prefix files/gallery/");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, galleryFiguresJson(kScenes, "files/gallery/"));
    EXPECT_EQ(json::parse(r.out)["figures"][0]["scene"], "files/gallery/01_diffuse.toml");
}

}  // namespace
}  // namespace shadelab
