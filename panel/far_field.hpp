#pragma once
// Far field of a radiated or scattered wave in deep water: the Kochin function and the damping
// it implies through the radiated energy flux.
//
// With E(xi; theta) = exp(K zeta + i K (xi cos theta + eta sin theta)) and n into the fluid, the
// Kochin function of a potential phi on the body surface S is
//     H(theta) = int_S (phi dE/dn - E dphi/dn) dS,
// and far away phi ~ (C(R) / 4 pi) e^{Kz} H(theta), C(R) = -2 pi i K sqrt(2 / (pi K R))
// e^{-i(KR - pi/4)} (from the outgoing asymptote of G, green/wave_green.hpp). The mean energy flux
// through a large cylinder, (omega rho K / 8 pi) int |H|^2 dtheta, equals (1/2) B_jj |U|^2 for a
// body oscillating in mode j with velocity amplitude U, so
//     B_jj = (omega rho K / 4 pi) int_0^{2 pi} |H_j(theta)|^2 dtheta
// for the radiation potential per unit velocity phi_j (Newman 1977, "Marine Hydrodynamics",
// sec. 6.17, in our normalisation). Deep water only.
#include <Eigen/Core>

#include "panel/boundary_surface.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/solver_options.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {

// H_j(theta) of the radiation potential phi (values on the stored body panels, of mode j's
// class) of mode j, integrated over the full body (all images).
std::complex<double> radiation_kochin_function(const BoundarySurface& surface,
                                               const SymmetryGroup& group,
                                               const Eigen::VectorXcd& phi, int mode, double K,
                                               double theta);

// H_j(theta) of every mode at once (the same sums, one E per quadrature point for all modes):
// column j of `potentials` is mode j's radiation potential on the stored body panels.
Eigen::VectorXcd radiation_kochin_functions(const BoundarySurface& surface,
                                            const SymmetryGroup& group,
                                            const Eigen::MatrixXcd& potentials, double K,
                                            double theta);

// B_jj of every mode j (column j of `potentials` as above) from the far-field energy flux, the
// theta integral by the trapezoidal rule on `angles` points (spectrally accurate for the
// periodic integrand). The angles run in parallel; the sum is taken in their order, so the
// result does not depend on the thread count.
Eigen::VectorXd far_field_damping(const BoundarySurface& surface, const SymmetryGroup& group,
                                  const Eigen::MatrixXcd& potentials, double omega, double rho,
                                  double g, int angles = 72);

// The same for a frequency solved by solve_frequency on `surface` under `options` (deep water:
// options.depth infinite), from its radiation potentials: a check that needs no reference
// (DESIGN.md), computed only by whoever asks for it (the tests), not by every solve.
Eigen::VectorXd far_field_damping(const BoundarySurface& surface, const FrequencyResult& result,
                                  const SolverOptions& options);

}  // namespace hydrobem::panel
