#pragma once
// Synthetic experiments made by the exact synthesizer (diagnosis/exact_synthesis.hpp), for the
// detection tests of both ships: the FPSO of tests/data/wamit/07 (WAMIT's tables) and the tanker
// of tests/data/tanker (our solver's tables, README.md there). exact_experiment() writes the
// folder in ::testing::TempDir(), loads it as a user would, and returns the loaded experiment
// with the STATED model of that folder (experiments::ShipModel: its tables and mass properties,
// plus the stated viscous roll damping, which the folder has no key for), without the hidden
// effects. The radiation fit of each ship's ShipModel is made once per test program.
//
// The case, as tests/experiments/detection_fixture.hpp sets up the time-domain detection tests:
// deep water, gauge S1 80 m to starboard of the origin, long-crested JONSWAP Hs 3 m, Tp 10 s at
// 150 deg, a stated passing ship (250 m x 40 m x 12 m at 12 m/s on the track y = -300 m toward
// +x, abeam at 300 s unless ExactCase says otherwise), roll damping stated and true (ExactCase::roll_damping, by default FPSO
// b44 = 6e8 N m s/rad, about 2 % of critical; tanker 9.7e7 N m s/rad, 1 % of critical); noise 3 % of the gauge's rms and 5 % of
// each motion's; 5 repeats of 600 s at 1 Hz. SI units.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnosis/exact_synthesis.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/ship_model.hpp"
#include "rao/wamit_reader.hpp"
#include "tests/diagnosis/detection_fixture.hpp"  // stated_passing_ship: the same passing ship as the time-domain cases
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::diagnosis::testing {

enum class Ship { Fpso, Tanker };
inline std::string to_string(Ship ship) { return ship == Ship::Fpso ? "fpso" : "tanker"; }

inline const std::filesystem::path kTankerTables = std::filesystem::path(HYDROBEM_TEST_DATA) / "tanker" / "tanker";
inline constexpr double kRho = 1025.0, kG = 9.80665;

// The tanker's stated mass properties (tests/data/tanker/README.md): rho V of the mesh, the COG
// the tables' .hst was made with, the run file's radii of gyration about the COG.
inline constexpr double kTankerMass = 1025.0 * 75814.74;   // kg, rho V
inline constexpr double kTankerVcg = -2.4;               // m (KG 9.6 m, GM 3.00 m)
inline constexpr double kTankerRollDamping = 9.7e7;       // N m s/rad: 1.0 % of critical (9.69e9)
inline constexpr double kFpsoRollDamping = 6e8;          // N m s/rad: about 2 % of critical

inline experiments::MassProperties stated_mass(Ship ship) {
  if (ship == Ship::Fpso) return experiments::testing::fpso_ship_with(nullptr).mass;
  return {kTankerMass, Eigen::Vector3d(0.0, 0.0, kTankerVcg), Eigen::Vector3d(9.6, 61.5, 61.5)};
}

inline double default_roll_damping(Ship ship) { return ship == Ship::Fpso ? kFpsoRollDamping : kTankerRollDamping; }

inline const std::filesystem::path& tables_of(Ship ship) { return ship == Ship::Fpso ? experiments::testing::kFpsoTables : kTankerTables; }

// The tables as read (dimensional, deep water).
inline const rao::HydroDatabase& fpso_table() {
  static const rao::HydroDatabase table = rao::read_wamit_tables(tables_of(Ship::Fpso), rao::WamitScaling{kRho, kG, 1.0});
  return table;
}
inline const rao::HydroDatabase& tanker_table() {
  static const rao::HydroDatabase table = rao::read_wamit_tables(tables_of(Ship::Tanker), rao::WamitScaling{kRho, kG, 1.0});
  return table;
}
inline const rao::HydroDatabase& table_of(Ship ship) { return ship == Ship::Fpso ? fpso_table() : tanker_table(); }

// The stated ship's hydrodynamics (with the radiation fit), once per program.
inline std::shared_ptr<const experiments::HydrodynamicModel> hydrodynamics_of(Ship ship) {
  if (ship == Ship::Fpso) return experiments::testing::fpso_hydrodynamics();
  static const std::shared_ptr<const experiments::HydrodynamicModel> tanker =
      experiments::prepare_hydrodynamics(table_of(Ship::Tanker), kTankerTables.string());
  return tanker;
}

struct ExactCase {
  Ship ship = Ship::Fpso;
  std::vector<diagnosis::Effect> hidden;
  SensorMixing mixing;              // the misalignment matrix's fractions (exact_synthesis.hpp)
  std::uint64_t seed = 7;
  int repeats = 5;
  double duration = 600.0;          // s
  double rate = 1.0;                // Hz
  double gauge_noise = 0.03;        // of the gauge's rms
  double motion_noise = 0.05;       // of each motion's rms
  ExactSea sea;                     // Hs 3 m, Tp 10 s at 150 deg
  double passing_speed = 12.0;      // m/s of the stated passing ship
  double passing_abeam_time = 300.0;  // s: when the stated passing ship is abeam
  std::optional<double> roll_damping;  // N m s/rad, stated and true; default_roll_damping(ship) unless given
};

inline double stated_roll_damping(const ExactCase& c) { return c.roll_damping.value_or(default_roll_damping(c.ship)); }

inline ExactSynthesisSpec exact_spec(const ExactCase& c) {
  ExactSynthesisSpec spec;
  spec.name = to_string(c.ship) + "-exact";
  spec.ship.table = table_of(c.ship);
  spec.ship.mass = stated_mass(c.ship);
  spec.ship.linear_damping[3] = stated_roll_damping(c);
  if (c.ship == Ship::Fpso) spec.ship.length = 200.0, spec.ship.beam = 44.0, spec.ship.draft = 12.0;
  else spec.ship.length = 246.0, spec.ship.beam = 32.0, spec.ship.draft = 12.0;
  spec.gauges = {experiments::Gauge{"S1", 0.0, -80.0}};
  spec.passing_ship = stated_passing_ship(c.passing_speed);
  spec.passing_ship->abeam_time = c.passing_abeam_time;
  spec.sea = c.sea;
  spec.hidden = c.hidden;
  spec.mixing = c.mixing;
  spec.noise = {c.gauge_noise, c.motion_noise};
  spec.repeats = c.repeats;
  spec.duration = c.duration;
  spec.sample_rate = c.rate;
  spec.seed = c.seed;
  return spec;
}

struct ExactExperiment {
  experiments::Experiment experiment;  // loaded from the folder (records in memory)
  experiments::ShipModel stated;       // the folder's stated model, stated roll damping included
};

// Writes the case's folder (TempDir()/exact_<tag>), loads it, removes it.
inline ExactExperiment exact_experiment(const ExactCase& c, const std::string& tag) {
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / ("exact_" + tag);
  std::filesystem::remove_all(folder);
  write_exact_experiment(exact_spec(c), folder);
  ExactExperiment out;
  out.experiment = experiments::load_experiment(folder);
  out.stated.hydrodynamics = hydrodynamics_of(c.ship);
  out.stated.mass = {out.experiment.ship.mass, out.experiment.ship.center_of_gravity, out.experiment.ship.gyration_radii};
  out.stated.damping.linear[3] = stated_roll_damping(c);
  std::filesystem::remove_all(folder);
  return out;
}

}  // namespace hydrobem::diagnosis::testing
