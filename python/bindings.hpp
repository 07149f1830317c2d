#pragma once
// The areas of the Python module hydrobem._hydrobem, one source file each.
#include <pybind11/pybind11.h>

namespace hydrobem::python {

void bind_errors(pybind11::module_& module);    // errors.cpp
void bind_meshes(pybind11::module_& module);    // mesh_bindings.cpp
void bind_datasets(pybind11::module_& module);  // dataset_bindings.cpp
void bind_solve(pybind11::module_& module);     // solve_bindings.cpp
void bind_experiments(pybind11::module_& module);  // experiment_bindings.cpp

}  // namespace hydrobem::python
