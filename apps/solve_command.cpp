// `hydrobem solve RUN [--quiet] [--json] [-o DIR] [--resume]`: one run from a TOML run file
// (run/run_file.hpp) or from an unchanged WAMIT input set (case.pot or fnames.wam,
// run/run_from_wamit.hpp), through run/run_pipeline.hpp, then a summary. Under an MPI launcher
// the ranks share the frequencies (run/frequency_distribution.hpp) and rank 0 alone prints and
// writes, the same files as one process.
//
//   hydrobem solve cases/esso-osaka/run.toml
//   hydrobem solve tests/data/wamit/01_hemisphere_R1_deep_quarter/sphere.pot -o /tmp/sphere
//   mpirun --hostfile hosts -n 4 --map-by ppr:1:node --bind-to none -x OMP_NUM_THREADS=8
//       hydrobem solve cases/esso-osaka/run.toml      (one command; README: Many machines)
//
// Progress "frequency k of n, elapsed, remaining" goes to stderr on a terminal (not with --quiet).
// Exit codes: 0 everything solved; 2 some frequencies (or RAOs) failed, the others written;
// 1 bad input, nothing solved or an implausible result (main.cpp), no file written; 130 / 143
// interrupted by SIGINT / SIGTERM (apps/interruption.hpp): it stops after the frequency under
// way, says how many were finished, and writes nothing, so earlier files stay as they were.
// One process keeps the sweep's finished units in <folder>/<prefix>.checkpoint as they finish
// (run/sweep_checkpoint.hpp, with its policy); --resume takes them back and solves the rest, and
// the checkpoint is removed once the files are written (or the run refused after its whole
// sweep, which solving again would repeat). Not under mpirun (--resume refused).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "apps/command_registry.hpp"
#include "apps/interruption.hpp"
#include "apps/output.hpp"
#include "run/run_file.hpp"
#include "run/run_from_wamit.hpp"
#include "run/run_pipeline.hpp"
#include "run/sweep_checkpoint.hpp"
#include "core/cancellation.hpp"
#include "core/error.hpp"
#include "core/process_group.hpp"

