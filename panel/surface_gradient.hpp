#pragma once
// The tangential (surface) gradient of a function known at the panel centroids of a body, for
// the fluid velocity on the body from the panel potentials of the potential formulation (the
// near-field mean drift, panel/mean_drift.hpp).
//
// At each panel the gradient comes from a weighted least-squares fit of
//     f(t) = a + b . t + (1/2) t^T C t      (the quadratic terms only with >= 9 points)
// to the centroid values of a compact stencil, in the panel's tangent-plane coordinates t (m):
// the panel itself and the panels that share a corner with it (one ring), grown ring by ring
// over shared corners until it holds `min_stencil` panels (at most 3 rings). Panels across an
// edge sharper than `min_cosine` (cosine of the angle between the normals) stay out, so that a
// chine, bilge or transom edge does not mix two faces. Weights 1 / (d^2 + s^2 / 4), d the
// centroid distance, s the panel size. The compact stencil keeps the fit local: a fit over a
// fixed radius of a few panel sizes spans a large part of a short wave on elongated panels
// (on the FPSO's 9 m x 2.3 m bottom panels at T = 6.5 s it missed 31% of int |grad phi_I|^2).
// The error of the quadratic fit is O(h^2) on a smooth surface.
#include <array>
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace hydrobem::panel {

struct SurfacePanels {
  std::vector<std::array<Eigen::Vector3d, 4>> corners;  // a triangle repeats corner 3
  std::vector<Eigen::Vector3d> centroid, normal;        // m; unit normal
  std::vector<double> size;                             // m
};

class SurfaceGradient {
 public:
  // Throws InputError when min_stencil < 3 or min_cosine is outside (-1, 1).
  SurfaceGradient(const SurfacePanels& panels, double min_cosine, int min_stencil);

  // The tangential gradient at panel k of the function with centroid values f.
  Eigen::Vector3cd tangential(std::size_t k, const Eigen::VectorXcd& f) const;
  // The panels of k's stencil (k included).
  const std::vector<std::size_t>& stencil(std::size_t k) const { return stencil_[k]; }

 private:
  std::vector<std::vector<std::size_t>> stencil_;
  // grad_t f(k) = e1 sum_i c1[i] f(stencil[i]) + e2 sum_i c2[i] f(stencil[i])
  std::vector<Eigen::VectorXd> c1_, c2_;
  std::vector<Eigen::Vector3d> e1_, e2_;
};

}  // namespace hydrobem::panel
