// Renders Shadelab's demo scene into demo.png, or into the file given (.png, .ppm, .jpg):
// the picture `shadelab render -o demo.png` draws.
#include <shadelab/shadelab.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : "demo.png";
    try {
        shadelab::Scene scene = shadelab::demoScene();
        std::vector<shadelab::TriangleMesh> meshes = shadelab::loadSceneMeshes(scene);
        shadelab::Image image = shadelab::render(scene, meshes);
        const shadelab::RenderOptions& options = scene.options;
        shadelab::writeImage(image, path, shadelab::imageFormatForPath(path, options.format),
                             options.jpegQuality);
        std::printf("wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
    } catch (const shadelab::Error& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 1;
    }
    return 0;
}
