// The time-domain stepper on a simulation file (timedomain/simulation_run.hpp: its time series and
// timedomain/simulation_summary.hpp's summary, the JSON of `hydrobem simulate --json`) and the
// diagnosis of an experiment folder (diagnosis/diagnosis.hpp: diagnosis/report.hpp's to_json, the
// JSON of `hydrobem diagnose --json`), as `hydrobem simulate` and `hydrobem diagnose` run them.
// The JSON goes to Python as its text, which hydrobem/__init__.py parses: the same keys and values.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <optional>

#include "core/error.hpp"
#include "diagnosis/diagnosis.hpp"
#include "diagnosis/report.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/ship_model.hpp"
#include "python/bindings.hpp"
#include "python/conversions.hpp"
#include "rao/capytaine_layout.hpp"
#include "run/run_pipeline.hpp"
#include "timedomain/simulation_file.hpp"
#include "timedomain/simulation_run.hpp"
#include "timedomain/simulation_summary.hpp"

namespace py = pybind11;

namespace hydrobem::python {
namespace {

// Samples x modes (6 x NBODY) of a per-sample list of mode vectors.
Eigen::MatrixXd by_sample(const std::vector<Eigen::VectorXd>& series) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(series.size()), series.empty() ? 6 : series.front().size());
  for (std::size_t k = 0; k < series.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = series[k];
  return out;
}

py::dict simulate(const std::filesystem::path& file) {
  const auto start = std::chrono::steady_clock::now();
  const timedomain::SimulationFile sim = timedomain::read_simulation_file(file);
  std::optional<timedomain::SimulationRun> run;
  {
    const py::gil_scoped_release no_gil;
    run.emplace(timedomain::run_simulation(sim));
  }
  const auto plots = timedomain::write_simulation_outputs(sim, *run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const timedomain::SimulationResult& r = run->result;
  py::dict out;
  out["summary"] = timedomain::simulation_summary(file, sim, *run, plots, seconds).dump();
  out["time"] = vector_array(Eigen::Map<const Eigen::VectorXd>(
      r.time.data(), static_cast<Eigen::Index>(r.time.size())));
  out["position"] = matrix_array(by_sample(r.position));
  out["velocity"] = matrix_array(by_sample(r.velocity));
  std::vector<std::string> dofs;
  for (std::size_t mode = 0; mode < 6; ++mode) dofs.push_back(rao::dof_label(mode));
  out["dofs"] = dofs;  // named as in the frequency-domain Dataset
  out["channel_names"] = r.channel_names;
  out["channels"] = matrix_array(r.channels);
  if (run->drift.values.cols() > 0) {
    out["drift_start"] = run->drift.start;
    out["drift_step"] = run->drift.step;
    out["drift_force"] = matrix_array(run->drift.values.transpose());
  }
  out["warnings"] = run->warnings;
  return out;
}

using Progress = std::optional<std::function<void(int, int)>>;

py::dict diagnose(const std::filesystem::path& folder,
                  const std::optional<std::vector<std::string>>& causes,
                  const std::optional<int>& max_causes,
                  const std::optional<std::filesystem::path>& tables,
                  const std::optional<std::string>& gauge, const std::optional<double>& heading,
                  const std::optional<std::filesystem::path>& report, const Progress& progress) {
  diagnosis::DiagnosisOptions options;
  if (causes) {
    options.candidates.clear();
    for (const auto& name : *causes) {
      try {
        options.candidates.push_back(diagnosis::cause_from_string(name));
      } catch (const InputError& error) {
        throw InputError("", 0, "causes", error.message());
      }
    }
  }
  if (max_causes) options.max_causes = *max_causes;
  if (gauge) options.gauge = *gauge;
  options.heading_deg = heading;
  options.validate();
  experiments::Experiment experiment = experiments::load_experiment(folder);
  if (experiment.ship.run_file) {  // as `hydrobem diagnose` (apps/diagnose_command.cpp)
    const meshes::MainDimensions d = run::run_file_main_dimensions(*experiment.ship.run_file);
    experiment.ship.take_missing_dimensions(d.length, d.beam, d.draft, "the wetted hull of its run file " + experiment.ship.run_file->string());
  }
  const experiments::ShipModel ship = experiments::ship_model_from_experiment(experiment, tables);
  std::vector<std::string> warnings = experiment.warnings;
  warnings.insert(warnings.end(), ship.hydrodynamics->warnings.begin(),
                  ship.hydrodynamics->warnings.end());
  // The progress is reported from the diagnosis's worker threads (one at a time), where no
  // exception may escape: an error of the callback (a Ctrl-C among them) is raised at the end.
  std::optional<py::error_already_set> raised;
  std::optional<diagnosis::Diagnosis> result;
  {
    const py::gil_scoped_release no_gil;
    result.emplace(diagnosis::diagnose(
        experiment, ship, options, [&](int done, int total, const std::string&) {
          const py::gil_scoped_acquire gil;
          try {
            if (progress && !raised) (*progress)(done, total);
          } catch (py::error_already_set& error) {
            raised.emplace(std::move(error));
          }
        }));
  }
  if (raised) throw std::move(*raised);
  warnings.insert(warnings.end(), result->warnings.begin(), result->warnings.end());
  std::vector<std::filesystem::path> files;
  if (report) files = diagnosis::write_report(*result, experiment, ship, *report, options);
  py::dict out;
  out["report"] = diagnosis::to_json(*result).dump();
  out["files"] = files;
  out["warnings"] = warnings;
  return out;
}

}  // namespace

void bind_experiments(py::module_& module) {
  module.def("simulate", &simulate, py::arg("file"));
  module.def("diagnose", &diagnose, py::arg("folder"), py::arg("causes"), py::arg("max_causes"),
             py::arg("tables"), py::arg("gauge"), py::arg("heading"), py::arg("report"),
             py::arg("progress"));
}

}  // namespace hydrobem::python
