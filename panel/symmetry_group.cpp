#include "panel/symmetry_group.hpp"

#include "core/error.hpp"

namespace hydrobem::panel {

SymmetryGroup::SymmetryGroup(meshes::Symmetry symmetry) : symmetry_(symmetry) {
  images_.push_back({false, false});
  if (symmetry.y_plane) images_.push_back({true, false});
  if (symmetry.x_plane) images_.push_back({false, true});
  if (symmetry.x_plane && symmetry.y_plane) images_.push_back({true, true});
  classes_ = images_;  // one class per sign combination, listed in the same order
}

Eigen::Vector3d SymmetryGroup::reflect(const Eigen::Vector3d& x, int image) const {
  const Mirror& m = images_[static_cast<std::size_t>(image)];
  return {m.flip_x ? -x.x() : x.x(), m.flip_y ? -x.y() : x.y(), x.z()};
}

double SymmetryGroup::character(int cls, int image) const {
  const Mirror& c = classes_[static_cast<std::size_t>(cls)];
  const Mirror& m = images_[static_cast<std::size_t>(image)];
  double sign = 1.0;
  if (m.flip_y && c.flip_y) sign = -sign;
  if (m.flip_x && c.flip_x) sign = -sign;
  return sign;
}

int SymmetryGroup::mode_class(int body_mode) const {
  HYDROBEM_VERIFY(body_mode >= 0, "mode " << body_mode);
  const int mode = body_mode % 6;
  // Antisymmetric about y = 0: sway, roll, yaw. Antisymmetric about x = 0: surge, pitch, yaw.
  constexpr std::array<bool, 6> anti_y{false, true, false, true, false, true};
  constexpr std::array<bool, 6> anti_x{true, false, false, false, true, true};
  const bool want_y = symmetry_.y_plane && anti_y[static_cast<std::size_t>(mode)];
  const bool want_x = symmetry_.x_plane && anti_x[static_cast<std::size_t>(mode)];
  for (int c = 0; c < size(); ++c) {
    if (classes_[static_cast<std::size_t>(c)].flip_y == want_y &&
        classes_[static_cast<std::size_t>(c)].flip_x == want_x) {
      return c;
    }
  }
  HYDROBEM_VERIFY(false, "no class for mode " << mode);
}

}  // namespace hydrobem::panel
