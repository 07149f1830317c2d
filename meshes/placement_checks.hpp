#pragma once
// Plausibility of a body after it is put in place (meshes/mesh_operations.hpp place_body; WAMIT's
// XBODY): a wrong placement gives a mesh that a panel solver would solve into numbers without
// meaning, so these checks turn it into an error with its reason before anything is solved.
//
//  - A body panel above the free surface: a wetted surface lies in z <= 0. A panel reaching above
//    z = 0 (beyond kPlacedLidRelativeTolerance of the bounding-box diagonal) means the body was put
//    too high, typically a .gdf whose waterline lies at z = c in its own coordinates placed without
//    XBODY(3) = -c.
//  - Lid panels expected (WAMIT IRR = 1: the interior free-surface panels are in the .gdf) but
//    no panel lies in z = 0: the file's lid is somewhere else, so the body is not where its own
//    file says the free surface is.
//  - A stated mass m that differs from the displaced mass rho V by more than
//    kPlacementMassTolerance (relative) for a body that floats free (no external stiffness in
//    heave): such a body is not in equilibrium at this position (Archimedes), so the position,
//    the mesh or the mass is wrong. A moored body (a tension-leg platform) may legitimately have
//    m != rho V; the caller says whether external stiffness holds it.
// Each function returns the reason, with its numbers, or nothing when the check passes.
#include <optional>
#include <string>

#include "meshes/hydrostatics.hpp"
#include "meshes/mesh.hpp"

namespace hydrobem::meshes {

inline constexpr double kPlacementMassTolerance = 0.05;

// Body panels above z = 0, or no lid in z = 0 when `lid_expected`.
std::optional<std::string> wetted_surface_problem(const Mesh& placed, bool lid_expected);

// |m - rho V| > kPlacementMassTolerance rho V for a freely floating body (hydrostatics.mass is the
// stated mass, hydrostatics.volume the displaced volume of the placed body).
std::optional<std::string> equilibrium_problem(const Hydrostatics& hydrostatics);

}  // namespace hydrobem::meshes
