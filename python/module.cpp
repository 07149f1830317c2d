// hydrobem._hydrobem: the compiled part of the Python package (python/hydrobem/__init__.py is
// the part users call). Each bind_* adds one area; errors become Python exceptions (errors.cpp).
#include "python/bindings.hpp"

PYBIND11_MODULE(_hydrobem, module) {
  module.doc() = "hydrobem's libraries, as the Python package hydrobem uses them";
  hydrobem::python::bind_errors(module);
  hydrobem::python::bind_meshes(module);
  hydrobem::python::bind_datasets(module);
  hydrobem::python::bind_solve(module);
  hydrobem::python::bind_experiments(module);
}
