// libFuzzer target: the TOML scene file (toml++ and Shadelab's schema on top of it). A refused
// file must give one located line; an accepted one must give a Scene within every rule, and
// writing that Scene out (sceneToToml) must give text that reads back to the same Scene.
#include <string>

#include "fuzz_support.h"
#include "scene_checks.h"
#include "shadelab/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace shadelab;
    const std::string path = "fuzz.toml";
    Scene scene;
    try {
        scene = parseSceneToml(fuzz::asText(data, size), path);
    } catch (const Error& e) {
        fuzz::checkRefusal(e, path, true);
        return 0;
    }
    fuzz::checkScene(scene);

    std::string written = sceneToToml(scene);
    Scene again;
    try {
        again = parseSceneToml(written, path);
    } catch (const Error& e) {
        fuzz::violated(std::string("sceneToToml wrote a file that does not read back: ") +
                       e.what() + "\n" + written);
    }
    if (sceneToToml(again) != written)
        fuzz::violated("the scene changed on a round trip:\n" + written);
    return 0;
}
