#pragma once
// `hydrobem replay EXPERIMENT/`: every run (repeat) of an experiment replayed from its gauge
// record (experiments/replay.hpp) and compared with the measured motions
// (experiments/misfit.hpp), per mode and repeat; optionally also at heading -+ spread (the
// seed's Figures 6-7 show 240, 250 and 260 deg), each compared with the measured motions too.
//
// Outputs (atomically, into one folder):
//   misfit.csv                 run, mode, heading, NRMSE, correlation, amplitude and period ratios,
//                              rms; with misfit bands, per band its residual, amplitude ratio and
//                              share of the measured variance (band<i>_..., edges in a # line)
//   replay_<run>.csv           t, then measured and simulated per mode (m, deg)
//   replay_<run>.svg           the gauge record, then measured and simulated motions per mode
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment_folder.hpp"
#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"

namespace hydrobem::experiments {

enum class ReplayMethod { TimeDomain, FrequencyDomain };
std::string to_string(ReplayMethod method);                    // "time", "frequency"
ReplayMethod replay_method_from_string(const std::string& text);  // throws InputError

struct ReplayWorkflowOptions {
  ReplayMethod method = ReplayMethod::TimeDomain;
  std::optional<std::string> gauge;      // default: the first gauge of the record with a position
  std::optional<double> heading_deg;     // default: each run's heading_deg
  double heading_spread_deg = 0.0;       // > 0: also replay at heading -+ spread
  TimeDomainReplayOptions time_domain;
  FrequencyDomainReplayOptions frequency_domain;
  MisfitOptions misfit;
  void validate() const;
};

struct ModeMisfit {
  Mode mode = Mode::Roll;
  Misfit misfit;
};

// A replay at one heading and its misfit per measured mode.
struct HeadingReplay {
  double heading_deg = 0.0;
  ReplayResult replay;
  std::vector<ModeMisfit> misfits;         // the modes the record measured
};

struct RunReplay {
  std::filesystem::path file;
  std::string gauge;
  double heading_deg = 0.0;
  ReplayResult replay;                     // at heading_deg
  std::vector<ModeMisfit> misfits;         // at heading_deg, the modes the record measured
  std::vector<HeadingReplay> spread;       // at heading_deg - spread and + spread
};

// The gauge (name, record and position) a run is replayed from. Throws InputError naming the
// run's file when the record has no usable gauge.
GaugeRecord gauge_of_run(const Experiment& experiment, const Run& run, const std::optional<std::string>& gauge, std::string& name);
// The heading a run is replayed at: the override, else the run's heading_deg (InputError if none).
double heading_of_run(const Run& run, const std::optional<double>& heading_deg);

RunReplay replay_run(const ShipModel& ship, const Experiment& experiment, const Run& run, const ReplayWorkflowOptions& options = {});

// Writes misfit.csv and, per run, replay_<run>.csv and .svg; returns the files written.
std::vector<std::filesystem::path> write_replays(const std::vector<RunReplay>& replays, const Experiment& experiment,
                                                 const std::filesystem::path& folder);

}  // namespace hydrobem::experiments
