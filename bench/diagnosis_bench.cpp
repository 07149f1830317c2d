// One diagnosis of a 10-repeat experiment (issue 8's target: under a minute on this machine):
// every cause tried, two passes, leave-one-repeat-out, on a synthetic experiment the size of the
// shared stand-in (tanker-wave-groups: 10 repeats of 1200 s at 4 Hz, one gauge, six motions).
//
//   build-<name>/bench/diagnosis_bench
//
// The experiment is written once by synthesize_experiment into a temporary folder: the FPSO
// experiment of tests/experiments/fpso_experiment.hpp (tests/data/wamit/07, deep water, gauge S1,
// heading 140 deg, extra linear roll damping hidden, 3% sensor noise), here in wave groups around
// 0.6 rad/s with a passing ship on its starboard side (so the wake and suction causes are
// applicable). Timed: load the folder, build the ship model and
// diagnose (what `hydrobem diagnose` does before it writes its report); the label names the cause.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "diagnosis/diagnosis.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/diagnosis/fpso_synthetic_experiment.hpp"

namespace {

using namespace hydrobem;
using namespace hydrobem::diagnosis;
namespace fs = std::filesystem;

// The repository root is two levels above this file.
const fs::path kPrefix = fs::path(__FILE__).parent_path().parent_path() / "tests/data/wamit/07_fpso_ship_higherorder_deep/fpso";

fs::path write_experiment() {
  const fs::path folder = fs::temp_directory_path() / "hydrobem_diagnosis_bench";
  fs::remove_all(folder);
  SynthesisSpec spec = testing::fpso_hidden_roll_damping_spec(
      "bench", testing::fpso_ship_with(testing::read_fpso_hydrodynamics(kPrefix)), 10, 1200.0, 4.0);
  spec.passing_ship = PassingShip{180.0, 30.0, 9.0, 12.0, -400.0, 180.0, 600.0};
  spec.ship_length = 200.0, spec.ship_beam = 44.0, spec.ship_draft = 12.0;
  spec.waves.kind = SyntheticWaveKind::WaveGroups;
  spec.waves.group_omega = 0.6;
  spec.waves.group_bandwidth = 0.1;
  spec.waves.group_components = 5;
  spec.waves.significant_height = 2.0;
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
