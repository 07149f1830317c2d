// Results as Capytaine's dataset: rao/capytaine_layout.hpp lays a HydroDatabase out (the very
// dataset rao/netcdf_dataset.hpp writes to a file), and this hands it to Python as plain data,
// which hydrobem/dataset.py turns into an xarray.Dataset. Readers of WAMIT tables
// (rao/wamit_reader.hpp) and of NetCDF files in that layout (ours or Capytaine's) give the same.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/bindings.hpp"
#include "python/dataset.hpp"
#include "rao/capytaine_layout.hpp"
#include "rao/netcdf_dataset.hpp"
#include "rao/wamit_reader.hpp"

namespace py = pybind11;

namespace hydrobem::python {
namespace {

py::object attribute_value(const rao::DatasetAttribute& a) {
  if (const auto* text = std::get_if<std::string>(&a.value)) return py::str(*text);
  return py::float_(std::get<double>(a.value));
}

py::dict attributes(const std::vector<rao::DatasetAttribute>& list) {
  py::dict out;
  for (const auto& a : list) out[py::str(a.name)] = attribute_value(a);
  return out;
}

}  // namespace

py::dict dataset_data(const rao::HydroDatabase& db) {
  const rao::CapytaineDataset data = rao::capytaine_dataset(db);
  py::dict dimensions;
  for (const auto& d : data.dimensions) dimensions[py::str(d.name)] = d.length;
  py::list variables;
  for (const auto& v : data.variables) {
    std::vector<py::ssize_t> shape;
    for (const auto& name : v.dims) {
      for (const auto& d : data.dimensions) {
        if (d.name == name) shape.push_back(static_cast<py::ssize_t>(d.length));
      }
    }
    py::object values;
    if (v.text) {
      values = py::array(py::cast(v.strings)).attr("astype")("object").attr("reshape")(shape);
    } else {
      py::array_t<double> numbers(shape);
      std::copy(v.numbers.begin(), v.numbers.end(), numbers.mutable_data());
      values = numbers;
    }
    variables.append(py::make_tuple(v.name, v.dims, values, attributes(v.attributes)));
  }
  py::dict out;
  out["dimensions"] = dimensions;
  out["variables"] = variables;
  out["attributes"] = attributes(data.attributes);
  return out;
}

void bind_datasets(py::module_& module) {
  module.def(
      "read_wamit_data",
      [](const std::filesystem::path& prefix, double rho, double g, double length) {
        rao::WamitScaling scaling;
        scaling.rho = rho;
        scaling.g = g;
        scaling.length = length;
        scaling.validate();
        return dataset_data(rao::read_wamit_tables(prefix, scaling));
      },
      py::arg("prefix"), py::arg("rho"), py::arg("g"), py::arg("length"));
  module.def(
      "read_netcdf_data",
      [](const std::filesystem::path& path) { return dataset_data(rao::read_netcdf(path)); },
      py::arg("path"));
}

}  // namespace hydrobem::python
