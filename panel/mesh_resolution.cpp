#include "panel/mesh_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace hydrobem::panel {

double highest_resolved_omega(const BoundarySurface& surface, const SolverOptions& options,
                              double panels_per_wavelength) {
  std::vector<double> size = surface.body.size;
  if (size.empty()) return 0.0;
  std::nth_element(size.begin(), size.begin() + static_cast<std::ptrdiff_t>(size.size() / 2), size.end());
  const double median = size[size.size() / 2];
  // k0 of the shortest resolved wave; omega from the dispersion relation w^2 = g k0 tanh(k0 h).
  const double k0 = 2.0 * std::numbers::pi / (panels_per_wavelength * median);
  const double depth_factor = std::isfinite(options.depth) ? std::tanh(k0 * options.depth) : 1.0;
  return std::sqrt(options.g * k0 * depth_factor);
}

}  // namespace hydrobem::panel
