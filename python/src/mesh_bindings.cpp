// shadelab.Mesh and shadelab.load_mesh (mesh_bindings.h).
#include "mesh_bindings.h"

#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "shadelab/mesh/mesh_loader.h"

namespace py = pybind11;

namespace shadelab::python {

void bindMesh(py::module_& module) {
    py::class_<PyMesh>(module, "Mesh", "An indexed triangle mesh (read-only).")
        .def("__len__", [](const PyMesh& m) { return m.mesh().triangles.size(); })
        .def_property_readonly("source", [](const PyMesh& m) { return m.source; })
        .def("__repr__", [](const PyMesh& m) {
            return "<shadelab.Mesh " + std::to_string(m.mesh().positions.size()) + " vertices, " +
                   std::to_string(m.mesh().triangles.size()) + " triangles>";
        });

    module.def(
        "load_mesh",
        [](const std::filesystem::path& path) {
            PyMesh result;
            result.source = path.string();
            result.meshes = std::make_shared<std::vector<TriangleMesh>>();
            {
                py::gil_scoped_release release;
                result.meshes->push_back(loadMesh(result.source));
            }
            return result;
        },
        py::arg("path"),
        "Reads a mesh file (.obj .ply .stl .off) or makes a primitive (\"sphere:32:64\").");
}

}  // namespace shadelab::python
