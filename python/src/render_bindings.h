// The renderer for Python: the low-level render entry (an argument list, as the CLI's, plus an
// optional Mesh or Scene) and parameters(), the table's rows for the Python layer.
#pragma once

#include <pybind11/pybind11.h>

namespace shadelab::python {

// Defines _Renderer and parameters in module.
void bindRender(pybind11::module_& module);

}  // namespace shadelab::python
