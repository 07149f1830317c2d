#pragma once
// The FPSO of tests/data/wamit/07 as a ShipModel, and the synthetic experiment of it with extra
// roll damping hidden that `hydrobem diagnose`'s test (tests/experiments/diagnose_cli_test.cpp)
// and the diagnosis bench (bench/diagnosis_bench.cpp) both write. Free of GoogleTest and of
// HYDROBEM_TEST_DATA so that bench/ can include it: the caller names the tables' path prefix
// (tests: kFpsoTables of tests/experiments/folder_fixture.hpp; fpso_model.hpp caches the model).
//
// The ship: L = 200 m, B = 44 m, T = 12 m, deep water; displaced mass rho V with V ~ 0.85 L B T,
// the COG at the table's VCG (z = -1 m, as its .hst was made with), the .frc's radii of gyration.
// The experiment: deep water, gauge S1 80 m to starboard of the origin, waves travelling at heading
// 140 deg (DESIGN.md), linear roll damping b44 = 2e8 N m s/rad hidden in the truth, noise of 3% of
// the rms on the gauge and on every motion. SI units throughout.
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "experiments/cause.hpp"
#include "experiments/ship_model.hpp"
#include "experiments/synthesize.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::experiments::testing {

// The FPSO's WAMIT tables (rho = 1025 kg/m^3, g = 9.80665 m/s^2, unit length scale) prepared for
// the stepper; the radiation fit makes this the slow part (seconds).
inline std::shared_ptr<const HydrodynamicModel> read_fpso_hydrodynamics(const std::filesystem::path& tables) {
  rao::HydroDatabase table = rao::read_wamit_tables(tables, rao::WamitScaling{1025.0, 9.80665, 1.0});
  return prepare_hydrodynamics(std::move(table), tables.string());
}

// The FPSO with the mass properties above on the given hydrodynamics.
inline ShipModel fpso_ship_with(std::shared_ptr<const HydrodynamicModel> hydrodynamics) {
  ShipModel ship;
  ship.hydrodynamics = std::move(hydrodynamics);
  ship.mass = {1025.0 * 0.85 * 200.0 * 44.0 * 12.0, Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(16.3, 54.0, 54.0)};
  return ship;
}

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

}  // namespace hydrobem::experiments::testing
