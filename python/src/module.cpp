// The extension module shadelab._shadelab: the C++ library as python/shadelab/__init__.py sees
// it. Each part binds itself (mesh_bindings.h, ...); this file only assembles them.
#include <pybind11/pybind11.h>

#include "batch_bindings.h"
#include "errors.h"
#include "explain_bindings.h"
#include "image_bindings.h"
#include "mesh_bindings.h"
#include "render_bindings.h"
#include "scene_bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_shadelab, module) {
    module.doc() = "The compiled part of the shadelab package; use `import shadelab`.";
    module.attr("__version__") = SHADELAB_VERSION;
    // The exceptions first: the other parts' functions raise them.
    shadelab::python::bindErrors(module);
    shadelab::python::bindMesh(module);
    shadelab::python::bindScene(module);
    shadelab::python::bindImages(module);
    shadelab::python::bindRender(module);
    shadelab::python::bindBatch(module);
    shadelab::python::bindExplain(module);
}
