#pragma once
// How far up in frequency a mesh of constant panels resolves the waves. A constant-strength
// panel represents a wave of length lambda well only when about 6 or more panels span it (the
// usual guideline for low-order panel methods; see Newman & Lee 2002, "Boundary-element methods
// in offshore structure analysis", J. Offshore Mech. Arct. Eng. 124, on panel size against
// wavelength); above that frequency damping and excitation become noisy and B may turn
// negative.
//
// "Panels per wavelength" counts the collocation points a wave meets along its direction. On a
// grid of quadrilaterals the adjacent collocation points are one edge apart along the grid lines
// and closer (projected) in any other direction: a wave along a grid line of panels a x b
// (a >= b) is sampled every a, one running diagonally every a b / sqrt(a^2 + b^2) <= a. So the
// panel's length in this count is its longest edge (a square's side, not its diagonal: for
// squares the diagonal would ask for sqrt(2) times the panels along each line, twice the count).
#include "panel/boundary_surface.hpp"
#include "panel/solver_options.hpp"

namespace hydrobem::panel {

// The longest edge of each body panel (m), in PanelSet order (a triangle's three edges).
std::vector<double> longest_edges(const PanelSet& panels);

// The frequency (rad/s) at which the propagating wavelength 2 pi / k0 (the depth's dispersion
// relation, g and depth from `options`) equals `panels_per_wavelength` times the median of the
// body panels' longest edges.
double highest_resolved_omega(const BoundarySurface& surface, const SolverOptions& options,
                              double panels_per_wavelength = 6.0);

}  // namespace hydrobem::panel
