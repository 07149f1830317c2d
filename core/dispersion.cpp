// The linear dispersion relation (core/dispersion.hpp states it, its units and its source).
#include "core/dispersion.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace hydrobem::core {

double wave_number_from_deep(double K, double depth) {
  require_option(K >= 0.0 && std::isfinite(K), "K", K, "the deep-water wave number must be finite and not negative");
  require_option(depth > 0.0, "depth", depth, "must be positive (infinity for deep water)");
  if (K == 0.0 || std::isinf(depth)) return K;
  // Non-dimensional form x tanh(x) = a with x = k h, a = K h (Newman 1977, sec. 6.2).
  const double a = K * depth;
  // Where tanh(a) rounds to 1 the root x >= a has tanh(x) = 1 as well: x = a to round-off.
  if (std::tanh(a) == 1.0) return K;
  // Start: Fenton & McKee (1990), "On calculating the lengths of water waves", Coastal Eng. 14,
  // 499-513: x = a coth^{2/3}(a^{3/4}), within 1.7% of the root for every a. From there Newton
  // on f(x) = x tanh(x) - a (increasing on x > 0) converges quadratically, in 4 steps or fewer;
  // it stops once a step is at round-off.
  double x = a / std::pow(std::tanh(std::pow(a, 0.75)), 2.0 / 3.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double t = std::tanh(x);
    const double step = (x * t - a) / (t + x * (1.0 - t * t));
    x -= step;
    if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * x) break;
  }
  return x / depth;
}

double wave_number(double omega, double depth, double g) {
  require_option(omega >= 0.0 && std::isfinite(omega), "omega", omega, "must be finite and not negative (rad/s)");
  require_option(g > 0.0 && std::isfinite(g), "g", g, "must be positive and finite (m/s^2)");
  return wave_number_from_deep(omega * omega / g, depth);
}

}  // namespace hydrobem::core
