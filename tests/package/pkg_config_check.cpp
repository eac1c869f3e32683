// A user's program built with `pkg-config --cflags --libs --static shadelab` alone
// (package_test.sh): renders a sphere with an option set by its flag through the parameter
// table, writes it to argv[1], and gets a shadelab::Error of kind Input for a missing mesh file.
#include <shadelab/shadelab.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "pkg_config_check: %s\n", what);
        ++failures;
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: pkg_config_check OUT.png\n");
        return 2;
    }
    shadelab::Scene scene;
    scene.objects = {shadelab::SceneObject("sphere:16:32")};
    scene.options.width = 64;
    scene.options.height = 48;
    const shadelab::Parameter* shading = shadelab::findParameterByFlag("--shading");
    check(shading != nullptr, "no --shading row in the parameter table");
    if (shading == nullptr) return 1;
    shadelab::ParsedValue gouraud = shadelab::parseParamValue(*shading, "gouraud");
    check(gouraud.value.has_value(), "--shading gouraud not read");
    if (gouraud.value) shadelab::setParam(*shading, scene, *gouraud.value);
    check(scene.options.shading == shadelab::ShadingMode::Gouraud, "--shading not set by row");

    std::vector<shadelab::TriangleMesh> meshes = shadelab::loadSceneMeshes(scene);
    shadelab::Renderer renderer;
    shadelab::Image image = renderer.render(scene, meshes);
    check(image.width == 64 && image.height == 48, "image is not 64x48");
    const std::uint8_t* centre = image.at(32, 24);
    const std::uint8_t* corner = image.at(0, 0);
    check(centre[0] + centre[1] + centre[2] > 0, "the sphere is not drawn at the centre");
    check(corner[0] + corner[1] + corner[2] == 0, "the corner is not the black background");
    shadelab::writeImage(image, argv[1], shadelab::ImageFormat::Png, 90);

    try {
        shadelab::loadMesh("no-such-mesh.obj");
        check(false, "loadMesh of a missing file did not throw");
    } catch (const shadelab::Error& error) {
        check(error.kind() == shadelab::ErrorKind::Input, "missing file: not an Input error");
        check(std::string(error.what()).find("no-such-mesh.obj") != std::string::npos,
              "missing file: the message does not name it");
    }
    return failures == 0 ? 0 : 1;
}
