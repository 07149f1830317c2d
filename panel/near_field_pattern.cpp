#include "panel/near_field_pattern.hpp"

namespace hydrobem::panel {

std::vector<std::vector<Eigen::Index>> near_field_pattern(const BoundarySurface& surface,
                                                          double factor, bool with_lid) {
  const auto nb = static_cast<Eigen::Index>(surface.body.count());
  const auto n = with_lid ? static_cast<Eigen::Index>(surface.unknowns()) : nb;
  const auto point = [&](Eigen::Index i) -> const Eigen::Vector3d& {
    return i < nb ? surface.body.centroid[static_cast<std::size_t>(i)]
                  : surface.lid.centroid[static_cast<std::size_t>(i - nb)];
  };
  const auto size = [&](Eigen::Index i) {
    return i < nb ? surface.body.size[static_cast<std::size_t>(i)]
                  : surface.lid.size[static_cast<std::size_t>(i - nb)];
  };
  std::vector<std::vector<Eigen::Index>> rows(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 64)
  for (Eigen::Index j = 0; j < n; ++j) {
    std::vector<Eigen::Index>& near = rows[static_cast<std::size_t>(j)];
    for (Eigen::Index i = 0; i < n; ++i) {
      const double reach = factor * (size(i) + size(j));
      const bool both_lid = i >= nb && j >= nb;
      if (i == j || both_lid || (point(i) - point(j)).squaredNorm() < reach * reach) near.push_back(i);
    }
  }
  return rows;
}

}  // namespace hydrobem::panel