namespace hydrobem::app {
namespace {

using run::RunResult;
using run::RunSpec;
using run::is_wamit_input;
using run::read_run_file;
using run::run_case;
using run::run_spec_from_wamit;
using run::write_outputs;

struct SolveArguments {
  std::string run;
  std::string output;
  bool quiet = false;
  bool json = false;
  bool resume = false;
};

// The command that goes on from a checkpoint: this one with --resume.
std::string resume_command(const SolveArguments& args) {
  return "hydrobem solve " + args.run + (args.output.empty() ? "" : " -o " + args.output) +
         " --resume";
}

// The RAO line of the summary: not computed when the .frc's IOPTN(4) = 0.
std::string rao_text(const RunSpec& spec, const RunResult& r) {
  return spec.wamit_files.motions ? r.raos.brief_report() : "not computed (IOPTN(4) = 0)";
}

// "direct (dense LU)", or "iterative, 9 to 14 GMRES iterations, largest residual 4.2e-09", with
// the steps that the automatic method solved by the dense LU after GMRES did not converge.
std::string solver_text(const RunResult& r) {
  if (r.solver_reports.empty()) return "none";
  int fewest = 1 << 30, most = 0, fallbacks = 0;
  bool iterative = false;
  double residual = 0.0;
  for (const auto& f : r.solver_reports) {
    if (f.solver.direct_fallback) ++fallbacks;
    if (f.solver.method != panel::SolveMethod::Iterative) continue;
    iterative = true;
    for (int it : f.solver.iterations) {
      fewest = std::min(fewest, it);
      most = std::max(most, it);
    }
    residual = std::max(residual, f.solver.max_residual);
  }
  std::string text = "direct (dense LU)";
  if (iterative) {
    char line[160];
    std::snprintf(line, sizeof line, "iterative, %d to %d GMRES iterations, largest residual %.2g",
                  fewest, most, residual);
    text = line;
  }
  if (fallbacks > 0) {
    text += "; " + std::to_string(fallbacks) + " of " + std::to_string(r.solver_reports.size()) +
            " steps by the dense LU after GMRES did not converge";
  }
  return text;
}

std::string depth_text(double depth) {
  return std::isinf(depth) ? "infinite" : std::to_string(depth) + " m";
}

std::string failures_text(const RunResult& r) {
  std::string text = std::to_string(r.failed.size()) + " of " +
                     std::to_string(r.failed.size() + r.database.frequency_count()) +
                     " frequencies failed:";
  for (const auto& f : r.failed) {
    text += "\n  omega = " + std::to_string(f.omega) + " rad/s: " + f.reason;
  }
  return text;
}

nlohmann::json summary_json(const RunSpec& spec, const RunResult& r,
                            const std::vector<std::filesystem::path>& files, double wall,
                            const run::SweepCheckpoint* checkpoint) {
  const auto& db = r.database;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& f : r.failed) failed.push_back({{"omega", f.omega}, {"reason", f.reason}});
  nlohmann::json rao_failures = nlohmann::json::array();
  for (const auto& f : r.raos.failures) {
    rao_failures.push_back({{"omega", f.omega},
                            {"heading_deg", f.heading_deg ? nlohmann::json(*f.heading_deg) : nlohmann::json()},
                            {"reason", f.reason}});
  }
  nlohmann::json plausibility = nlohmann::json::array();
  for (const auto& w : r.plausibility) {
    plausibility.push_back({{"check", w.check},
                            {"mode", w.mode},
                            {"frequencies", w.frequencies},
                            {"omega", w.omega},
                            {"heading_deg", w.heading_deg ? nlohmann::json(*w.heading_deg)
                                                          : nlohmann::json()},
                            {"value", w.value},
                            {"limit", w.limit},
                            {"message", w.message}});
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (std::size_t b = 0; b < r.hydrostatics.size(); ++b) {
    bodies.push_back({{"name", spec.bodies[b].name},
                      {"volume", r.hydrostatics[b].volume},
                      {"mass", r.hydrostatics[b].mass}});
  }
  nlohmann::json solver = nlohmann::json::array();
  for (const auto& f : r.solver_reports) {
    const panel::SolverReport& s = f.solver;
    solver.push_back({{"omega", f.omega},
                      {"method", std::string(panel::to_string(s.method))},
                      {"direct_fallback", s.direct_fallback},
                      {"iterations", s.iterations},
                      {"max_residual", std::isnan(s.max_residual) ? nlohmann::json()
                                                                  : nlohmann::json(s.max_residual)},
                      {"compression_ratio", s.compression_ratio},
                      {"operator_memory_bytes", s.operator_memory_bytes}});
  }
  nlohmann::json file_list = nlohmann::json::array();
  for (const auto& f : files) file_list.push_back(f.string());
  nlohmann::json out{{"run", spec.source.string()},
                     {"title", spec.title},
                     {"body_panels", r.body_panels},
                     {"lid_panels", r.lid_panels},
                     {"unknowns_per_symmetry_class", r.unknowns},
                     {"depth", std::isinf(spec.depth) ? nlohmann::json("infinite")
                                                      : nlohmann::json(spec.depth)},
                     {"rho", spec.rho},
                     {"g", spec.g},
                     {"frequencies", spec.omega.size()},
                     {"solved", db.frequency_count()},
                     {"resumed_steps", checkpoint ? checkpoint->resumed_steps() : 0},
                     {"resumed_frequencies", checkpoint ? checkpoint->resumed_frequencies() : 0},
                     {"failed", failed},
                     {"solver", solver},
                     {"headings", spec.headings_deg},
                     {"volume", r.hydrostatics.front().volume},
                     {"mass", r.hydrostatics.front().mass},
                     {"bodies", bodies},
                     {"rao", rao_text(spec, r)},
                     {"rao_failures", rao_failures},
                     {"sweep_time_s", r.solve_seconds},
                     {"wall_time_s", wall},
                     {"output_folder", spec.output_folder.string()},
                     {"files", file_list},
                     {"plausibility", plausibility},
                     {"warnings", r.warnings}};
  return out;
}

void print_summary(const RunSpec& spec, const RunResult& r,
                   const std::vector<std::filesystem::path>& files, double wall,
                   const run::SweepCheckpoint* checkpoint) {
  const auto& db = r.database;
  std::printf("hydrobem solve %s%s%s\n", spec.source.string().c_str(),
              spec.title.empty() ? "" : ": ", spec.title.c_str());
  std::printf("  mesh         %zu body panels, %zu lid panels (%zu unknowns per symmetry class)\n",
              r.body_panels, r.lid_panels, r.unknowns);
  std::printf("  water        depth %s, rho %g kg/m^3, g %g m/s^2\n", depth_text(spec.depth).c_str(),
              spec.rho, spec.g);
  for (std::size_t b = 0; b < r.hydrostatics.size(); ++b) {
    const meshes::Hydrostatics& hs = r.hydrostatics[b];
    std::printf("  body %-7s volume %.6g m^3, mass %.6g kg, GM_T %.4g m, GM_L %.4g m%s\n",
                spec.bodies[b].name.c_str(), hs.volume, hs.mass, hs.gm_transverse,
                hs.gm_longitudinal, spec.bodies[b].is_fixed() ? " (held fixed)" : "");
  }
  std::printf("  frequencies  %zu of %zu solved, omega %.4g to %.4g rad/s\n", db.frequency_count(),
              spec.omega.size(), spec.omega.front(), spec.omega.back());
  if (checkpoint && checkpoint->resumed_steps() > 0) {
    std::printf("  resumed      %zu frequencies and %zu limits from %s\n",
                checkpoint->resumed_frequencies(),
                checkpoint->resumed_steps() - checkpoint->resumed_frequencies(),
                checkpoint->path().filename().string().c_str());
  }
  std::printf("  headings     %zu (%g to %g deg)\n", spec.headings_deg.size(),
              spec.headings_deg.front(), spec.headings_deg.back());
  std::printf("  solver       %s\n", solver_text(r).c_str());
  std::printf("  RAOs         %s\n", rao_text(spec, r).c_str());
  std::printf("  wall time    %.1f s (frequency sweep %.1f s)\n", wall, r.solve_seconds);
  std::printf("  files        %zu in %s\n", files.size(), spec.output_folder.string().c_str());
  for (const auto& f : files) std::printf("               %s\n", f.filename().string().c_str());
}

RunSpec read_spec(const SolveArguments& args) {
  const std::filesystem::path run(args.run);
  if (is_wamit_input(run)) {
    return run_spec_from_wamit(run, args.output.empty() ? run.parent_path() / "hydrobem"
                                                        : std::filesystem::path(args.output));
  }
  RunSpec spec = read_run_file(run);
  if (!args.output.empty()) spec.output_folder = args.output;
  return spec;
}

// One process's part of the run: all of it alone, or under mpirun its share of the frequencies,
// rank 0 gathering them and doing the rest. Rank 0 alone prints, shows progress and writes.
void run_solve(const SolveArguments& args, const ProcessGroup& processes) {
  const auto start = std::chrono::steady_clock::now();
  const bool root = processes.rank() == 0;
  // Every rank reads the input; an error on any of them stops all, rank 0 saying why.
  RunSpec spec;
  std::exception_ptr error;
  try {
    spec = read_spec(args);
  } catch (...) {
    error = std::current_exception();
  }
  throw_errors_together(processes, error);
  // One process keeps a checkpoint; ranks do not (each would need its own, beside rank 0's files).
  std::optional<run::SweepCheckpoint> checkpoint;
  if (processes.size() == 1) {
    checkpoint.emplace(run::checkpoint_path(spec), args.resume);
  } else if (args.resume) {
    throw InputError("", 0, "--resume",
                     "a checkpoint is kept by one process only, not under mpirun: resume the run "
                     "in one process, or leave --resume out");
  }
  // The sweep's steps: every frequency, and omega = 0 and infinity when the limits are wanted;
  // of them, this process's share (all of them in one process), as the sweep counts them.
  Progress progress(processes.size() > 1 ? "rank 0's frequency" : "frequency",
                    spec.omega.size() + (spec.frequency_limits ? 2 : 0),
                    root && progress_wanted(args.quiet));
  const Interruption interruption;
  std::optional<RunResult> solved;
  try {
    solved = run_case(
        spec, processes,
        [&](std::size_t done, std::size_t total) {
          progress.update(done, total, checkpoint ? checkpoint->resumed_steps() : 0);
        },
        &interruption.cancellation(), checkpoint ? &*checkpoint : nullptr);
  } catch (const Cancelled& c) {
    progress.finish();
    if (!root) throw CLI::RuntimeError(interruption.exit_code());
    std::fprintf(stderr,
                 "hydrobem: interrupted by %s after %zu of %zu frequencies; nothing was written, "
                 "the files in %s are as they were\n",
                 interruption.signal() ? interruption.signal_name() : "a signal to another rank",
                 c.done(), c.total(), spec.output_folder.string().c_str());
    if (checkpoint) {
      std::fprintf(stderr,
                   "hydrobem: %zu of the %zu frequencies and %zu limits are kept in %s; `%s` goes "
                   "on from there\n",
                   checkpoint->kept_frequencies(), c.total(), checkpoint->kept_limits(),
                   checkpoint->path().string().c_str(), resume_command(args).c_str());
    }
    throw CLI::RuntimeError(interruption.signal() ? interruption.exit_code() : 1);
  } catch (...) {
    // Refused after a whole sweep (the plausibility guards): solving again would refuse again.
    if (checkpoint && checkpoint->complete()) checkpoint->remove();
    throw;
  }
  progress.finish();
  if (!solved) return;  // not rank 0: its share went to rank 0
  const RunResult& result = *solved;
  for (const auto& w : result.warnings) print_warning(w);
  if (result.database.frequency_count() == 0) {
    if (checkpoint) checkpoint->remove();  // every frequency failed: so would they again
    throw NumericalError("no frequency could be solved, so no file was written; " +
                         failures_text(result));
  }
  const auto files = write_outputs(spec, result);
  if (checkpoint) {
    if (auto problem = checkpoint->remove()) print_warning(*problem);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const run::SweepCheckpoint* kept = checkpoint ? &*checkpoint : nullptr;
  if (args.json) {
    print_json(summary_json(spec, result, files, wall, kept));
  } else {
    print_summary(spec, result, files, wall, kept);
  }
  if (!result.failed.empty()) print_warning(failures_text(result));
  for (const auto& f : result.raos.failures) print_warning("RAO at " + f.describe());
  if (!result.failed.empty() || !result.raos.failures.empty()) throw CLI::RuntimeError(2);
}

void run_solve(const SolveArguments& args) {
  const std::unique_ptr<ProcessGroup> processes = join_process_group();
  if (processes->rank() == 0) {
    run_solve(args, *processes);
    return;
  }
  // The other ranks print nothing: rank 0 reports every rank's error, and the exit status
  // tells the launcher.
  try {
    run_solve(args, *processes);
  } catch (const CLI::RuntimeError&) {
    throw;
  } catch (const hydrobem::Error&) {
    throw CLI::RuntimeError(1);
  } catch (const std::exception&) {
    throw CLI::RuntimeError(3);
  }
}

void add_solve_command(CLI::App& app) {
  static SolveArguments args;
  auto* cmd = app.add_subcommand(
      "solve", "Solve a run: a TOML run file, or a WAMIT input set (case.pot or fnames.wam)");
  cmd->add_option("RUN", args.run, "Run file (.toml), WAMIT .pot or fnames.wam")->required();
  cmd->add_option("-o,--output", args.output,
                  "Output folder (default: the run file's [output] folder; for WAMIT input, "
                  "hydrobem/ beside the .pot)");
  cmd->add_flag("--quiet", args.quiet, "No progress line");
  cmd->add_flag("--json", args.json, "Print the summary as one JSON object on stdout");
  cmd->add_flag("--resume", args.resume,
                "Go on from the checkpoint an interrupted run left (<folder>/<prefix>.checkpoint): "
                "its finished frequencies are taken back, the rest solved; without a checkpoint, "
                "the whole run");
  cmd->callback([] { run_solve(args); });
}

const RegisterCommand registration{"solve", 100, &add_solve_command};

}  // namespace
}  // namespace hydrobem::app
