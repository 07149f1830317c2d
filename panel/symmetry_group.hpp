#pragma once
// Symmetry planes x = 0 and/or y = 0 and the sub-problems they split the solution into.
//
// A body symmetric about y = 0 (and/or x = 0) is stored as its half (quarter); the full body is
// the union of the stored panels and their mirror images ("images", numbered 0..n-1, 0 = the
// stored panels). Every solution splits into parts that are symmetric or antisymmetric about each
// plane ("classes", one per combination of signs). For a class c and an image m the potential
// obeys phi(image m of x) = character(c, m) * phi(x), so the full-body influence of panel j on
// the point x_i for class c is the sum over images m of character(c, m) times the influence of
// image m of panel j, which equals the influence of panel j at the mirrored point (mirrors are
// isometries that map each image panel, normal included, onto the stored one).
//
// Rigid-body modes belong to one class each (n_j of the mirrored panel = +/- n_j):
//   y = 0 plane: surge, heave, pitch symmetric; sway, roll, yaw antisymmetric;
//   x = 0 plane: sway, heave, roll symmetric; surge, pitch, yaw antisymmetric.
// (Newman 1977, "Marine Hydrodynamics", sec. 6.19; WAMIT User Manual, ISX/ISY.)
#include <array>
#include <vector>

#include <Eigen/Core>

#include "meshes/mesh.hpp"

namespace hydrobem::panel {

class SymmetryGroup {
 public:
  explicit SymmetryGroup(meshes::Symmetry symmetry);

  const meshes::Symmetry& symmetry() const { return symmetry_; }
  int size() const { return static_cast<int>(images_.size()); }  // images = classes = 1, 2 or 4

  // The mirror image m of a point (image 0 is the identity).
  Eigen::Vector3d reflect(const Eigen::Vector3d& x, int image) const;
  // +1 or -1: how a solution of class c changes under mirror m.
  double character(int cls, int image) const;
  // The class of rigid-body mode j (0..5: surge..yaw; mode 6b + j of body b is mode j).
  int mode_class(int mode) const;
  // Projects a function sampled at the images of a point, f[m] = f(image m of x), onto class c:
  // (1/n) sum_m character(c, m) f[m]. The classes' parts add up to f(x).
  template <class T>
  T project(const std::array<T, 4>& sampled, int cls) const {
    T sum = sampled[0] * character(cls, 0);
    for (int m = 1; m < size(); ++m) sum += sampled[m] * character(cls, m);
    return sum / static_cast<double>(size());
  }

 private:
  struct Mirror {
    bool flip_y;  // y -> -y (mirror about the plane y = 0)
    bool flip_x;  // x -> -x (mirror about the plane x = 0)
  };
  meshes::Symmetry symmetry_;
  std::vector<Mirror> images_;
  std::vector<Mirror> classes_;  // flip_y = antisymmetric about y = 0, flip_x likewise
};

}  // namespace hydrobem::panel
