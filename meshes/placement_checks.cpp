#include "meshes/placement_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "meshes/mesh_operations.hpp"

namespace hydrobem::meshes {

std::optional<std::string> wetted_surface_problem(const Mesh& placed, bool lid_expected) {
  const double tolerance = kPlacedLidRelativeTolerance * bounding_box_diagonal(placed);
  std::size_t body = 0, above = 0;
  double highest = -std::numeric_limits<double>::infinity();
  for (const Panel& p : placed.panels) {
    if (p.kind != PanelKind::Body) continue;
    ++body;
    double top = -std::numeric_limits<double>::infinity();
    for (int v : p.vertex) top = std::max(top, placed.vertices[static_cast<std::size_t>(v)].z());
    highest = std::max(highest, top);
    if (top > tolerance) ++above;
  }
  std::ostringstream reason;
  reason.precision(6);
  if (above > 0) {
    reason << above << " of the " << body << " body panels reach above the free surface z = 0 "
           << "(the highest vertex is at z = " << highest
           << " m): the body is placed too high, or the mesh is not the wetted surface";
    return reason.str();
  }
  if (lid_expected && placed.count(PanelKind::Lid) == 0) {
    reason << "the mesh should hold its interior free-surface (lid) panels, but none of its "
           << body << " panels lies in the free surface z = 0 (the highest vertex is at z = "
           << highest << " m): the body is not placed where its lid says the free surface is";
    return reason.str();
  }
  return std::nullopt;
}

std::optional<std::string> equilibrium_problem(const Hydrostatics& h) {
  const double displaced = h.rho * h.volume;
  const double relative = (h.mass - displaced) / displaced;
  if (!(std::abs(relative) > kPlacementMassTolerance)) return std::nullopt;
  std::ostringstream reason;
  reason.precision(6);
  reason << "the stated mass " << h.mass << " kg and the displaced mass rho V = " << displaced
         << " kg (V = " << h.volume << " m^3) differ by " << 100.0 * relative
         << " %, more than " << 100.0 * kPlacementMassTolerance
         << " %: a freely floating body is not in equilibrium at this position";
  return reason.str();
}

}  // namespace hydrobem::meshes
