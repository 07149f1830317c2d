#pragma once
// The synthetic experiment of the FPSO (tests/experiments/fpso_experiment.hpp) with extra roll
// damping hidden that `hydrobem diagnose`'s test (tests/diagnosis/diagnose_cli_test.cpp) and the
// diagnosis bench (bench/diagnosis_bench.cpp) both write. Free of GoogleTest, as bench/ includes it.
// The experiment: deep water, gauge S1 80 m to starboard of the origin, waves travelling at heading
// 140 deg (DESIGN.md), linear roll damping b44 = 2e8 N m s/rad hidden in the truth, noise of 3% of
// the rms on the gauge and on every motion. SI units throughout.
#include <limits>
#include <string>
#include <utility>

#include "diagnosis/cause.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/experiments/fpso_experiment.hpp"

namespace hydrobem::diagnosis::testing {

using experiments::testing::fpso_ship_with;
using experiments::testing::read_fpso_hydrodynamics;

// The experiment above, `repeats` records of `duration` s at `sample_rate` Hz. The sea
// (spec.waves but its heading), a passing ship and the warm-up are left at SynthesisSpec's
// defaults for the caller to set.
inline SynthesisSpec fpso_hidden_roll_damping_spec(std::string name, ShipModel ship, int repeats, double duration,
                                                   double sample_rate) {
  SynthesisSpec spec;
  spec.name = std::move(name);
  spec.ship = std::move(ship);
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {{"S1", 0.0, -80.0}};
  spec.waves.spectrum.heading_deg = 140.0;
  spec.hidden = {Effect{Cause::ViscousRollDamping, {{"b44_linear", 2.0e8}}}};
  spec.noise = {0.03, 0.03};
  spec.repeats = repeats;
  spec.duration = duration;
  spec.sample_rate = sample_rate;
  return spec;
}

}  // namespace hydrobem::diagnosis::testing
