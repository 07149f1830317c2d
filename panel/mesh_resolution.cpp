#include "panel/mesh_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace hydrobem::panel {

std::vector<double> longest_edges(const PanelSet& panels) {
  std::vector<double> edges(panels.count(), 0.0);
  for (std::size_t p = 0; p < panels.count(); ++p) {
    const auto& c = panels.corners[p];
    for (std::size_t k = 0; k < 4; ++k) edges[p] = std::max(edges[p], (c[(k + 1) % 4] - c[k]).norm());
  }
  return edges;
}

double highest_resolved_omega(const BoundarySurface& surface, const SolverOptions& options,
                              double panels_per_wavelength) {
  std::vector<double> edge = longest_edges(surface.body);
  if (edge.empty()) return 0.0;
  std::nth_element(edge.begin(), edge.begin() + static_cast<std::ptrdiff_t>(edge.size() / 2), edge.end());
  const double median = edge[edge.size() / 2];
  // k0 of the shortest resolved wave; omega from the dispersion relation w^2 = g k0 tanh(k0 h).
  const double k0 = 2.0 * std::numbers::pi / (panels_per_wavelength * median);
  const double depth_factor = std::isfinite(options.depth) ? std::tanh(k0 * options.depth) : 1.0;
  return std::sqrt(options.g * k0 * depth_factor);
}

}  // namespace hydrobem::panel
