#include "wake/suction_force.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "wake/gauss_legendre.hpp"

namespace hydrobem::wake {
namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

void SuctionOptions::validate() const {
  require_option(quadrature_order >= 2 && quadrature_order <= 32, "quadrature_order", quadrature_order, "must lie in [2, 32]");
  require_option(panels >= 1, "panels", panels, "must be at least 1");
  require_option(image_tolerance > 0.0 && image_tolerance < 1.0, "image_tolerance", image_tolerance, "must lie in (0, 1)");
  require_option(max_images >= 1, "max_images", max_images, "must be at least 1");
}

SuctionModel::SuctionModel(const HullForm& passing, const HullForm& at_rest, double density, double depth,
                           const SuctionOptions& options)
    : density_(density), depth_(depth), clearance_(0.5 * (passing.beam + at_rest.beam)), options_(options) {
  passing.validate();
  at_rest.validate();
  options_.validate();
  require_option(density > 0.0, "density", density, "must be positive (kg/m^3)");
  require_option(depth > std::max(passing.draft, at_rest.draft), "depth", depth, "must exceed both drafts (m)");
  const QuadratureRule r1 = gauss_legendre(options.quadrature_order, -0.5 * passing.length, 0.5 * passing.length, options.panels);
  for (std::size_t i = 0; i < r1.nodes.size(); ++i) {
    x1_.push_back(r1.nodes[i]);
    w1_.push_back(r1.weights[i] * passing.section_area_slope(r1.nodes[i]));
  }
  const QuadratureRule r2 = gauss_legendre(options.quadrature_order, -0.5 * at_rest.length, 0.5 * at_rest.length, options.panels);
  for (std::size_t i = 0; i < r2.nodes.size(); ++i) {
    const double x = r2.nodes[i];
    x2_.push_back(x);
    w2_.push_back(r2.weights[i] * at_rest.section_area_slope(x));
    m2_.push_back(r2.weights[i] * (at_rest.section_area(x) + x * at_rest.section_area_slope(x)));
  }
}

SuctionForce SuctionModel::at(double stagger, double offset, double speed) const {
  if (!(std::abs(offset) > clearance_)) {
    std::ostringstream message;
    message << offset << " m does not clear the two half-beams (" << clearance_ << " m): the hulls would overlap";
    throw InputError("", 0, "track_y", message.str());
  }
  // One image (vertical offset c = 2 n h) of the double integrals; the passing hull is fore-aft
  // symmetric about its midship, so its stations are the same for either direction of travel.
  auto image = [&](double c) {
    double sx = 0.0, sy = 0.0, sn = 0.0;
    const double base = offset * offset + c * c;
    for (std::size_t i = 0; i < x1_.size(); ++i) {
      const double x1 = stagger + x1_[i];
      for (std::size_t j = 0; j < x2_.size(); ++j) {
        const double d = x2_[j] - x1;
        const double r2 = d * d + base;
        const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
        sx += w1_[i] * w2_[j] * d * inv_r3;
        sy += w1_[i] * w2_[j] * inv_r3;
        sn += w1_[i] * m2_[j] * inv_r3;
      }
    }
    return SuctionForce{-sx, offset * sy, offset * sn};
  };
  SuctionForce sum = image(0.0);
  if (!std::isinf(depth_)) {
    for (int n = 1; n <= options_.max_images; ++n) {
      const SuctionForce term = image(2.0 * n * depth_);
      sum.surge += 2.0 * term.surge;  // z = +2nh and -2nh
      sum.sway += 2.0 * term.sway;
      sum.yaw += 2.0 * term.yaw;
      const double scale = std::max({std::abs(sum.surge), std::abs(sum.sway), std::abs(sum.yaw)});
      const double change = 2.0 * std::max({std::abs(term.surge), std::abs(term.sway), std::abs(term.yaw)});
      if (change <= options_.image_tolerance * scale) break;
    }
  }
  const double factor = density_ * speed * speed / (2.0 * pi);
  return {factor * sum.surge, factor * sum.sway, factor * sum.yaw};
}

std::vector<SuctionForce> suction_series(const SuctionModel& model, const PassingTrack& track, const TimeGrid& grid) {
  track.validate();
  grid.validate();
  const double direction = std::fmod(std::fmod(track.direction_deg, 360.0) + 360.0, 360.0);
  if (std::abs(direction) > 1e-9 && std::abs(direction - 180.0) > 1e-9 && std::abs(direction - 360.0) > 1e-9)
    throw InputError("", 0, "direction_deg",
                     std::to_string(track.direction_deg) + " is not 0 or 180: the slender-body suction needs a track "
                     "parallel to the axis of the ship at rest");
  std::vector<SuctionForce> series;
  series.reserve(static_cast<std::size_t>(grid.count));
  for (int i = 0; i < grid.count; ++i) {
    const Eigen::Vector2d m = track.midship(grid.time(i));
    series.push_back(model.at(m.x(), m.y(), track.speed));
  }
  return series;
}

}  // namespace hydrobem::wake
