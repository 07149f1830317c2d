#include "wake/passing_track.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "wake/steady_waves.hpp"

namespace hydrobem::wake {
namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

void PassingTrack::validate() const {
  require_option(speed > 0.0 && std::isfinite(speed), "speed", speed, "must be positive (m/s)");
  require_option(std::isfinite(direction_deg), "direction_deg", direction_deg, "must be finite (deg)");
  require_option(std::isfinite(track_x), "track_x", track_x, "must be finite (m)");
  require_option(std::isfinite(track_y), "track_y", track_y, "must be finite (m)");
  require_option(std::isfinite(abeam_time), "abeam_time", abeam_time, "must be finite (s)");
}

Eigen::Vector2d PassingTrack::midship(double t) const {
  const double gamma = direction_deg * pi / 180.0;
  return Eigen::Vector2d(track_x, track_y) + speed * (t - abeam_time) * Eigen::Vector2d(std::cos(gamma), std::sin(gamma));
}

Eigen::Vector2d PassingTrack::to_ship_frame(double px, double py, double t) const {
  const double gamma = direction_deg * pi / 180.0;
  const Eigen::Vector2d forward(std::cos(gamma), std::sin(gamma)), port(-std::sin(gamma), std::cos(gamma));
  const Eigen::Vector2d d = Eigen::Vector2d(px, py) - midship(t);
  return {d.dot(forward), d.dot(port)};
}

int PassingTrack::side_of(double px, double py) const { return to_ship_frame(px, py, abeam_time).y() >= 0.0 ? 1 : -1; }

void TimeGrid::validate() const {
  require_option(std::isfinite(start), "start", start, "must be finite (s)");
  require_option(step > 0.0 && std::isfinite(step), "step", step, "must be positive (s)");
  require_option(count >= 2, "count", count, "must be at least 2 samples");
}

void ComponentOptions::validate() const {
  require_option(minimum_relative_amplitude >= 0.0 && minimum_relative_amplitude < 1.0, "minimum_relative_amplitude",
          minimum_relative_amplitude, "must lie in [0, 1)");
}

std::vector<double> elevation_series(const KelvinWake& wake, const PassingTrack& track, double px, double py,
                                     const TimeGrid& grid) {
  track.validate();
  grid.validate();
  std::vector<double> series(static_cast<std::size_t>(grid.count));
  for (int i = 0; i < grid.count; ++i) {
    const Eigen::Vector2d local = track.to_ship_frame(px, py, grid.time(i));
    series[i] = wake.elevation(local.x(), local.y());
  }
  return series;
}

DirectionalDecomposition directional_components(const std::vector<double>& record, const TimeGrid& grid,
                                                const PassingTrack& track, double px, double py, double g,
                                                double depth, const ComponentOptions& options) {
  track.validate();
  grid.validate();
  options.validate();
  if (record.size() != static_cast<std::size_t>(grid.count))
    throw InputError("", 0, "record", "has " + std::to_string(record.size()) + " samples, the grid " + std::to_string(grid.count));

  DirectionalDecomposition out;
  const int n = grid.count;
  double mean = 0.0;
  for (double value : record) mean += value;
  mean /= n;
  out.mean = mean;
  double variance = 0.0;
  for (double value : record) variance += (value - mean) * (value - mean);
  variance /= n;

  // theta = 0 is the slowest steady wave: omega_0 = k(0) U.
  out.slowest_free_wave_omega = steady_wave_number(0.0, track.speed, g, depth) * track.speed;
  const int side = track.side_of(px, py);

  // Discrete Fourier transform, bin by bin (O(n^2); records are a few thousand samples).
  struct Bin { double omega, amplitude, phase; };
  std::vector<Bin> bins;
  double largest = 0.0;
  for (int m = 1; 2 * m <= n; ++m) {
    const double omega = 2.0 * pi * m / (n * grid.step);
    std::complex<double> sum = 0.0;
    for (int i = 0; i < n; ++i) sum += (record[i] - mean) * std::polar(1.0, -omega * grid.time(i));
    const double scale = (2 * m == n) ? 1.0 / n : 2.0 / n;  // the Nyquist bin is real and counted once
    bins.push_back({omega, scale * std::abs(sum), std::arg(sum)});
    largest = std::max(largest, bins.back().amplitude);
  }

  double kept = 0.0, unassigned = 0.0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    const Bin& bin = bins[b];
    const bool nyquist = 2 * static_cast<int>(b + 1) == n;
    const double bin_variance = nyquist ? bin.amplitude * bin.amplitude : 0.5 * bin.amplitude * bin.amplitude;
    if (bin.omega < out.slowest_free_wave_omega) {
      unassigned += bin_variance;
      continue;
    }
    if (bin.amplitude < options.minimum_relative_amplitude * largest || bin.amplitude == 0.0) continue;
    const double theta = side * steady_wave_angle(bin.omega, track.speed, g, depth);
    DirectionalComponent c;
    c.amplitude = bin.amplitude;
    c.omega = bin.omega;
    c.phase = bin.phase;
    c.theta_deg = theta * 180.0 / pi;
    c.heading_deg = std::fmod(std::fmod(track.direction_deg + c.theta_deg, 360.0) + 360.0, 360.0);
    out.components.push_back(c);
    kept += bin_variance;
  }
  out.kept_variance_fraction = variance > 0.0 ? kept / variance : 0.0;
  out.no_free_wave_variance_fraction = variance > 0.0 ? unassigned / variance : 0.0;
  return out;
}

}  // namespace hydrobem::wake
