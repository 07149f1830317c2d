#include "wake/steady_waves.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/dispersion.hpp"
#include "core/error.hpp"

namespace hydrobem::wake {
namespace {

void require_positive(double value, const char* field) {
  if (value > 0.0 && !std::isnan(value)) return;
  std::ostringstream message;
  message << value << " must be positive";
  throw InputError("", 0, field, message.str());
}

// The positive root x of tanh(x) = mu x, 0 < mu < 1. f(x) = mu x - tanh x is convex on x > 0 with
// f(0) = 0, f'(0) < 0, and f(1/mu) > 0, so Newton's iteration from 1/mu falls monotonically onto
// the root.
double root_of_tanh_line(double mu) {
  double x = 1.0 / mu;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double t = std::tanh(x);
    const double step = (mu * x - t) / (mu - (1.0 - t * t));
    x -= step;
    if (std::abs(step) <= 1e-15 * x) break;
  }
  return x;
}

}  // namespace

double depth_froude_number(double speed, double g, double depth) {
  require_positive(g, "g");
  require_positive(depth, "depth");
  return std::isinf(depth) ? 0.0 : std::abs(speed) / std::sqrt(g * depth);
}

double steady_wave_number(double theta, double speed, double g, double depth) {
  require_positive(speed, "speed");
  const double c = std::cos(theta);
  const double froude = depth_froude_number(speed, g, depth);
  if (!(c > 0.0)) throw InputError("", 0, "theta", "must lie strictly between -90 and 90 degrees");
  const double deep = g / (speed * speed * c * c);
  if (froude == 0.0) return deep;
  const double mu = froude * froude * c * c;
  if (mu >= 1.0) {
    std::ostringstream message;
    message << "no steady wave: F_h cos(theta) = " << froude * c << " is not below 1 (supercritical depth Froude number)";
    throw InputError("", 0, "speed", message.str());
  }
  return root_of_tanh_line(mu) / depth;
}

double steady_wave_angle(double omega, double speed, double g, double depth) {
  require_positive(speed, "speed");
  const double k = core::wave_number(omega, depth, g);
  const double c = omega / (k * speed);
  if (!(c <= 1.0 + 1e-12)) {
    std::ostringstream message;
    message << omega << " rad/s is below the slowest steady wave's frequency " << steady_wave_number(0.0, speed, g, depth) * speed
            << " rad/s";
    throw InputError("", 0, "omega", message.str());
  }
  return std::acos(std::min(1.0, c));
}

double group_velocity_ratio(double k, double depth) {
  if (std::isinf(depth)) return 0.5;
  const double two_kh = 2.0 * k * depth;
  if (two_kh > 700.0) return 0.5;
  return two_kh == 0.0 ? 1.0 : 0.5 * (1.0 + two_kh / std::sinh(two_kh));
}

double wedge_half_angle(double depth_froude) {
  if (!(depth_froude >= 0.0 && depth_froude < 1.0)) {
    std::ostringstream message;
    message << depth_froude << " must lie in [0, 1): the wedge of a supercritical ship is asin(1/F_h)";
    throw InputError("", 0, "depth_froude", message.str());
  }
  if (depth_froude == 0.0) return std::asin(1.0 / 3.0);
  // In units g = 1, h = 1, U = F_h; alpha(theta) scanned on a fine grid, then refined by golden
  // section around the largest value.
  const double depth = 1.0, g = 1.0, speed = depth_froude;
  auto alpha = [&](double theta) {
    const double k = steady_wave_number(theta, speed, g, depth);
    const double n = group_velocity_ratio(k, depth);
    const double c = std::cos(theta), s = std::sin(theta);
    return std::atan2(n * c * s, 1.0 - n * c * c);
  };
  const int samples = 4000;
  const double top = 0.5 * std::numbers::pi * (1.0 - 1e-9);
  int best = 1;
  double best_value = -1.0;
  for (int i = 1; i < samples; ++i) {
    const double value = alpha(top * i / samples);
    if (value > best_value) { best_value = value; best = i; }
  }
  double a = top * (best - 1) / samples, b = top * (best + 1) / samples;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 100 && b - a > 1e-13; ++iteration) {
    const double c1 = b - ratio * (b - a), c2 = a + ratio * (b - a);
    if (alpha(c1) > alpha(c2)) b = c2; else a = c1;
  }
  return alpha(0.5 * (a + b));
}

}  // namespace hydrobem::wake
