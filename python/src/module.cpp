// The extension module shadelab._shadelab: the C++ library as python/shadelab/__init__.py sees
// it. Each part binds itself (mesh_bindings.h, ...); this file only assembles them.
#include <pybind11/pybind11.h>

#include "mesh_bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_shadelab, module) {
    module.doc() = "The compiled part of the shadelab package; use `import shadelab`.";
    module.attr("__version__") = SHADELAB_VERSION;
    shadelab::python::bindMesh(module);
}
