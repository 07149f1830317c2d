// One diagnosis of a 10-repeat experiment (issue 8's target: under a minute on this machine):
// every cause tried, two passes, leave-one-repeat-out, on a synthetic experiment the size of the
// shared stand-in (tanker-wave-groups: 10 repeats of 1200 s at 4 Hz, one gauge, six motions).
//
//   build-<name>/bench/diagnosis_bench
//
// The experiment is written once by synthesize_experiment into a temporary folder: the FPSO of
// tests/data/wamit/07 (deep water, 200 m) in wave groups around 0.6 rad/s at heading 140 deg with
// a passing ship on its starboard side (so the wake and suction causes are applicable), extra
// linear roll damping hidden, 3% sensor noise. Timed: load the folder, build the ship model and
// diagnose (what `hydrobem diagnose` does before it writes its report); the label names the cause.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>

#include "experiments/diagnosis.hpp"
#include "experiments/synthesize.hpp"
#include "rao/wamit_reader.hpp"

namespace {

using namespace hydrobem;
using namespace hydrobem::experiments;
namespace fs = std::filesystem;

// The repository root is two levels above this file.
const fs::path kPrefix = fs::path(__FILE__).parent_path().parent_path() / "tests/data/wamit/07_fpso_ship_higherorder_deep/fpso";

fs::path write_experiment() {
  const fs::path folder = fs::temp_directory_path() / "hydrobem_diagnosis_bench";
  fs::remove_all(folder);
  SynthesisSpec spec;
  spec.name = "bench";
  spec.ship.hydrodynamics = prepare_hydrodynamics(rao::read_wamit_tables(kPrefix, rao::WamitScaling{1025.0, 9.80665, 1.0}), kPrefix.string());
  spec.ship.mass = {1025.0 * 0.85 * 200.0 * 44.0 * 12.0, Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(16.3, 54.0, 54.0)};
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {{"S1", 0.0, -80.0}};
  spec.passing_ship = PassingShip{180.0, 30.0, 9.0, 12.0, -400.0, 180.0, 600.0};
  spec.ship_length = 200.0, spec.ship_beam = 44.0, spec.ship_draft = 12.0;
  spec.waves.kind = SyntheticWaveKind::WaveGroups;
  spec.waves.group_omega = 0.6;
  spec.waves.group_bandwidth = 0.1;
  spec.waves.group_components = 5;
  spec.waves.significant_height = 2.0;
  spec.waves.spectrum.heading_deg = 140.0;
  spec.hidden = {Effect{Cause::ViscousRollDamping, {{"b44_linear", 2.0e8}}}};
  spec.noise = {0.03, 0.03};
  spec.repeats = 10;
  spec.duration = 1200.0;
  spec.sample_rate = 4.0;
  synthesize_experiment(spec, folder);
  return folder;
}

void BM_DiagnoseTenRepeatsAllCauses(benchmark::State& state) {
  const fs::path folder = write_experiment();
  std::string cause;
  for (auto _ : state) {
    const Experiment experiment = load_experiment(folder);
    const ShipModel ship = ship_model_from_experiment(experiment);
    const Diagnosis diagnosis = diagnose(experiment, ship);
    cause = to_string(diagnosis.cause);
    benchmark::DoNotOptimize(diagnosis.findings.size());
  }
  state.SetLabel("cause " + cause);
  fs::remove_all(folder);
}
BENCHMARK(BM_DiagnoseTenRepeatsAllCauses)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
