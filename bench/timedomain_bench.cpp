// Time-domain stepper: steps per second with radiation memory for 6 modes (the passive
// state-space model of timedomain/radiation_state_space.hpp), against the direct convolution of
// K(t) (the fallback, radiation_convolution.hpp), the one-off stability check, the fit, and the
// slow-drift force.
//
//   build-<name>/bench/timedomain_bench
//
// Body: the FPSO of tests/data/wamit/07 (Lpp 200 m, deep water, WAMIT higher order), mass from
// its .frc (VCG -1 m, radii of gyration 16.3, 54, 54 m), in a regular 10 s beam-quartering wave.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "rao/rigid_body_mass.hpp"
#include "rao/wamit_reader.hpp"
#include "timedomain/cummins_stepper.hpp"
#include "timedomain/drift_force.hpp"
#include "timedomain/radiation_convolution.hpp"
#include "timedomain/radiation_state_space.hpp"
#include "timedomain/retardation.hpp"
#include "timedomain/wave_excitation.hpp"

namespace {

using namespace hydrobem;
using namespace hydrobem::timedomain;

// The repository root is two levels above this file.
const std::filesystem::path kPrefix =
    std::filesystem::path(__FILE__).parent_path().parent_path() / "tests/data/wamit/07_fpso_ship_higherorder_deep/fpso";

struct Fpso {
  rao::HydroDatabase table;
  RetardationFunctions memory;
  BodyModel body;
  ExternalForces external;
};

const Fpso& fpso() {
  static const Fpso model = [] {
    Fpso f;
    f.table = rao::read_wamit_tables(kPrefix, {1025.0, 9.81, 1.0});
    f.memory = compute_retardation(f.table, {});
    const double mass = 1025.0 * 97961.0;
    Eigen::Matrix3d gyration = Eigen::Matrix3d::Zero();
    gyration.diagonal() << 16.3, 54.0, 54.0;
    f.body.mass = rao::rigid_body_mass_matrix(mass, Eigen::Vector3d(0.0, 0.0, -1.0), gyration);
    f.body.restoring = f.table.restoring->topLeftCorner(6, 6);
    f.external.springs.diagonal() << 1e5, 1e5, 0.0, 0.0, 0.0, 1e8;  // soft mooring in surge, sway, yaw
    f.body.radiation = fit_radiation_state_space(f.memory, {}, FitBody{f.body.mass, f.body.restoring + f.external.springs, Matrix6d::Zero(), f.table.excitation});
    f.body.added_mass_infinite = f.body.radiation.added_mass_infinite;
    return f;
  }();
  return model;
}

// 600 s at 25 Hz with the state-space radiation memory, 6 modes, regular wave.
void BM_StateSpaceStepper600sAt25Hz(benchmark::State& state) {
  const Fpso& f = fpso();
  StepperOptions options;
  options.duration = 600.0;
  options.time_step = 0.04;
  options.output_every = 1;
  const auto count = static_cast<Eigen::Index>(std::llround(options.duration / (0.5 * options.time_step))) + 1;
  const ForceSeries force = components_excitation({{1.0, 2.0 * std::numbers::pi / 10.0, 135.0, 0.0}},
                                                  ExcitationTable(f.table, "fpso"), 0.5 * options.time_step, count, 50.0);
  std::size_t steps = 0;
  for (auto _ : state) {
    const SimulationResult result = simulate(f.body, f.external, &force, options);
    benchmark::DoNotOptimize(result.position.back());
    steps += result.steps;
  }
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["radiation_states"] = static_cast<double>(f.body.radiation.size());  // complex
  state.counters["memory_s"] = f.memory.memory_duration;
}
BENCHMARK(BM_StateSpaceStepper600sAt25Hz)->Unit(benchmark::kMillisecond);

// The fallback: the same run with the direct convolution of the table's K(t)
// (timedomain/radiation_convolution.hpp: two sums over the memory per step), kernel built once.
void BM_ConvolutionStepper600sAt25Hz(benchmark::State& state) {
  const Fpso& f = fpso();
  StepperOptions options;
  options.duration = 600.0;
  options.time_step = 0.04;
  BodyModel body = f.body;
  body.radiation = {};
  body.convolution = radiation_convolution(f.memory, options.time_step);
  body.added_mass_infinite = body.convolution.added_mass_infinite;
  const auto count = static_cast<Eigen::Index>(std::llround(options.duration / (0.5 * options.time_step))) + 1;
  const ForceSeries force = components_excitation({{1.0, 2.0 * std::numbers::pi / 10.0, 135.0, 0.0}},
                                                  ExcitationTable(f.table, "fpso"), 0.5 * options.time_step, count, 50.0);
  std::size_t steps = 0;
  for (auto _ : state) {
    const SimulationResult result = simulate(body, f.external, &force, options);
    benchmark::DoNotOptimize(result.position.back());
    steps += result.steps;
  }
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["lags"] = static_cast<double>(body.convolution.lags);
  state.counters["pairs"] = static_cast<double>(body.convolution.pairs.size());
}
BENCHMARK(BM_ConvolutionStepper600sAt25Hz)->Unit(benchmark::kMillisecond);

// The stability check alone, paid once per simulation: the energy bound holds for this body
// (cummins_stepper.hpp), so the body's 12 eigenvalues and the radiation poles; with
// dense_stability_check the whole linearised system (2 x states + 12) by LAPACK's dgeev.
void BM_StabilityCheck(benchmark::State& state) {
  const Fpso& f = fpso();
  StepperOptions options;
  options.time_step = 0.04;
  options.dense_stability_check = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(check_step(f.body, f.external, options).largest_stable_step);
}
BENCHMARK(BM_StabilityCheck)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Slow drift (Newman, geometric mean) of a 200-component JONSWAP sea over 600 s at 50 Hz (the
// stepper's half-step grid at 25 Hz), from the FPSO's pressure-integrated drift table.
void BM_SlowDriftFromSpectrum600s(benchmark::State& state) {
  const Fpso& f = fpso();
  const MeanDriftTable table(f.table, DriftTableKind::NearField, "fpso");
  SpectrumOptions sea;
  sea.significant_height = 4.0;
  sea.peak_period = 10.0;
  sea.heading_deg = 150.0;
  const auto components = spectrum_components(sea);
  for (auto _ : state) benchmark::DoNotOptimize(components_drift(components, table, SlowDrift::GeometricMean, 0.02, 30001, 0.0).values(0, 0));
}
BENCHMARK(BM_SlowDriftFromSpectrum600s)->Unit(benchmark::kMillisecond);

// Building the memory: K(t), Ogilvie's A_inf, the Kramers-Kronig check and the passive fit.
void BM_RadiationMemoryAndFit(benchmark::State& state) {
  const Fpso& f = fpso();
  for (auto _ : state) {
    const RetardationFunctions memory = compute_retardation(f.table, {});
    benchmark::DoNotOptimize(fit_radiation_state_space(memory, {}, FitBody{f.body.mass, f.body.restoring + f.external.springs, Matrix6d::Zero(), f.table.excitation}).size());
  }
}
BENCHMARK(BM_RadiationMemoryAndFit)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
