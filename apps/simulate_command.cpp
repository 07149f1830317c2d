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
#include "timedomain/simulation_summary.hpp"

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
  const std::vector<std::filesystem::path> plots = timedomain::write_simulation_outputs(sim, run);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const auto& warning : run.warnings) print_warning(warning);
  if (args.json) {
    print_json(timedomain::simulation_summary(args.file, sim, run, plots, seconds));
    return;
  }
  if (args.quiet) return;
  const bool drift = run.drift.values.cols() > 0;
  const Eigen::VectorXd mean_drift = timedomain::mean_drift_force(run);
  const Eigen::VectorXd largest = timedomain::largest_motion(run.result);
  const auto& radiation = run.fit;
  std::cout << "simulated " << sim.stepper.duration << " s in " << run.result.steps << " steps of " << sim.stepper.time_step
            << " s (stable up to " << run.result.stability.largest_stable_step << " s) in " << seconds << " s\n"
            << "radiation memory " << run.memory.memory_duration << " s"
            << (run.fit.empty() ? std::string() : ", state-space fit: " + radiation.brief_report()) << "\n"
            << "radiation model: " << run.radiation.reason << "\n"
            << "Kramers-Kronig error per mode:";
  for (Eigen::Index i = 0; i < run.memory.kramers_kronig_error.size(); ++i) std::cout << ' ' << run.memory.kramers_kronig_error[i];
  if (drift) {
    std::cout << "\ndrift force, time mean over the run (N, N m), " << timedomain::to_string(sim.drift->slow_drift) << ":";
    for (Eigen::Index i = 0; i < mean_drift.size(); ++i) std::cout << ' ' << mean_drift[i];
  }
  std::cout << "\nlargest |x| (m, rad):";
  for (Eigen::Index i = 0; i < largest.size(); ++i) std::cout << ' ' << largest[i];
  std::cout << "\n";
  if (!sim.output.empty()) std::cout << "wrote " << sim.output.string() << "\n";
  for (const auto& path : plots) std::cout << "wrote " << path.string() << "\n";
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
