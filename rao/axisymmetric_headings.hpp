#pragma once
// Excitation at other wave headings for a body symmetric about the vertical axis through its
// origin, from the table's first heading (the hemisphere's and the cylinder's WAMIT tables hold
// heading 0 only).
//
// Turning the body and the wave together by d = beta - beta_0 about z leaves the problem as it was
// (the body is its own image; the incident wave's phase at the origin, the reference of every
// phase (DESIGN.md), does not change), so a force or moment at beta is the one at beta_0 turned by
// d (DESIGN.md axes: x forward, y to port, z up; beta counter-clockwise from +x):
//   X1(beta) = X1 cos d - X2 sin d,   X2(beta) = X1 sin d + X2 cos d,   X3(beta) = X3,
//   X4(beta) = X4 cos d - X5 sin d,   X5(beta) = X4 sin d + X5 cos d,   X6(beta) = X6,
// with X = X(beta_0): from heading 0, X1 cos b, X1 sin b, X3, -X5 sin b, X5 cos b, X6. The same
// rotation carries the Froude-Krylov, scattering and Haskind forces and the mean drift (far and
// near field). The RAOs (.4) depend on the mass, which the table does not show to be axisymmetric:
// they are left out.
//
// Axisymmetry is checked on the table itself, at every frequency and at the limits: A and B with
// A_11 = A_22, A_44 = A_55, A_15 = -A_24 (and transposed), every other coupling of the horizontal
// modes zero (A_12, A_13, A_14, A_16, A_23, A_25, A_26, A_34, A_35, A_36, A_45, A_46, A_56), and the
// restoring with C_44 = C_55 and C_34 = C_35 = C_45 = 0; each within `tolerance` of
// sqrt(s_i s_j), s_i the largest |A_ii| (|B_ii|, |C_ii|) over the table (for a rotation at least
// 1e-3 of the largest rotation's and of the translations' times the waterplane area C_33 / (rho g):
// yaw, and the hemisphere's roll and pitch about its centre, ~1e-5 of that, are the table's
// noise). A body that is not
// axisymmetric about its origin (a ship, a semi, an axisymmetric body placed off its axis) is
// refused.
#include <string>
#include <vector>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

// The quarter-mesh hemisphere of tests/data/wamit/01 has B_11 - B_22 = 0.26 % of max B_11 at its
// irregular frequency (6.2 rad/s), and A_15 + A_24 = 2e-4 of its scale; ships are off by 50 % and more.
inline constexpr double kAxisymmetryTolerance = 1e-2;

// The table with `headings_deg` (finite, any order) in place of its own, each turned from its
// first heading. Throws InputError (file `source`) naming the entry and the frequency where the
// table is not axisymmetric, or when it has no heading, several bodies, or not 6 modes.
HydroDatabase with_axisymmetric_headings(const HydroDatabase& table, const std::vector<double>& headings_deg,
                                         const std::string& source = "", double tolerance = kAxisymmetryTolerance);

}  // namespace hydrobem::rao
