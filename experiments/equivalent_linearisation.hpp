#pragma once
// The fixed point of the equivalent linearisation of quadratic damping, mode by mode: the linear
// damping B_eq,j that dissipates, on the record's response, what b_2,j |v| v does,
//   B_eq,j = sqrt(8 / pi) sigma_v,j(B_eq) b_2,j
// (a Gaussian response; Borgman 1969, e.g. Journee & Massie 2001, sec. 6.3.2, as
// experiments/replay.hpp states it), sigma_v,j the rms velocity of mode j that the response
// with B_eq has. The caller evaluates the right-hand side, B_next, for the current B_eq;
// this class gives the next B_eq. Shared by the replay (experiments/replay.cpp) and the
// diagnosis's forward model (diagnosis/model_extension.cpp), so that both follow the same
// iterates.
//
// The iteration, in x = log B_eq per mode: F(x) = log B_next(e^x) - x decreases, with slope
// F' = -1 + d log sigma / d log B_eq between -2 (a damped resonance, sigma ~ 1 / B_eq) and -1 (far
// from it). The relaxed step x <- x + r F (r = 1: B_eq <- B_next) contracts only by |1 + r F'|
// per step; once a mode has two positive iterates the secant step x <- x - F / s, s the slope
// through them, converges superlinearly (on the shared tanker's diagnosis, 5.5 iterations per
// linearisation to 1e-8 instead of 20). A secant slope outside [-4, -0.25] (coupled modes bend F)
// or a residual |F| that grew falls back to the relaxed step. A mode whose B_eq or B_next is 0
// takes B_next.
#include <array>

#include <Eigen/Core>

namespace hydrobem::experiments {

class EquivalentDampingIteration {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  // relaxation r in (0, 1]: the relaxed step's size in log B_eq.
  explicit EquivalentDampingIteration(double relaxation = 1.0) : relaxation_(relaxation) {}
  // The next B_eq from the current one and the B_next it implies (N s/m, N m s/rad; >= 0).
  Vector6d next(const Vector6d& current, const Vector6d& implied);

 private:
  double relaxation_;
  Vector6d previous_x_ = Vector6d::Zero(), previous_f_ = Vector6d::Zero();
  std::array<bool, 6> has_previous_{};
};

}  // namespace hydrobem::experiments
