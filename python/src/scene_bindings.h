// shadelab.Scene: a scene file's Scene held for Python (load, save, the demo scene).
#pragma once

#include <pybind11/pybind11.h>

namespace shadelab::python {

// Defines Scene in module. Python holds a shadelab::Scene itself, so render(scene) applies the
// options over it as the CLI applies flags over --scene.
void bindScene(pybind11::module_& module);

}  // namespace shadelab::python
