// `hydrobem synthesize SPEC.toml [-o FOLDER] [--json] [--quiet]`: writes a synthetic experiment
// folder (spec/measured-data.md) from the synthesis file's model, waves, hidden effects and noise
// (diagnosis/synthesize.hpp, the time-domain synthesizer, or with [output] method =
// "exact_frequency" diagnosis/exact_synthesis.hpp; the file's keys are described in
// diagnosis/synthesis_file.cpp).
// Ask "could our gauges even detect this effect?" by synthesizing it and running `hydrobem
// diagnose` on the folder.
//
//   hydrobem synthesize cases/synthetic/roll-damping.toml
//   hydrobem diagnose cases/synthetic/results/roll-damping/
#include <iostream>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "diagnosis/exact_synthesis.hpp"
#include "diagnosis/synthesize.hpp"

namespace hydrobem::app {
namespace {

struct SynthesizeArguments {
  std::string spec;
  std::string output;
  bool quiet = false;
  bool json = false;
};

void run_synthesize(const SynthesizeArguments& args) {
  diagnosis::SynthesisFile file = diagnosis::read_synthesis_file(args.spec);
  if (!args.output.empty()) file.output_folder = std::filesystem::absolute(args.output);
  std::vector<std::string> warnings;
  if (file.method == "exact_frequency")
    diagnosis::located_in(file, [&] { diagnosis::write_exact_experiment(diagnosis::exact_spec_from(file.spec), file.output_folder); });
  else
    diagnosis::synthesize_experiment(file, &warnings);
  for (const std::string& w : warnings) print_warning(w);
  const diagnosis::SynthesisSpec& spec = file.spec;
  if (args.json) {
    nlohmann::json hidden = nlohmann::json::array();
    for (const diagnosis::Effect& e : spec.hidden) hidden.push_back({{"cause", diagnosis::to_string(e.cause)}, {"parameters", e.parameters}});
    print_json({{"folder", file.output_folder.string()},
                {"name", spec.name},
                {"waves", diagnosis::to_string(spec.waves.kind)},
                {"method", file.method},
                {"runs", spec.repeats},
                {"duration_s", spec.duration},
                {"sample_rate_hz", spec.sample_rate},
                {"decay_tests", spec.decay_tests},
                {"hidden", hidden},
                {"noise", {{"gauge_fraction", spec.noise.gauge_fraction}, {"motion_fraction", spec.noise.motion_fraction}}}});
    return;
  }
  if (args.quiet) return;
  std::cout << "wrote " << spec.repeats << " runs of " << spec.duration << " s (" << diagnosis::to_string(spec.waves.kind) << ", " << file.method << ")"
            << (spec.decay_tests ? " and the roll and pitch decay tests" : "") << " into " << file.output_folder.string() << "\n";
  for (const diagnosis::Effect& e : spec.hidden) {
    std::cout << "  hidden: " << diagnosis::to_string(e.cause);
    for (const auto& [name, value] : e.parameters) std::cout << " " << name << " = " << value;
    std::cout << "\n";
  }
}

void add_synthesize_command(CLI::App& app) {
  static SynthesizeArguments args;
  auto* cmd = app.add_subcommand("synthesize", "Write a synthetic experiment folder with chosen hidden effects and sensor noise");
  cmd->add_option("spec", args.spec, "Synthesis file (TOML: [model], [waves], [[effects]], [noise], [output])")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args.output, "Experiment folder to write (default: the file's output.folder)");
  cmd->add_flag("--quiet", args.quiet, "Print nothing but warnings and errors");
  cmd->add_flag("--json", args.json, "Print one JSON summary on stdout");
  cmd->callback([] { run_synthesize(args); });
}

const RegisterCommand registration{"synthesize", 78, &add_synthesize_command};

}  // namespace
}  // namespace hydrobem::app
