// Every pixel explained, for Python: _explain(args, base, x, y), the JSON of
// shadelab/explain/pixel_explain.h (python/shadelab/__init__.py's explain() parses it).
#pragma once

#include <pybind11/pybind11.h>

namespace shadelab::python {

// Defines _explain in module.
void bindExplain(pybind11::module_& module);

}  // namespace shadelab::python
