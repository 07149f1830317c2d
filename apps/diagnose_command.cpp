// `hydrobem diagnose EXPERIMENT/ [--json REPORT.json] [--report DIR] [--causes a,b,...]
// [--max-causes N] [--tables PREFIX] [--gauge NAME] [--heading DEG] [--quiet]`: what the plain
// model gets wrong on an experiment's repeats, the cause that explains it, the extended model and
// the gain (diagnosis/diagnosis.hpp). Prints a short summary; --json writes the spec's report
// (spec/measured-data.md; "-" prints it on stdout instead), --report writes the report folder
// (diagnosis/report.hpp: report.md, candidates.csv, plots, the extended model).
//
//   hydrobem diagnose my-experiment/ --json diagnosis.json --report my-experiment/diagnosis
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "run/run_pipeline.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text_reader.hpp"
#include "diagnosis/report.hpp"
#include "meshes/mesh_operations.hpp"

namespace hydrobem::app {
namespace {

struct DiagnoseArguments {
  std::string experiment;
  std::string json;
  std::string report;
  std::string causes;
  std::optional<int> max_causes;
  std::string tables;
  std::string gauge;
  std::optional<double> heading;
  bool quiet = false;
};

std::vector<diagnosis::Cause> parse_causes(const std::string& list) {
  std::vector<diagnosis::Cause> causes;
  for (const std::string_view field : split_on(list, ',')) {
    const std::string name(trim(field));
    if (name.empty()) continue;
    try {
      causes.push_back(diagnosis::cause_from_string(name));
    } catch (const InputError& error) {
      throw InputError("", 0, "--causes", error.message());
    }
  }
  if (causes.empty()) throw InputError("", 0, "--causes", "names no cause: give a comma-separated list, e.g. heading_offset,gm_error");
  return causes;
}

std::string errors_text(const diagnosis::ModeErrors& errors) {
  std::ostringstream s;
  s.precision(3);
  for (const auto& [mode, value] : errors) s << "  " << experiments::to_string(mode) << " " << value;
  return s.str();
}

void print_summary(const diagnosis::Diagnosis& d) {
  std::cout.precision(3);
  std::cout << "baseline " << d.metric << ":" << errors_text(d.baseline) << "\n";
  std::cout << "noise floor:" << errors_text(d.noise_floor) << "\n";
  std::cout << "cause: " << diagnosis::to_string(d.cause) << "\n";
  if (!d.alternatives.empty()) {
    std::cout << "not distinguishable from it:";
    for (diagnosis::Cause c : d.alternatives) std::cout << " " << diagnosis::to_string(c);
    std::cout << "\n";
  }
  for (const diagnosis::CandidateFit& f : d.findings) {
    std::cout << "finding " << diagnosis::to_string(f.effects.back().cause) << ":";
    for (const diagnosis::FittedParameter& p : f.parameters) std::cout << "  " << diagnosis::parameter_text(p);
    std::cout << "\n  held-out " << d.metric << ":" << errors_text(f.error_after) << "\n  " << f.evidence << "\n";
  }
  if (d.findings.empty()) {
    std::cout << "no extension improves the held-out error beyond what fitting noise explains\n";
    return;
  }
  std::cout << "gain (baseline -> extended model, held out):";
  for (const auto& [mode, after] : d.findings.back().error_after) {
    const auto before = d.baseline.find(mode);
    if (before != d.baseline.end()) std::cout << "  " << experiments::to_string(mode) << " " << before->second << " -> " << after;
  }
  std::cout << "\n";
}

void run_diagnose(const DiagnoseArguments& args) {
  diagnosis::DiagnosisOptions options;
  if (!args.causes.empty()) options.candidates = parse_causes(args.causes);
  if (args.max_causes) options.max_causes = *args.max_causes;
  if (!args.gauge.empty()) options.gauge = args.gauge;
  options.heading_deg = args.heading;
  options.validate();
  experiments::Experiment experiment = experiments::load_experiment(args.experiment);
  // [ship] run = "ship.toml" without length_m, beam_m and draft_m: the suction takes the run
  // file's wetted hull (the spec: "the suction needs them or a run file").
  if (experiment.ship.run_file) {
    const meshes::MainDimensions d = run::run_file_main_dimensions(*experiment.ship.run_file);
    experiment.ship.take_missing_dimensions(d.length, d.beam, d.draft, "the wetted hull of its run file " + experiment.ship.run_file->string());
  }
  const experiments::ShipModel ship = experiments::ship_model_from_experiment(
      experiment, args.tables.empty() ? std::nullopt : std::optional<std::filesystem::path>(args.tables));
  for (const auto& w : experiment.warnings) print_warning(w);
  for (const auto& w : ship.hydrodynamics->warnings) print_warning(w);

  const bool to_stdout = args.json == "-";
  std::optional<Progress> progress;
  const bool show = progress_wanted(args.quiet || to_stdout);
  const diagnosis::Diagnosis diagnosis =
      diagnosis::diagnose(experiment, ship, options, [&](int done, int total, const std::string&) {
        if (!progress) progress.emplace("diagnosis step", static_cast<std::size_t>(total), show);
        progress->update(static_cast<std::size_t>(done));
      });
  if (progress) progress->finish();
  for (const auto& w : diagnosis.warnings) print_warning(w);

  std::vector<std::filesystem::path> files;
  if (!args.report.empty()) files = diagnosis::write_report(diagnosis, experiment, ship, args.report, options);
  const nlohmann::json report = diagnosis::to_json(diagnosis);
  if (to_stdout) {
    print_json(report);
    return;
  }
  if (!args.json.empty()) write_file_atomically(args.json, [&](std::ostream& s) { s << report.dump(2) << '\n'; });
  if (args.quiet) return;
  print_summary(diagnosis);
  if (!args.json.empty()) std::cout << "wrote " << args.json << "\n";
  if (!files.empty()) std::cout << "wrote " << files.size() << " files into " << args.report << " (report.md first)\n";
}

void add_diagnose_command(CLI::App& app) {
  static DiagnoseArguments args;
  auto* cmd = app.add_subcommand("diagnose", "Find what the model gets wrong on an experiment's repeats, name the cause, extend the model and measure the gain");
  cmd->add_option("experiment", args.experiment, "Experiment folder (experiment.toml, runs/)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--json", args.json, "Write the diagnosis as JSON (spec/measured-data.md) to this file; - prints it on stdout");
  cmd->add_option("--report", args.report, "Write report.md, candidates.csv, plots and the extended model into this folder");
  cmd->add_option("--causes", args.causes, "Comma-separated causes to try (default: all), e.g. viscous_roll_damping,heading_offset");
  cmd->add_option("--max-causes", args.max_causes, "Causes at once in the extended model (1 = single causes only; default 2)");
  cmd->add_option("--tables", args.tables, "WAMIT-format tables prefix, instead of the experiment's ship.tables");
  cmd->add_option("--gauge", args.gauge, "Gauge to replay from (default: the first gauge of each record)");
  cmd->add_option("--heading", args.heading, "Nominal wave heading (deg, propagation direction CCW from +x) for every run");
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->callback([] { run_diagnose(args); });
}

const RegisterCommand registration{"diagnose", 76, &add_diagnose_command};

}  // namespace
}  // namespace hydrobem::app
