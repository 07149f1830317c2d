// `hydrobem simulate SIM.toml [--quiet] [--json]`: the time-domain stepper (timedomain/).
// Reads the simulation file (timedomain/simulation_file.hpp), runs it, writes the CSV time series
// and the SVG plots named in [output], and prints a summary: radiation memory, fit quality, the
// radiation model used (state space or direct convolution) and why,
// Kramers-Kronig check, the step-size check, the mean drift force and the largest motions.
// Warnings go to stderr.
//
//   hydrobem simulate cases/cylinder_decay/decay.toml
//   hydrobem simulate run.toml --json > summary.json
#include <chrono>
#include <iostream>
#include <string>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "timedomain/simulation_file.hpp"
#include "timedomain/simulation_run.hpp"
#include "timedomain/time_series_plots.hpp"

namespace hydrobem::app {
namespace {

struct SimulateArguments {
  std::string file;
  bool quiet = false;
  bool json = false;
};

void run_simulate(const SimulateArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const timedomain::SimulationFile sim = timedomain::read_simulation_file(args.file);
  const timedomain::SimulationRun run = timedomain::run_simulation(sim);
  if (!sim.output.empty()) timedomain::write_time_series_csv(sim.output, run.result);
  const bool drift = run.drift.values.cols() > 0;
  std::vector<std::string> plots;
  if (!sim.plots.empty())
    for (const auto& path : timedomain::write_simulation_plots(run.result, drift ? &run.drift : nullptr, sim.plots))
      plots.push_back(path.string());
  const timedomain::Vector6d mean_drift =
      drift ? timedomain::Vector6d(run.drift.values.rowwise().mean()) : timedomain::Vector6d::Zero();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const auto& warning : run.warnings) print_warning(warning);
  timedomain::Vector6d largest = timedomain::Vector6d::Zero();
  for (const auto& x : run.result.position) largest = largest.cwiseMax(x.cwiseAbs());
  const auto& radiation = run.fit;
  const bool convolved = run.radiation.used == timedomain::RadiationModelKind::Convolution;
  const auto error_json = [](const timedomain::PredictedRaoError& e) {
    return nlohmann::json{{"amplitude", e.amplitude}, {"phase_deg", e.phase_deg}, {"text", e.describe()}};
  };
  if (args.json) {
    nlohmann::json summary = {
        {"file", args.file},
        {"output", sim.output.string()},
        {"steps", run.result.steps},
        {"time_step_s", sim.stepper.time_step},
        {"largest_stable_step_s", run.result.stability.largest_stable_step},
        {"memory_duration_s", run.memory.memory_duration},
        {"radiation_model", timedomain::to_string(run.radiation.used)},
        {"radiation_model_reason", run.radiation.reason},
        {"state_space_rao_error", run.fit.empty() ? nlohmann::json() : error_json(run.radiation.state_space)},
        {"convolution_rao_error", run.radiation.convolution_evaluated ? error_json(run.radiation.convolution) : nlohmann::json()},
        {"convolution_lags", convolved ? run.body.convolution.lags : 0},
        {"convolution_passivity_margin", convolved ? nlohmann::json(run.body.convolution.passivity_margin) : nlohmann::json()},
        {"radiation_states", radiation.size()},
        {"fit_damping_error", radiation.worst_damping_error},
        {"fit_added_mass_error", radiation.worst_added_mass_error},
        {"passivity_margin", radiation.passivity_margin},
        {"table_passivity_margin", radiation.table_passivity_margin},
        {"kramers_kronig_error", std::vector<double>(run.memory.kramers_kronig_error.data(),
                                                     run.memory.kramers_kronig_error.data() + 6)},
        {"largest_motion", std::vector<double>(largest.data(), largest.data() + 6)},
        {"mean_drift_force", std::vector<double>(mean_drift.data(), mean_drift.data() + 6)},
        {"plots", plots},
        {"wall_time_s", seconds},
        {"warnings", run.warnings}};
    print_json(summary);
    return;
  }
  if (args.quiet) return;
  std::cout << "simulated " << sim.stepper.duration << " s in " << run.result.steps << " steps of " << sim.stepper.time_step
            << " s (stable up to " << run.result.stability.largest_stable_step << " s) in " << seconds << " s\n"
            << "radiation memory " << run.memory.memory_duration << " s"
            << (run.fit.empty() ? std::string() : ", state-space fit: " + radiation.brief_report()) << "\n"
            << "radiation model: " << run.radiation.reason << "\n"
            << "Kramers-Kronig error per mode:";
  for (int i = 0; i < 6; ++i) std::cout << ' ' << run.memory.kramers_kronig_error[i];
  if (drift) {
    std::cout << "\ndrift force, time mean over the run (N, N m), " << timedomain::to_string(sim.drift->slow_drift) << ":";
    for (int i = 0; i < 6; ++i) std::cout << ' ' << mean_drift[i];
  }
  std::cout << "\nlargest |x| (m, rad):";
  for (int i = 0; i < 6; ++i) std::cout << ' ' << largest[i];
  std::cout << "\n";
  if (!sim.output.empty()) std::cout << "wrote " << sim.output.string() << "\n";
  for (const auto& path : plots) std::cout << "wrote " << path << "\n";
}

void add_simulate_command(CLI::App& app) {
  static SimulateArguments args;
  auto* cmd = app.add_subcommand("simulate", "Integrate a body's motion in time from WAMIT-format tables (Cummins equation)");
  cmd->add_option("file", args.file, "Simulation file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->add_flag("--json", args.json, "Print one JSON summary on stdout");
  cmd->callback([] { run_simulate(args); });
}

const RegisterCommand registration{"simulate", 60, &add_simulate_command};

}  // namespace
}  // namespace hydrobem::app
