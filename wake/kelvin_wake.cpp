#include "wake/kelvin_wake.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "wake/gauss_legendre.hpp"
#include "wake/steady_waves.hpp"

namespace hydrobem::wake {
namespace {

constexpr double pi = std::numbers::pi;

// cosh k(z + h) / cosh kh without overflow; e^{kz} in deep water (z <= 0).
double depth_factor(double k, double z, double depth) {
  if (std::isinf(depth)) return std::exp(k * z);
  return (std::exp(k * z) + std::exp(-k * (z + 2.0 * depth))) / (1.0 + std::exp(-2.0 * k * depth));
}

}  // namespace

void WakeOptions::validate() const {
  require_option(max_angle_deg > 0.0 && max_angle_deg < 90.0, "max_angle_deg", max_angle_deg, "must lie in (0, 90) degrees");
  require_option(taper_deg >= 0.0 && taper_deg < max_angle_deg, "taper_deg", taper_deg, "must lie in [0, max_angle_deg)");
  require_option(max_x >= 0.0, "max_x", max_x, "must not be negative (m; 0 = 10 ship lengths)");
  require_option(max_y >= 0.0, "max_y", max_y, "must not be negative (m; 0 = 2 ship lengths)");
  require_option(points_per_oscillation >= 4.0, "points_per_oscillation", points_per_oscillation, "must be at least 4");
  require_option(quadrature_order >= 2 && quadrature_order <= 32, "quadrature_order", quadrature_order, "must lie in [2, 32]");
}

KelvinWake::KelvinWake(const HullForm& hull, double speed, double g, double depth, const WakeOptions& options)
    : hull_(hull), speed_(speed), g_(g), depth_(depth), options_(options) {
  hull_.validate();
  options_.validate();
  require_option(speed > 0.0 && std::isfinite(speed), "speed", speed, "must be positive (m/s)");
  require_option(g > 0.0, "g", g, "must be positive (m/s^2)");
  require_option(depth > hull.draft, "depth", depth, "must exceed the draft (m; infinity = deep water)");
  const double froude = depth_froude_number(speed, g, depth);
  require_option(froude < 1.0, "speed", speed,
          "gives a depth Froude number U / sqrt(g h) of 1 or more: the steady pattern needs F_h < 1");

  const double k0 = g / (speed * speed);
  const double theta_max = options_.max_angle_deg * pi / 180.0;
  const double taper = options_.taper_deg * pi / 180.0;
  const double u_max = std::tan(theta_max);
  const double max_x = options_.max_x > 0.0 ? options_.max_x : 10.0 * hull.length;
  const double max_y = options_.max_y > 0.0 ? options_.max_y : 2.0 * hull.length;
  // |d(kP)/du| <= k0 (|x| + |y| (1 + 2u^2) / sqrt(1 + u^2)) for the deep-water k = k0 (1 + u^2),
  // an upper bound in finite depth too (k there is smaller); the hull adds its half-length to x.
  const double rate = k0 * (max_x + 0.5 * hull.length + max_y * 2.0 * std::sqrt(1.0 + u_max * u_max));
  const double oscillations = rate * 2.0 * u_max / (2.0 * pi);
  const int order = options_.quadrature_order;
  const int panels = std::max(4, static_cast<int>(std::ceil(oscillations * options_.points_per_oscillation / order)));
  const QuadratureRule rule = gauss_legendre(order, -u_max, u_max, panels);

  // Hull rules fine enough for the shortest wave kept (k at theta_max): panels of at most half an
  // oscillation of sin(kappa x) along the hull and of 2 / k of the decay e^{kz} down it. The
  // weights carry the hull's shape: f'(x) along, g(z) = 1 - |z/T|^q down.
  const double k_max = steady_wave_number(theta_max, speed, g, depth);
  const double half_length = 0.5 * hull.length;
  const int x_panels = std::max(4, static_cast<int>(std::ceil(k_max * std::cos(theta_max) * half_length / pi)) + 2);
  along_ = gauss_legendre(order, 0.0, half_length, x_panels);
  for (std::size_t i = 0; i < along_.nodes.size(); ++i)
    along_.weights[i] *= -hull.waterline_exponent * std::pow(along_.nodes[i] / half_length, hull.waterline_exponent - 1.0) / half_length;
  const int z_panels = std::max(4, static_cast<int>(std::ceil(k_max * hull.draft / 2.0)));
  down_ = gauss_legendre(order, -hull.draft, 0.0, z_panels);
  for (std::size_t i = 0; i < down_.nodes.size(); ++i)
    down_.weights[i] *= 1.0 - std::pow(std::abs(down_.nodes[i]) / hull.draft, hull.section_exponent);

  waves_.reserve(rule.nodes.size());
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double u = rule.nodes[i];
    const double theta = std::atan(u);
    double weight = rule.weights[i] / (1.0 + u * u);  // dtheta = du / (1 + u^2)
    const double distance_to_cut = theta_max - std::abs(theta);
    if (taper > 0.0 && distance_to_cut < taper) weight *= 0.5 * (1.0 - std::cos(pi * distance_to_cut / taper));
    FreeWave wave;
    wave.theta = theta;
    wave.wave_number = steady_wave_number(theta, speed, g, depth);
    wave.omega = wave.wave_number * speed * std::cos(theta);
    wave.amplitude = amplitude_function(theta);
    wave.weight = weight;
    waves_.push_back(wave);
    kx_.push_back(wave.wave_number * std::cos(theta));
    ky_.push_back(wave.wave_number * std::sin(theta));
    aw_.push_back(wave.amplitude * weight);
  }
}

