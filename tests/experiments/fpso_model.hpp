#pragma once
// The FPSO of tests/data/wamit/07 (tests/experiments/fpso_experiment.hpp states its model) as a
// ShipModel, its hydrodynamics built once per test program: the radiation fit is the expensive
// part and every test only perturbs mass and damping.
#include <memory>

#include "experiments/ship_model.hpp"
#include "tests/experiments/folder_fixture.hpp"
#include "tests/experiments/fpso_experiment.hpp"

namespace hydrobem::experiments::testing {

inline std::shared_ptr<const HydrodynamicModel> fpso_hydrodynamics() {
  static const std::shared_ptr<const HydrodynamicModel> model = read_fpso_hydrodynamics(kFpsoTables);
  return model;
}

inline ShipModel fpso_ship() { return fpso_ship_with(fpso_hydrodynamics()); }

}  // namespace hydrobem::experiments::testing
