// The equivalent linearisation's fixed-point iteration (experiments/equivalent_linearisation.hpp)
// on right-hand sides with known roots: a damped resonance, where sigma_v ~ 1 / (B_eq + b), and a
// weak dependence far from it; the modes iterate independently.
#include "experiments/equivalent_linearisation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hydrobem::experiments {
namespace {

using Vector6d = EquivalentDampingIteration::Vector6d;

// Resonance: B_next = k / (B + b) (sigma_v of a resonance damped by the linear b plus B_eq), whose
// fixed point is the positive root of B^2 + b B - k = 0. Far from resonance: B_next = c (1 + B /
// (100 c))^-0.2, a slope d log B_next / d log B near -0.002.
Vector6d implied(const Vector6d& b) {
  Vector6d out = Vector6d::Zero();
  out[3] = 4.0e18 / (b[3] + 1.0e8);
  out[4] = 3.0e9 * std::pow(1.0 + b[4] / 3.0e11, -0.2);
  return out;  // no quadratic damping in the other modes
}

int iterations_to(double tolerance, double relaxation, Vector6d& b) {
  EquivalentDampingIteration iteration(relaxation);
  b.setZero();
  for (int k = 1; k <= 200; ++k) {
    const Vector6d next = implied(b);
    if ((next - b).cwiseAbs().maxCoeff() <= tolerance * next.cwiseAbs().maxCoeff()) return k;
    b = iteration.next(b, next);
  }
  return 201;
}

TEST(EquivalentDampingIteration, ReachesTheFixedPointOfAResonanceAndOfAWeakDependence) {
  Vector6d b;
  const int n = iterations_to(1e-12, 0.5, b);
  const double root = 0.5 * (-1.0e8 + std::sqrt(1.0e16 + 4.0 * 4.0e18));
  EXPECT_NEAR(b[3], root, 1e-10 * root);
  EXPECT_NEAR(b[4], implied(b)[4], 1e-10 * b[4]);
  for (int j : {0, 1, 2, 5}) EXPECT_EQ(b[j], 0.0) << j;
  EXPECT_LE(n, 10);  // superlinear: a relaxed iteration alone needs several times more (below)
}

TEST(EquivalentDampingIteration, ConvergesWhereThePlainStepOscillates) {
  // The plain iteration B <- B_next (r = 1, the replay's before the secant) on the resonance: its
  // log slope is -1, so it oscillates between two values; the relaxed geometric step for any r is
  // counted by hand below.
  auto count = [](double r) {
    Vector6d b = Vector6d::Zero();
    for (int k = 1; k <= 500; ++k) {
      const Vector6d next = implied(b);
      if ((next - b).cwiseAbs().maxCoeff() <= 1e-12 * next.cwiseAbs().maxCoeff()) return k;
      for (int j = 0; j < 6; ++j) b[j] = b[j] > 0.0 && next[j] > 0.0 ? std::pow(b[j], 1.0 - r) * std::pow(next[j], r) : next[j];
    }
    return 501;
  };
  Vector6d b;
  const int secant = iterations_to(1e-12, 1.0, b);
  EXPECT_GT(count(1.0), 500);  // never converges
  EXPECT_LE(secant, 12);
  EXPECT_LE(secant, count(0.8));
}

}  // namespace
}  // namespace hydrobem::experiments
