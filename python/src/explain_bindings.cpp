// _explain (explain_bindings.h): the render arguments parsed as render() parses them
// (parseRenderArgs with RenderCommandKind::Library over None, a Mesh or a Scene), the pixel
// explained and returned as explanationJson's text.
#include "explain_bindings.h"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "mesh_bindings.h"
#include "shadelab/core/error.h"
#include "shadelab/explain/pixel_explain.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace py = pybind11;

namespace shadelab::python {
namespace {

// Returns (json, warnings): the mesh readers' warnings, as render() returns them.
py::tuple explain(const std::vector<std::string>& args, const py::object& base, int x, int y) {
    RenderBase start;
    std::shared_ptr<std::vector<TriangleMesh>> given;
    if (py::isinstance<PyMesh>(base)) {
        const PyMesh& mesh = base.cast<const PyMesh&>();
        start.meshName = mesh.source;
        given = mesh.meshes;
    } else if (py::isinstance<Scene>(base)) {
        start.scene = &base.cast<const Scene&>();
    } else if (!base.is_none()) {
        throw Error(ErrorKind::Usage,
                    "mesh: expected a path, a primitive spec, a shadelab.Mesh or a "
                    "shadelab.Scene, got " +
                        std::string(py::str(base.get_type())));
    }
    std::string json;
    std::vector<std::string> warnings;
    {
        py::gil_scoped_release release;
        RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library, start);
        const RenderOptions& options = command.scene.options;
        // Before any mesh is read, as the CLI checks it.
        if (x < 0 || y < 0 || x >= options.width || y >= options.height)
            throw Error(ErrorKind::Usage, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                              ") is outside the " + std::to_string(options.width) +
                                              "x" + std::to_string(options.height) +
                                              " image (x 0.." + std::to_string(options.width - 1) +
                                              ", y 0.." + std::to_string(options.height - 1) + ")");
        std::vector<TriangleMesh> loaded;
        if (!given) {
            loaded = loadSceneMeshes(command.scene);
            warnings = meshWarnings(loaded);
        }
        json = explanationJson(explainPixel(command.scene, given ? *given : loaded, x, y));
    }
    return py::make_tuple(json, warnings);
}

}  // namespace

void bindExplain(py::module_& module) {
    module.def("_explain", &explain, py::arg("args"), py::arg("base"), py::arg("x"), py::arg("y"),
               "The explanation of pixel (x, y) as JSON text, and the mesh warnings.");
}

}  // namespace shadelab::python
