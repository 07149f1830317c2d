#pragma once
// A HydroDatabase as the plain data hydrobem/dataset.py makes an xarray.Dataset of:
// {"dimensions": {name: length}, "variables": [(name, dims, numpy array, attributes)],
//  "attributes": {...}}, exactly rao/capytaine_layout.hpp's dataset (dataset_bindings.cpp).
#include <pybind11/pybind11.h>

#include "rao/hydro_database.hpp"

namespace hydrobem::python {

pybind11::dict dataset_data(const rao::HydroDatabase& db);

}  // namespace hydrobem::python
