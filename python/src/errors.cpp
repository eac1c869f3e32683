// The package's exceptions (errors.h).
#include "errors.h"

#include <Python.h>

namespace py = pybind11;

namespace shadelab::python {

namespace {

// The classes, created once when the module is imported and kept for the interpreter's life
// (never released: the translator may run until the interpreter ends).
PyObject* gError = nullptr;
PyObject* gInputError = nullptr;
PyObject* gUsageError = nullptr;
PyObject* gLimitError = nullptr;
PyObject* gOutputError = nullptr;

PyObject* newException(py::module_& module, const char* name, py::tuple bases, const char* doc) {
    std::string qualified = std::string("shadelab.") + name;
    PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
    if (!type) throw py::error_already_set();
    module.attr(name) = py::handle(type);
    return type;
}

PyObject* classOf(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::Usage:
            return gUsageError;
        case ErrorKind::Input:
            return gInputError;
        case ErrorKind::Output:
            return gOutputError;
        case ErrorKind::Limit:
            return gLimitError;
    }
    return gError;
}

}  // namespace

void throwPythonError(ErrorKind kind, const std::string& message) {
    PyErr_SetString(classOf(kind), message.c_str());
    throw py::error_already_set();
}

void bindErrors(py::module_& module) {
    gError = newException(module, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                          "Base class of the errors shadelab reports (the CLI's exit codes 2-5).");
    py::handle error(gError);
    gInputError = newException(module, "InputError", py::make_tuple(error),
                               "Unreadable or invalid input: the message names the file and line.");
    gUsageError =
        newException(module, "UsageError", py::make_tuple(error, py::handle(PyExc_ValueError)),
                     "A bad option or value: the message names the option.");
    gLimitError = newException(module, "LimitError", py::make_tuple(error),
                               "A request over a stated limit (image size, mesh size).");
    gOutputError =
        newException(module, "OutputError", py::make_tuple(error, py::handle(PyExc_OSError)),
                     "The output could not be written.");
    py::register_exception_translator([](std::exception_ptr pointer) {
        try {
            if (pointer) std::rethrow_exception(pointer);
        } catch (const Error& e) {
            PyErr_SetString(classOf(e.kind()), e.what());
        }
    });
}

}  // namespace shadelab::python
