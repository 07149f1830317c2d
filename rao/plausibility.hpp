#pragma once
// Plausibility of a solved database: numbers that no body can have are caught before they are
// written. Each guard states the physics it rests on and a tolerance wider than the mesh error
// the validation measured (docs/validation.md, "Plausibility guards"):
//
//  ADDED MASS (an error, NumericalError): the diagonal A_jj, at every frequency and in the limits
//  A(0), A(inf), against the body's own scale. A_jj = -rho Re int_S phi_j n_j dS
//  (panel/frequency_solver.hpp; at infinite frequency the kinetic energy of the fluid the body
//  moves) with |n_j| <= 1 (translations) or <= R (rotations, R the largest distance of the
//  wetted surface from the origin of the coefficients), so it scales as rho V_ref L_j^2 with
//  L_j = 1 or R. The reference volume is
//      V_ref = max(V, A_wp^{3/2})  (several bodies: the largest body's V and A_wp),
//  V the displaced volume, A_wp = C33 / (rho g) the waterplane area: a flat body has little
//  volume but moves the fluid under its whole waterplane (a floating disk of radius a has
//  A33(inf) = (4/3) rho a^3 = 0.24 rho A_wp^{3/2}, half the (8/3) rho a^3 of the disk in unbounded
//  fluid, Newman 1977, "Marine Hydrodynamics", ch. 4). In finite depth the squeeze flow under a
//  flat bottom at clearance c = h - T is of order rho A_wp^2 / c (lubrication: rho pi a^4 /
//  (8 c) for a disk), so V_ref is multiplied by max(1, A_wp^{1/2} / c). Bounds:
//      A_jj > kAddedMassFactor rho V_ref L_j^2          (10: WAMIT's hemisphere, cylinder, FPSO
//                                                        and semi of tests/data reach at most
//                                                        1.43, the semi's heave, none below 0)
//      A_jj < -kNegativeAddedMassFactor rho V_ref L_j^2 (1: negative added mass is physical near
//                                                        the free surface, McIver & Evans 1984,
//                                                        J. Eng. Math. 18, but a fraction of rho V)
//  Such an added mass means the whole solve is wrong (the body placed or scaled wrongly, the
//  normals or the units broken: every mode shares the one matrix), so no file is written.
//
//  NEGATIVE DAMPING (a warning, with its numbers): the mean power a body radiates in mode j,
//  (1/2) omega^2 B_jj |xi|^2, is the energy flux of its waves to infinity (Newman 1977,
//  sec. 6.17), so B_jj >= 0 at every frequency, in any depth. Below the highest resolved
//  frequency (panel/mesh_resolution.hpp) the mesh error of B is under 1% of B's scale
//  (validation: near field vs energy flux); the guard fires when
//      B_jj < -kNegativeDampingTolerance omega rho V_ref L_j^2      (2%).
//  A warning and not an error: it is local to a frequency (an irregular frequency of a body
//  without a lid is the usual cause) and the other frequencies of the sweep are right.
//
//  HASKIND (a warning, with its numbers): the excitation from the diffraction potential and from
//  the radiation potentials by the Haskind relation (Newman 1962, J. Ship Res. 6) are the same
//  force; the validation finds them within 1.6% of the mode's largest |X| over headings at
//  resolved frequencies. The guard fires, at a resolved frequency, when
//      |X_i - X_i^H| > kHaskindTolerance max(max_h |X_ih|, |X_ih^H|, F_i)
//  (10%), with the floor F_i = max(kHaskindFloor F, 1e-3 rho g V_ref^{2/3}) L_i, F the largest
//  translational force over headings: the two integrals have integrands of the size of the
//  largest force times the lever L_i, and their mesh error is a share of that, not of a mode
//  that nearly cancels (a barge's roll, a mode that vanishes by symmetry). The floor allows
//  2% of F L_i. A warning for the same reason as the damping: an irregular frequency spoils the
//  two differently at that frequency only.
//
//  A damping or Haskind guard that fires at more than half the frequencies it checks is an
//  error instead: no longer local, it shows the mesh or the body is wrong (an inside-out part of
//  the mesh does this), and the whole sweep with it.
//
// A mesh that loses panels at the waterline is refused before the solve, not here: body panels
// above z = 0 are an InputError (panel/boundary_surface.hpp, meshes/placement_checks.hpp), and
// panels cut by the waterline in the hydrostatics are a warning (meshes/hydrostatics.hpp).
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

inline constexpr double kAddedMassFactor = 10.0;
inline constexpr double kNegativeAddedMassFactor = 1.0;
inline constexpr double kNegativeDampingTolerance = 0.02;
inline constexpr double kHaskindTolerance = 0.10;
inline constexpr double kHaskindFloor = 0.2;

// What the database does not say about the body: its size about the coefficients' origin.
struct BodyScale {
  double radius = 0.0;  // largest distance of a wetted vertex from the coefficients' origin (m)
  double draft = 0.0;   // deepest wetted point below z = 0 (m)
  // The highest frequency the mesh resolves (rad/s); the damping and Haskind guards look at the
  // frequencies up to it.
  double resolved_omega = std::numeric_limits<double>::infinity();
  // Whether the solve removed the irregular frequencies (a lid). Without one the damping and
  // Haskind guards also stop below the first irregular frequency (irregular_frequency_bound).
  bool lid = false;
};

// One guard that fired, for one mode: the worst frequency and how many frequencies fired.
struct PlausibilityWarning {
  std::string check;   // "negative_damping" or "haskind"
  int mode = 0;        // 1-based, WAMIT's numbering
  std::size_t frequencies = 0;  // frequencies where it fired
  double omega = 0.0;           // the worst one (rad/s)
  std::optional<double> heading_deg;  // the worst heading (Haskind)
  double value = 0.0;  // B_jj (kg/s ...) or |X - X^H| (N/m ...) at the worst frequency
  double limit = 0.0;  // the bound it broke there (-limit for the damping)
  std::string message;  // one line with the numbers
};

// A lower bound of the first irregular frequency (rad/s) of a surface-piercing body without a
// lid: the interior Dirichlet problem under the waterplane has its first eigenvalue at
// K = omega^2 / g = k coth(k T) >= k, k the first Dirichlet eigenvalue of the waterplane (exact
// for vertical walls: John 1950, Comm. Pure Appl. Math. 3), and by the Faber-Krahn inequality
// k >= j_{0,1} sqrt(pi / A_wp), the disk of the same area (j_{0,1} = 2.4048). For the R = 1
// hemisphere it gives 4.86 rad/s (its solve without a lid shows the irregular frequencies'
// spikes from 6.2 rad/s). Infinity for a body without a waterplane.
double irregular_frequency_bound(double waterplane_area, double g);

// Runs the guards on `db` (dimensional, about the origin of `scale.radius`; needs restoring and
// displaced_volumes). Throws NumericalError for an implausible added mass, or for a damping or
// Haskind guard firing at most of the frequencies checked; returns the other warnings.
std::vector<PlausibilityWarning> check_plausibility(const HydroDatabase& db,
                                                    const BodyScale& scale);

}  // namespace hydrobem::rao
