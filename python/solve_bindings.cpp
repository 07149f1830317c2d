// `solve`: the run workflow of `hydrobem solve` (run/run_pipeline.hpp), from a run file or a WAMIT
// input set (run/run_file.hpp, run/run_from_wamit.hpp) or from a RunSpec made of Python objects
// (checked by run::validate). The sweep runs without the GIL; `progress(done, total)` is called
// with it after each step, and a Ctrl-C seen then stops the run between frequencies as SIGINT stops
// the command line (run_case's Cancellation; nothing is written, KeyboardInterrupt is raised).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "core/cancellation.hpp"
#include "core/error.hpp"
#include "core/progress_text.hpp"
#include "python/bindings.hpp"
#include "python/dataset.hpp"
#include "run/run_file.hpp"
#include "run/run_from_wamit.hpp"
#include "run/run_pipeline.hpp"

namespace py = pybind11;

namespace hydrobem::python {
namespace {

using Progress = std::optional<std::function<void(std::size_t, std::size_t)>>;

run::RunResult run_with_progress(const run::RunSpec& spec, const Progress& progress) {
  Cancellation cancel;
  std::optional<py::error_already_set> raised;  // by the progress callback or a Ctrl-C
  const auto report = [&](std::size_t done, std::size_t total) {
    const py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (progress) (*progress)(done, total);
    } catch (py::error_already_set& error) {
      if (!raised) raised.emplace(std::move(error));
      cancel.request();
    }
  };
  try {
    const py::gil_scoped_release no_gil;
    return run::run_case(spec, report, &cancel);
  } catch (const Cancelled&) {
    if (raised) throw std::move(*raised);
    throw;
  }
}

// The run's results: the dataset, and what the command line prints as warnings.
py::dict result_dict(const run::RunResult& r) {
  py::list failed;
  for (const auto& f : r.failed) failed.append(py::make_tuple(f.omega, f.reason));
  py::list rao_failures;
  for (const auto& f : r.raos.failures) rao_failures.append(f.describe());
  py::dict out;
  out["dataset"] = dataset_data(r.database);
  out["failed"] = failed;
  out["rao_failures"] = rao_failures;
  out["warnings"] = r.warnings;
  return out;
}

py::dict solve_spec(const run::RunSpec& spec, const Progress& progress, bool write) {
  const run::RunResult result = run_with_progress(spec, progress);
  if (result.database.frequency_count() == 0) {
    std::string reasons;
    for (const auto& f : result.failed) {
      reasons += "; omega = " + std::to_string(f.omega) + " rad/s: " + f.reason;
    }
    throw NumericalError("no frequency could be solved" + reasons);
  }
  if (write) run::write_outputs(spec, result);
  return result_dict(result);
}

// A run file or a WAMIT input set, as `hydrobem solve RUN [-o OUTPUT]` reads it.
run::RunSpec spec_from_file(const std::filesystem::path& path,
                            const std::optional<std::filesystem::path>& output) {
  if (run::is_wamit_input(path)) {
    return run::run_spec_from_wamit(path, output.value_or(path.parent_path() / "hydrobem"));
  }
  run::RunSpec spec = run::read_run_file(path);
  if (output) spec.output_folder = *output;
  return spec;
}

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> optional_vector(const std::optional<Eigen::VectorXd>& v,
                                                            const char* field) {
  if (!v) return std::nullopt;
  if (v->size() != N) {
    throw InputError("", 0, field, "must have " + std::to_string(N) + " entries");
  }
  return Eigen::Matrix<double, N, 1>(*v);
}

run::RunSpec spec_from_objects(const py::kwargs& k) {
  run::RunSpec spec;
  const auto get = [&](const char* key) -> py::object {
    return k.contains(key) ? py::object(k[key]) : py::object(py::none());
  };
  const auto has = [&](const char* key) { return !get(key).is_none(); };
  if (has("title")) spec.title = get("title").cast<std::string>();
  run::BodySpec& body = spec.bodies.emplace_back();  // one body (several: a run file's [[bodies]])
  body.mesh.given = get("mesh").cast<meshes::Mesh>();
  body.mesh.use_symmetry = !has("symmetry") || get("symmetry").cast<bool>();
  spec.omega = get("omega").cast<std::vector<double>>();
  spec.headings_deg = get("headings").cast<std::vector<double>>();
  if (has("depth")) spec.depth = get("depth").cast<double>();
  if (has("rho")) spec.rho = get("rho").cast<double>();
  if (has("g")) spec.g = get("g").cast<double>();
  if (has("mass")) body.mass.mass = get("mass").cast<double>();
  body.mass.cog = optional_vector<3>(get("cog").cast<std::optional<Eigen::VectorXd>>(), "mass.cog");
  body.mass.gyration_radii = optional_vector<3>(
      get("gyration_radii").cast<std::optional<Eigen::VectorXd>>(), "mass.gyration_radii");
  body.mass.inertia = get("inertia").cast<std::optional<Eigen::Matrix3d>>();
  if (has("external_damping")) body.external_damping = get("external_damping").cast<Eigen::MatrixXd>();
  if (has("external_stiffness"))
    body.external_stiffness = get("external_stiffness").cast<Eigen::MatrixXd>();
  if (has("quadratic_damping"))
    body.quadratic_damping = get("quadratic_damping").cast<Eigen::VectorXd>();
  if (has("wave_amplitude")) spec.wave_amplitude = get("wave_amplitude").cast<double>();
  if (has("lid")) spec.remove_irregular_frequencies = get("lid").cast<bool>();
  if (has("lid_panel_size")) spec.lid_panel_size = get("lid_panel_size").cast<double>();
  if (has("limits")) spec.frequency_limits = get("limits").cast<bool>();
  if (has("drift")) spec.mean_drift = get("drift").cast<bool>();
  if (has("method")) {
    try {
      spec.solver_method = panel::solve_method_from_string(get("method").cast<std::string>());
    } catch (const InputError& error) {
      throw InputError("", 0, "solver.method", error.message());
    }
  }
  if (has("hydrostatics")) {
    try {
      spec.hydrostatics =
          meshes::hydrostatics_integration_from_string(get("hydrostatics").cast<std::string>());
    } catch (const InputError& error) {
      throw InputError("", 0, "solver.hydrostatics", error.message());
    }
  }
  if (has("field_points")) {
    const Eigen::MatrixXd points = get("field_points").cast<Eigen::MatrixXd>();
    if (points.cols() != 3) throw InputError("", 0, "field_points.points", "must be (P, 3)");
    for (Eigen::Index i = 0; i < points.rows(); ++i) spec.field_points.emplace_back(points.row(i));
  }
  if (has("field_velocities")) spec.field_point_velocities = get("field_velocities").cast<bool>();
  if (has("output")) spec.output_folder = get("output").cast<std::filesystem::path>();
  spec.output_prefix = has("prefix") ? get("prefix").cast<std::string>() : "hydrobem";
  if (has("formats")) {
    spec.formats.clear();
    for (const auto& name : get("formats").cast<std::vector<std::string>>()) {
      try {
        spec.formats.push_back(run::output_format_from_string(name));
      } catch (const InputError& error) {  // named as the run file's key
        throw InputError("", 0, "output.formats", error.message());
      }
    }
  }
  run::validate(spec);
  return spec;
}

}  // namespace

void bind_solve(py::module_& module) {
  module.def(
      "solve_file",
      [](const std::filesystem::path& path, const std::optional<std::filesystem::path>& output,
         const Progress& progress, bool write) {
        return solve_spec(spec_from_file(path, output), progress, write);
      },
      py::arg("path"), py::arg("output"), py::arg("progress"), py::arg("write"));
  module.def(
      "solve_objects",
      [](const Progress& progress, const py::kwargs& objects) {
        const run::RunSpec spec = spec_from_objects(objects);
        return solve_spec(spec, progress, !spec.output_folder.empty());
      },
      py::arg("progress"));
  module.def("progress_text", &progress_text, py::arg("label"), py::arg("done"), py::arg("total"),
             py::arg("elapsed_s"), py::arg("resumed") = 0);
}

}  // namespace hydrobem::python
