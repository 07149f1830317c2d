// `hydrobem replay EXPERIMENT/ [-o DIR] [--calibration SIM.toml] [--method time|frequency]
// [--gauge NAME] [--heading DEG] [--heading-spread DEG] [--band-edges F0,F1,...] [--json]
// [--quiet]`: every run replayed from its gauge record and compared with the measured motions
// (experiments/replay_workflow.hpp), also at heading -+ spread, and per frequency band (Hz) when
// band edges are given. The model is the experiment's ship, or the one of a simulation file
// (e.g. the one `hydrobem calibrate` writes). Writes misfit.csv and per run a CSV and an SVG
// into DIR (default EXPERIMENT/results).
//
//   hydrobem replay my-experiment/ --calibration my-experiment/results/calibrated_simulation.toml
//   hydrobem replay seed/ --heading 250 --heading-spread 10 --band-edges 0,1.5,5   # the seed's Figures 6-7
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "experiments/records_rao_workflow.hpp"
#include "experiments/replay_workflow.hpp"

namespace hydrobem::app {
namespace {

struct ReplayArguments {
  std::string experiment;
  std::string output;
  std::string calibration;
  std::string tables;
  std::string method = "time";
  std::string gauge;
  std::optional<double> heading;
  double heading_spread = 0.0;
  std::vector<double> band_edges;  // Hz
  bool quiet = false;
  bool json = false;
};

void run_replay(const ReplayArguments& args) {
  const std::vector<experiments::SpectrumBand> bands =
      args.band_edges.empty() ? std::vector<experiments::SpectrumBand>{} : experiments::bands_from_edges(args.band_edges, "--band-edges");
  const experiments::Experiment experiment = experiments::load_experiment(args.experiment);
  const experiments::ShipModel ship =
      args.calibration.empty()
          ? experiments::ship_model_from_experiment(experiment, args.tables.empty() ? std::nullopt : std::optional<std::filesystem::path>(args.tables))
          : experiments::ship_model_from_simulation_file(args.calibration);
  experiments::ReplayWorkflowOptions options;
  options.method = experiments::replay_method_from_string(args.method);
  if (!args.gauge.empty()) options.gauge = args.gauge;
  options.heading_deg = args.heading;
  options.heading_spread_deg = args.heading_spread;
  for (const auto& b : bands) options.misfit.bands.push_back({2.0 * std::numbers::pi * b.f_min_hz, 2.0 * std::numbers::pi * b.f_max_hz});
  std::vector<experiments::RunReplay> replays;
  Progress progress("run", experiment.runs.size(), progress_wanted(args.quiet || args.json));
  for (const auto& run : experiment.runs) {
    replays.push_back(experiments::replay_run(ship, experiment, run, options));
    progress.update(replays.size());
  }
  progress.finish();
  const std::filesystem::path folder = args.output.empty() ? experiment.folder / "results" : std::filesystem::path(args.output);
  const std::vector<std::filesystem::path> files = experiments::write_replays(replays, experiment, folder);

  for (const auto& w : experiment.warnings) print_warning(w);
  for (const auto& w : ship.hydrodynamics->warnings) print_warning(w);
  for (const auto& r : replays)
    for (const auto& w : r.replay.warnings) print_warning(r.file.filename().string() + ": " + w);
  if (args.json) {
    auto modes_of = [](const std::vector<experiments::ModeMisfit>& misfits) {
      nlohmann::json modes = nlohmann::json::object();
      for (const auto& m : misfits) {
        nlohmann::json bands = nlohmann::json::array();
        for (const auto& b : m.misfit.bands)
          bands.push_back({{"f_min_hz", b.band.omega_min / (2.0 * std::numbers::pi)},
                           {"f_max_hz", b.band.omega_max / (2.0 * std::numbers::pi)},
                           {"residual", b.residual},
                           {"amplitude_ratio", b.amplitude_ratio},
                           {"measured_share", b.measured_share}});
        modes[experiments::to_string(m.mode)] = {{"nrmse", m.misfit.nrmse},
                                                 {"correlation", m.misfit.correlation},
                                                 {"amplitude_ratio", m.misfit.amplitude_ratio},
                                                 {"period_ratio", m.misfit.period_ratio},
                                                 {"bands", bands}};
      }
      return modes;
    };
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : replays) {
      nlohmann::json spread = nlohmann::json::array();
      for (const auto& h : r.spread) spread.push_back({{"heading_deg", h.heading_deg}, {"modes", modes_of(h.misfits)}});
      runs.push_back({{"file", r.file.string()}, {"gauge", r.gauge}, {"heading_deg", r.heading_deg}, {"modes", modes_of(r.misfits)}, {"spread", spread}});
    }
    nlohmann::json file_list = nlohmann::json::array();
    for (const auto& f : files) file_list.push_back(f.string());
    print_json({{"experiment", experiment.folder.string()}, {"method", args.method}, {"runs", runs}, {"files", file_list}});
    return;
  }
  if (args.quiet) return;
  for (const auto& r : replays) {
    std::cout << r.file.filename().string() << " (gauge " << r.gauge << ", heading " << r.heading_deg << " deg):";
    for (const auto& m : r.misfits) std::cout << "  " << experiments::to_string(m.mode) << " NRMSE " << m.misfit.nrmse << " r " << m.misfit.correlation;
    std::cout << "\n";
    for (const auto& h : r.spread) {
      std::cout << "  at " << h.heading_deg << " deg:";
      for (const auto& m : h.misfits) std::cout << "  " << experiments::to_string(m.mode) << " NRMSE " << m.misfit.nrmse << " r " << m.misfit.correlation;
      std::cout << "\n";
    }
  }
  std::cout << "wrote " << files.size() << " files into " << folder.string() << "\n";
}

void add_replay_command(CLI::App& app) {
  static ReplayArguments args;
  auto* cmd = app.add_subcommand("replay", "Replay an experiment's runs from their gauge records and compare with the measured motions");
  cmd->add_option("experiment", args.experiment, "Experiment folder (experiment.toml, runs/)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args.output, "Output folder (default EXPERIMENT/results)");
  cmd->add_option("--calibration", args.calibration, "Simulation file with the model (e.g. from `hydrobem calibrate`)")->check(CLI::ExistingFile);
  cmd->add_option("--tables", args.tables, "WAMIT-format tables prefix, instead of the experiment's ship.tables");
  cmd->add_option("--method", args.method, "time (the stepper, with quadratic damping) or frequency (linear, FFT)");
  cmd->add_option("--gauge", args.gauge, "Gauge to replay from (default: the first gauge of each record)");
  cmd->add_option("--heading", args.heading, "Wave heading (deg, propagation direction CCW from +x) for every run");
  cmd->add_option("--heading-spread", args.heading_spread, "Also replay at heading -+ this (deg), for the plots");
  cmd->add_option("--band-edges", args.band_edges, "Also compare per frequency band: edges in Hz, ascending (e.g. 0,1.5,5)")
      ->delimiter(',');
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->add_flag("--json", args.json, "Print one JSON summary on stdout");
  cmd->callback([] { run_replay(args); });
}

const RegisterCommand registration{"replay", 72, &add_replay_command};

}  // namespace
}  // namespace hydrobem::app
