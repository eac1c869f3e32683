// shadelab.Scene (scene_bindings.h).
#include "scene_bindings.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/scene.h"
#include "shadelab/scene/scene_file.h"

namespace py = pybind11;

namespace shadelab::python {

void bindScene(py::module_& module) {
    py::class_<Scene>(module, "Scene",
                      "A scene: objects, lights, camera and options, as a scene file holds them.")
        .def(py::init<>(), "An empty scene (no objects; see Scene.demo() and Scene.load()).")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                py::gil_scoped_release release;
                return loadSceneFile(path.string());
            },
            py::arg("path"),
            "Reads a TOML scene file, as --scene does (mesh and output paths relative to it).")
        .def_static("demo", &demoScene, "The scene `shadelab render` draws without a mesh.")
        .def(
            "save",
            [](const Scene& scene, const std::filesystem::path& path) {
                py::gil_scoped_release release;
                saveSceneFile(scene, path.string());
            },
            py::arg("path"),
            "Writes the scene file (relative paths rewritten to be relative to its folder).")
        .def("to_toml", &sceneToToml, "The scene-file text of the scene.")
        .def_property_readonly(
            "objects",
            [](const Scene& scene) {
                std::vector<std::string> names;
                for (const SceneObject& object : scene.objects) names.push_back(object.mesh);
                return names;
            },
            "The mesh (a path or a primitive spec) of each object, in order.")
        .def_property_readonly(
            "light_count", [](const Scene& scene) { return scene.lights.size(); },
            "How many lights the scene has (0: the renderer's default light).")
        .def("__copy__", [](const Scene& scene) { return Scene(scene); })
        .def("__repr__", [](const Scene& scene) {
            return "<shadelab.Scene " + std::to_string(scene.objects.size()) + " objects, " +
                   std::to_string(scene.lights.size()) + " lights, " +
                   std::to_string(scene.options.width) + "x" +
                   std::to_string(scene.options.height) + ">";
        });
}

}  // namespace shadelab::python
