// The package's exceptions (shadelab.Error and its subclasses), raised from shadelab::Error by
// its ErrorKind, so that a Python user catches what the CLI reports with an exit code.
#pragma once

#include <pybind11/pybind11.h>

#include "shadelab/core/error.h"

namespace shadelab::python {

// Defines Error, InputError, UsageError (also a ValueError), LimitError and OutputError (also
// an OSError) in module, and registers the translator of shadelab::Error to them. A
// std::bad_alloc is pybind11's MemoryError, any other C++ exception its RuntimeError: none
// reaches the interpreter uncaught.
void bindErrors(pybind11::module_& module);

// Sets the Python error of kind with message (for code that reports without throwing).
[[noreturn]] void throwPythonError(ErrorKind kind, const std::string& message);

}  // namespace shadelab::python
