#pragma once
// How far up in frequency a mesh of constant panels resolves the waves. A constant-strength
// panel represents a wave of length lambda well only when about 6 or more panels span it (the
// usual guideline for low-order panel methods; see Newman & Lee 2002, "Boundary-element methods
// in offshore structure analysis", J. Offshore Mech. Arct. Eng. 124, on panel size against
// wavelength); above that frequency damping and excitation become noisy and B may turn
// negative.
#include "panel/boundary_surface.hpp"
#include "panel/solver_options.hpp"

namespace hydrobem::panel {

// The frequency (rad/s) at which the propagating wavelength 2 pi / k0 (the depth's dispersion
// relation, g and depth from `options`) equals `panels_per_wavelength` median body panel sizes.
double highest_resolved_omega(const BoundarySurface& surface, const SolverOptions& options,
                              double panels_per_wavelength = 6.0);

}  // namespace hydrobem::panel
