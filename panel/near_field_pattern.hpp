#pragma once
// Which panel pairs are "near": the entries of a class system that its near-field matrix (the
// iterative solver's preconditioner, ClassOperator::near_field) keeps.
//
// Unknowns are numbered as in ClassSystem: the stored body panels, then the lid panels. The pair
// (i, j) is near when the collocation point of i lies within factor * (size_i + size_j) of the
// centroid of panel j, size being the panel's size (PanelSet::size: its longest diagonal). The
// diagonal is always near, so factor = 0 keeps the diagonal and the lid block only.
//
// Every pair of lid panels is near, whatever their distance. The lid rows' layer K int mu G dS
// lies on z = 0, where the wave part of G does not decay as exp(K (z + zeta)) as it does between
// submerged panels: on the lid it oscillates with the wavelength 2 pi / K and falls off only as
// (K R)^-1/2 (Newman 1985, "Algorithms for the free-surface Green function", J. Eng. Math. 19,
// the far-field form 2 pi K (Y0 + i J0)(K R) - ... on z = zeta = 0), so at K L >> 1 (L the lid's
// length) the lid's far entries are neither small nor smooth on the panel scale and GMRES,
// left with them, stagnates (the 1:100 Esso Osaka hull at 5 Hz, K L = 345: a residual of 0.03
// after 300 steps; bench/RESULTS.md). The lid has few unknowns (its panels are twice the body's,
// panel/boundary_surface.cpp: about 8 % of a class system), so its whole block in the
// preconditioner costs little: 1135^2 entries for the 25,000-panel hull's half.
// Lid and body panels otherwise take part alike. With symmetry planes the class system's entry (i, j) also holds the influences of j's
// mirror images (panel/symmetry_group.hpp), but no image of j is closer to i than j itself (the
// stored panels lie on one side of each plane: |(x, y) - (x', -y')| >= |(x, y) - (x', y')| for
// y, y' >= 0), so the stored panels' distances decide.
#include <vector>

#include <Eigen/Core>

#include "panel/boundary_surface.hpp"

namespace hydrobem::panel {

// For each unknown j (a column), the rows i near it, ascending; the lid panels only with
// `with_lid` (the systems of the limits K -> 0, inf have none). O(N^2) distance tests
// (multithreaded): a small fraction of the cost of the dense assembly it goes with.
std::vector<std::vector<Eigen::Index>> near_field_pattern(const BoundarySurface& surface,
                                                          double factor, bool with_lid = true);

}  // namespace hydrobem::panel
