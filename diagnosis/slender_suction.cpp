#include "diagnosis/slender_suction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kImageTolerance = 1e-6;  // the terms fall as n^-3: the tail is below ~ N term / 2
constexpr int kMaxImages = 100000;

// Simpson stations and weights on [-L/2, L/2] (n even intervals): (h/3) [1 4 2 4 ... 4 1].
void simpson(double length, int intervals, std::vector<double>& x, std::vector<double>& w) {
  const double h = length / intervals;
  for (int i = 0; i <= intervals; ++i) {
    x.push_back(-0.5 * length + h * i);
    w.push_back(h / 3.0 * (i == 0 || i == intervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)));
  }
}

// The parabolic area curve S = S_m (1 - (2x/L)^2), S_m = 3 V / (2 L), and its slope.
double area(const SlenderHull& hull, double x) { return 1.5 * hull.volume / hull.length * (1.0 - 4.0 * x * x / (hull.length * hull.length)); }
double area_slope(const SlenderHull& hull, double x) { return -12.0 * hull.volume * x / (hull.length * hull.length * hull.length); }

void check(const SlenderHull& hull, const std::string& field) {
  if (!(hull.length > 0.0 && std::isfinite(hull.length))) throw InputError("", 0, field + ".length", "must be > 0 m");
  if (!(hull.volume > 0.0 && std::isfinite(hull.volume))) throw InputError("", 0, field + ".volume", "must be > 0 m^3");
}

}  // namespace

SlenderSuction::SlenderSuction(SlenderHull passing, SlenderHull at_rest, double density, double depth, int intervals)
    : density_(density), depth_(depth) {
  check(passing, "passing_ship");
  check(at_rest, "ship");
  if (!(density > 0.0)) throw InputError("", 0, "density", "must be > 0 kg/m^3");
  if (!(depth > 0.0)) throw InputError("", 0, "depth", "must be > 0 m (infinity for deep water)");
  if (intervals < 4) throw InputError("", 0, "intervals", "must be >= 4");
  intervals += intervals % 2;
  std::vector<double> w;
  simpson(passing.length, intervals, x1_, w);
  for (std::size_t i = 0; i < x1_.size(); ++i) w1_.push_back(w[i] * area_slope(passing, x1_[i]));
  w.clear();
  simpson(at_rest.length, intervals, x2_, w);
  for (std::size_t i = 0; i < x2_.size(); ++i) {
    w2_.push_back(w[i] * area_slope(at_rest, x2_[i]));
    m2_.push_back(w[i] * (area(at_rest, x2_[i]) + x2_[i] * area_slope(at_rest, x2_[i])));
  }
}

SuctionLoad SlenderSuction::at(double stagger, double offset, double velocity) const {
  if (!(std::abs(offset) > 0.0)) throw InputError("", 0, "passing_ship.track_y_m", "the passing ship's track must not pass through the ship");
  const auto term = [&](double vertical_square) {
    SuctionLoad sum;
    for (std::size_t i = 0; i < x1_.size(); ++i)
      for (std::size_t j = 0; j < x2_.size(); ++j) {
        const double dx = x2_[j] - (stagger + x1_[i]);
        const double r2 = dx * dx + offset * offset + vertical_square;
        const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
        sum.surge -= w1_[i] * w2_[j] * dx * inv_r3;
        sum.sway += w1_[i] * w2_[j] * offset * inv_r3;
        sum.yaw += w1_[i] * m2_[j] * offset * inv_r3;
      }
    return sum;
  };
  SuctionLoad total = term(0.0);
  if (std::isfinite(depth_)) {
    for (int n = 1; n <= kMaxImages; ++n) {
      const SuctionLoad image = term(4.0 * n * n * depth_ * depth_);
      total.surge += 2.0 * image.surge, total.sway += 2.0 * image.sway, total.yaw += 2.0 * image.yaw;
      const double largest = std::max({std::abs(total.surge), std::abs(total.sway), std::abs(total.yaw / x2_.back())});
      const double change = 2.0 * std::max({std::abs(image.surge), std::abs(image.sway), std::abs(image.yaw / x2_.back())});
      if (change <= kImageTolerance * largest) break;
    }
  }
  const double scale = density_ * velocity * velocity / (2.0 * std::numbers::pi);
  return {scale * total.surge, scale * total.sway, scale * total.yaw};
}

}  // namespace hydrobem::diagnosis
