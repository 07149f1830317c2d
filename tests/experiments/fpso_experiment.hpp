#pragma once
// The FPSO of tests/data/wamit/07 as a ShipModel (its synthetic experiment with hidden roll
// damping: tests/diagnosis/fpso_synthetic_experiment.hpp). Free of GoogleTest and of
// HYDROBEM_TEST_DATA so that bench/ can include it: the caller names the tables' path prefix
// (tests: kFpsoTables of tests/experiments/folder_fixture.hpp; fpso_model.hpp caches the model).
//
// The ship: L = 200 m, B = 44 m, T = 12 m, deep water; displaced mass rho V with V ~ 0.85 L B T,
// the COG at the table's VCG (z = -1 m, as its .hst was made with), the .frc's radii of gyration.
// SI units throughout.
#include <filesystem>
#include <memory>
#include <utility>

#include <Eigen/Core>

#include "experiments/ship_model.hpp"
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

}  // namespace hydrobem::experiments::testing
