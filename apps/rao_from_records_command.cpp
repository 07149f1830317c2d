// `hydrobem rao-from-records EXPERIMENT/ [-o DIR] [--calibration SIM.toml] [--gauge NAME]
// [--heading DEG] [--heading-range DEG] [--segment N] [--peaks N] [--band-edges F0,F1,...]
// [--json] [--quiet]`: RAOs estimated from the runs' records, by the seed's 10-peak DFT ratio and
// by the pooled cross-spectral H1 with coherence and confidence intervals, tabled and plotted
// against the model's computed RAOs over a heading range (the seed's Figures 12-13), and the
// amplitude spectra of the gauge and the motions of every run in frequency bands (Hz; default
// the seed's 0-1.5 and 1.5-5 Hz: its Figures 9-11) (experiments/records_rao_workflow.hpp).
//
//   hydrobem rao-from-records my-experiment/ --heading-range 10
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "experiments/records_rao_workflow.hpp"
#include "experiments/ship_model.hpp"

namespace hydrobem::app {
namespace {

struct RaoFromRecordsArguments {
  std::string experiment;
  std::string output;
  std::string calibration;
  std::string tables;
  std::string gauge;
  std::optional<double> heading;
  double heading_range = 10.0;
  int segment = 0;
  int peaks = 10;
  std::vector<double> band_edges{0.0, 1.5, 5.0};
  bool quiet = false;
  bool json = false;
};

void run_rao_from_records(const RaoFromRecordsArguments& args) {
  const std::vector<experiments::SpectrumBand> bands = experiments::bands_from_edges(args.band_edges, "--band-edges");
  const experiments::Experiment experiment = experiments::load_experiment(args.experiment);
  const experiments::ShipModel ship =
      args.calibration.empty()
          ? experiments::ship_model_from_experiment(experiment, args.tables.empty() ? std::nullopt : std::optional<std::filesystem::path>(args.tables))
          : experiments::ship_model_from_simulation_file(args.calibration);
  experiments::RecordsRaoWorkflowOptions options;
  if (!args.gauge.empty()) options.gauge = args.gauge;
  options.heading_deg = args.heading;
  options.heading_range_deg = args.heading_range;
  options.welch.segment_length = args.segment;
  options.peaks.peak_count = args.peaks;
  const experiments::RecordsRaoOutcome outcome = experiments::estimate_raos_from_records(ship, experiment, options);
  const std::filesystem::path folder = args.output.empty() ? experiment.folder / "results" : std::filesystem::path(args.output);
  std::vector<std::filesystem::path> files = experiments::write_records_raos(outcome, folder);
  experiments::AmplitudeSpectraOptions spectra_options;
  spectra_options.gauge = options.gauge;
  spectra_options.modes = options.modes;
  spectra_options.bands = bands;
  const auto spectra = experiments::amplitude_spectra(experiment, spectra_options);
  for (const auto& f : experiments::write_amplitude_spectra(spectra, spectra_options.bands, folder)) files.push_back(f);

  for (const auto& w : experiment.warnings) print_warning(w);
  if (args.json) {
    nlohmann::json modes = nlohmann::json::object();
    for (const auto& m : outcome.modes) {
      double coherence = 0.0;
      for (double c : m.h1.coherence) coherence = std::max(coherence, c);
      modes[experiments::to_string(m.mode)] = {{"segments", m.h1.segments},
                                               {"effective_averages", m.h1.effective_averages},
                                               {"resolution_rad_s", m.h1.resolution},
                                               {"largest_coherence", coherence}};
    }
    nlohmann::json file_list = nlohmann::json::array();
    for (const auto& f : files) file_list.push_back(f.string());
    print_json({{"experiment", experiment.folder.string()}, {"heading_deg", outcome.nominal_heading_deg}, {"modes", modes}, {"files", file_list}});
    return;
  }
  if (args.quiet) return;
  for (const auto& m : outcome.modes)
    std::cout << experiments::to_string(m.mode) << ": H1 from " << m.h1.segments << " pooled segments (" << m.h1.effective_averages
              << " effective averages, resolution " << m.h1.resolution << " rad/s), " << m.peaks.size() << " runs x "
              << options.peaks.peak_count << " peaks\n";
  for (const auto& f : files) std::cout << "wrote " << f.string() << "\n";
}

void add_rao_from_records_command(CLI::App& app) {
  static RaoFromRecordsArguments args;
  auto* cmd = app.add_subcommand("rao-from-records", "Estimate RAOs from an experiment's records (10-peak DFT and cross-spectral H1)");
  cmd->add_option("experiment", args.experiment, "Experiment folder (experiment.toml, runs/)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args.output, "Output folder (default EXPERIMENT/results)");
  cmd->add_option("--calibration", args.calibration, "Simulation file with the model for the computed RAOs")->check(CLI::ExistingFile);
  cmd->add_option("--tables", args.tables, "WAMIT-format tables prefix, instead of the experiment's ship.tables");
  cmd->add_option("--gauge", args.gauge, "Gauge (default: the first gauge of each record)");
  cmd->add_option("--heading", args.heading, "Wave heading (deg) for every run");
  cmd->add_option("--heading-range", args.heading_range, "Computed RAOs at heading -+ this (deg), every 5 deg")->check(CLI::NonNegativeNumber);
  cmd->add_option("--segment", args.segment, "Welch segment length (samples; 0 = 2/9 of the shortest run)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--peaks", args.peaks, "Number of DFT peaks per run for the seed's estimator")->check(CLI::PositiveNumber);
  cmd->add_option("--band-edges", args.band_edges, "Edges (Hz) of the amplitude spectra's panels, ascending (default 0,1.5,5)")
      ->delimiter(',');
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->add_flag("--json", args.json, "Print one JSON summary on stdout");
  cmd->callback([] { run_rao_from_records(args); });
}

const RegisterCommand registration{"rao-from-records", 71, &add_rao_from_records_command};

}  // namespace
}  // namespace hydrobem::app
