// The identities that constant-panel collocation satisfies only up to its discretisation error
// (A and B symmetric, Haskind = diffraction excitation, damping = radiated energy flux) must
// converge as the mesh is refined, as a discretisation error does; a formula error would leave a
// floor. Truncated vertical cylinder R = 1 m, draft 1 m, deep water, K R = 1, half meshes of 396
// and 1596 panels (full body); the measured factors at h -> h/2 are in docs/validation.md
// (asymmetry of A15 2.2, of B15 2.7; Haskind 3.0-3.4; energy flux 2.9-3.6).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "meshes/generators.hpp"
#include "panel/far_field.hpp"
#include "panel/frequency_solver.hpp"

namespace hydrobem::panel {
namespace {

constexpr double kG = 9.80665;
// Halving the panel size must shrink each error by at least this factor (first order gives 2;
// the measured factors are 2.2 and more).
constexpr double kMinimumFactor = 1.8;

struct IdentityErrors {
  double asymmetry_a15 = 0.0;  // |A15 - A51| / |A15|
  double asymmetry_b15 = 0.0;  // |B15 - B51| / |B15|
  double haskind[3]{};         // |X_H - X| / |X| for surge, heave, pitch
  double energy_flux[2]{};     // |B_FF - B| / B for surge, heave
};

IdentityErrors identity_errors(std::size_t panels) {
  meshes::CylinderOptions cylinder;
  cylinder.radius = 1.0;
  cylinder.draft = 1.0;
  cylinder.panels = panels;
  cylinder.half = true;
  SolverOptions options;
  options.rho = 1.0;
  options.g = kG;
  options.remove_irregular_frequencies = false;  // K R = 1 is far below the first one
  const BoundarySurface surface = build_boundary_surface(meshes::generate_cylinder(cylinder), options);
  const FrequencyResult r = solve_frequency(surface, std::sqrt(kG), {0.0}, options);
  IdentityErrors e;
  e.asymmetry_a15 = std::abs(r.added_mass(0, 4) - r.added_mass(4, 0)) / std::abs(r.added_mass(0, 4));
  e.asymmetry_b15 = std::abs(r.damping(0, 4) - r.damping(4, 0)) / std::abs(r.damping(0, 4));
  const int modes[3] = {0, 2, 4};
  for (int k = 0; k < 3; ++k) {
    const int i = modes[k];
    e.haskind[k] = std::abs(r.haskind(i, 0) - r.excitation(i, 0)) / std::abs(r.excitation(i, 0));
  }
  const Eigen::VectorXd far_field = far_field_damping(surface, r, options);
  for (int k = 0; k < 2; ++k) {
    const int i = modes[k];
    e.energy_flux[k] = std::abs(far_field[i] - r.damping(i, i)) / r.damping(i, i);
  }
  return e;
}

TEST(CollocationConvergence, AsymmetryHaskindAndEnergyFluxErrorsShrinkWhenTheCylinderMeshIsRefined) {
  const IdentityErrors coarse = identity_errors(400);
  const IdentityErrors fine = identity_errors(1600);
  EXPECT_GT(coarse.asymmetry_a15, kMinimumFactor * fine.asymmetry_a15)
      << coarse.asymmetry_a15 << " -> " << fine.asymmetry_a15;
  EXPECT_GT(coarse.asymmetry_b15, kMinimumFactor * fine.asymmetry_b15)
      << coarse.asymmetry_b15 << " -> " << fine.asymmetry_b15;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(coarse.haskind[k], kMinimumFactor * fine.haskind[k])
        << "Haskind, mode " << 2 * k + 1 << ": " << coarse.haskind[k] << " -> " << fine.haskind[k];
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(coarse.energy_flux[k], kMinimumFactor * fine.energy_flux[k])
        << "energy flux, mode " << 2 * k + 1 << ": " << coarse.energy_flux[k] << " -> " << fine.energy_flux[k];
  }
}

}  // namespace
}  // namespace hydrobem::panel