std::complex<double> KelvinWake::amplitude_function(double theta) const {
  const double k = steady_wave_number(theta, speed_, g_, depth_);
  const double c = std::cos(theta);
  const double kappa = k * c;  // wave number along the track

  // x integral of the odd f'(x) = d/dx [1 - |2x/L|^p]: int f' e^{-i kappa x} dx = -2i int_0^{L/2} f' sin(kappa x) dx.
  double sine_integral = 0.0;
  for (std::size_t i = 0; i < along_.nodes.size(); ++i) sine_integral += along_.weights[i] * std::sin(kappa * along_.nodes[i]);
  const std::complex<double> x_integral(0.0, -2.0 * sine_integral);

  // z integral of g(z) C(k, z), g = 1 - |z/T|^q.
  double z_integral = 0.0;
  for (std::size_t i = 0; i < down_.nodes.size(); ++i) z_integral += down_.weights[i] * depth_factor(k, down_.nodes[i], depth_);

  // D = tanh kh - kh / cosh^2 kh: the k-derivative of the dispersion function at its root, over -g.
  double d = 1.0;
  if (!std::isinf(depth_)) {
    const double kh = k * depth_;
    const double sech = kh > 350.0 ? 0.0 : 1.0 / std::cosh(kh);
    d = std::tanh(kh) - kh * sech * sech;
  }
  const double prefactor = -2.0 * speed_ * speed_ * k * k * c / (pi * g_ * d);
  return prefactor * 0.5 * hull_.beam * x_integral * z_integral;
}

double KelvinWake::elevation(double x, double y) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < aw_.size(); ++i) {
    const double phase = kx_[i] * x + ky_[i] * y;
    if (phase >= 0.0) continue;  // H(-P): no wave ahead of the line through the ship normal to it
    sum += aw_[i].real() * std::cos(phase) - aw_[i].imag() * std::sin(phase);
  }
  return sum;
}

double KelvinWake::wave_resistance(double density) const {
  if (!std::isinf(depth_)) throw InputError("", 0, "depth", "the far-field wave resistance is implemented for deep water only");
  double sum = 0.0;
  for (const FreeWave& wave : waves_) {
    const double c = std::cos(wave.theta);
    sum += std::norm(wave.amplitude) * c * c * c * wave.weight;
  }
  return 0.5 * pi * density * speed_ * speed_ * sum;
}

}  // namespace hydrobem::wake
