#pragma once
// The frequency-domain solution for one rigid body or several (BoundarySurface::modes(): 6 per
// body): per frequency, one assembly and one LU factorisation per symmetry class serve every
// radiation problem and every diffraction heading.
//
// Outputs, dimensional and about the global origin (DESIGN.md conventions, e^{iwt}), modes x
// modes and modes x headings, mode 6b + j being rigid mode j of body b:
//   A - i B / w = -rho int_S phi_j n_i dS      (phi_j: radiation potential per unit velocity,
//                                              dphi_j/dn = n_j, n into the fluid)
//   X_i = i w rho int_S phi_D n_i dS           (phi_D = phi_I + phi_S, diffraction potential;
//                                              force on the body per unit wave amplitude)
//   Froude-Krylov: the same with phi_I; scattering = X - Froude-Krylov.
//   Haskind: X_i = i w rho int_S (phi_I n_i - phi_i dphi_I/dn) dS (Newman 1962, J. Ship Res. 6;
//   Newman 1977, "Marine Hydrodynamics", eq. 6.168, rewritten for n into the fluid).
// (The pressure p = -rho dPhi/dt = -i w rho phi acts on the body as -p n.)
#include <vector>

#include <Eigen/Core>

#include "panel/boundary_surface.hpp"
#include "panel/class_system_solver.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/solver_options.hpp"

namespace hydrobem::panel {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct FrequencyResult {
  double omega = 0.0;  // rad/s
  Eigen::MatrixXd added_mass;  // modes x modes: kg, kg m, kg m^2
  Eigen::MatrixXd damping;     // kg/s, ...
  // modes x headings, per unit wave amplitude (N/m, N m/m).
  Eigen::MatrixXcd excitation, froude_krylov, scattering, haskind;
  // Radiation potentials per unit velocity on the stored body panels (column j: mode j, of its
  // own symmetry class). The energy-flux check of the damping (panel/far_field.hpp) reads them
  // when asked: it is not computed here.
  Eigen::MatrixXcd radiation_potential;
  // The diffraction potential phi_D = phi_I + phi_S per unit wave amplitude, split by symmetry
  // class: diffraction_potential[c] is nb x headings, the class-c part at the stored collocation
  // points. On image m of panel p the full potential is sum_c character(c, m) [c](p, h)
  // (panel/symmetry_group.hpp). Kept for the mean drift and the field points.
  std::vector<Eigen::MatrixXcd> diffraction_potential;
  // How its systems were solved: method, GMRES iterations and residual, the operators' size.
  SolverReport solver;
};

// Solves one frequency for the given headings (degrees). Throws NumericalError when a matrix is
// singular or the iterative solver does not converge, InputError when the run would not fit in
// memory. With the iterative method, `previous` (a solved frequency of the same surface and
// headings, e.g. the one before in a sweep) gives GMRES its start: its potentials on the body,
// zero on the lid (where the exact solution vanishes, panel/influence_matrices.hpp). `rankine`,
// when given (built for `surface` and its symmetry), holds the dense matrices' Rankine parts,
// computed once for all of a sweep's frequencies.
FrequencyResult solve_frequency(const BoundarySurface& surface, double omega,
                                const std::vector<double>& headings_deg,
                                const SolverOptions& options,
                                const FrequencyResult* previous = nullptr,
                                const RankineInfluences* rankine = nullptr);

// Added mass in the limits K -> 0 (Kind::ZeroFrequency) or K -> inf (Kind::InfiniteFrequency),
// modes x modes.
Eigen::MatrixXd limit_added_mass(const BoundarySurface& surface, GreenFunctionChoice::Kind limit,
                          const SolverOptions& options);

// Throws InputError naming the panel count and the memory needed when the matrices of one
// frequency would not fit (options.memory_limit_bytes, or 80% of the machine's memory). The
// dense matrices only: compressed operators (uses_compressed_operators) are not checked.
void check_memory(const BoundarySurface& surface, const SolverOptions& options);

// The bytes a run may use for its matrices: options.memory_limit_bytes, or 80% of the machine's
// memory when that is 0.
double memory_limit_bytes(const SolverOptions& options);

}  // namespace hydrobem::panel
