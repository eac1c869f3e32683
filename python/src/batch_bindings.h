// The batch layer for Python: job lists, their jobs and the runner, behind shadelab.batch()
// (python/shadelab/_batch.py), which runs them here or on Dask workers.
#pragma once

#include <pybind11/pybind11.h>

namespace shadelab::python {

// Defines _JobSource, _BatchJob, _BatchRunner, _open_jobs and _jobs_from_lines in module.
void bindBatch(pybind11::module_& module);

}  // namespace shadelab::python
