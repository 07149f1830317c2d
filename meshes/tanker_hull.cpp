#include "meshes/tanker_hull.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "meshes/generator_support.hpp"
#include "meshes/hydrostatics.hpp"

namespace hydrobem::meshes {
namespace {

using detail::CountCandidate;
using detail::MeshBuilder;

constexpr double kPi = std::numbers::pi;
constexpr double kMergeRelative = 1e-9;
constexpr double kStationClustering = 0.5;  // cosine blend toward the stems
constexpr double kGirthClustering = 0.3;    // cosine blend toward the waterline and centreline

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

double midship_coefficient(const TankerOptions& o) {
  return 1.0 - 2.0 * (1.0 - kPi / 4.0) * o.bilge_radius * o.bilge_radius / (o.beam * o.draft);
}

double prismatic(const TankerOptions& o, double p_bow) {
  return 1.0 - o.bow_length / (p_bow + 1.0) - o.stern_length / (o.stern_fullness * p_bow + 1.0);
}

// The midship half-section as a curve of arc length s from the waterline (0) to the centreline
// of the bottom (girth): side, bilge quarter circle, flat bottom.
struct MidshipSection {
  double half_beam, draft, radius;
  double side() const { return draft - radius; }
  double bilge() const { return 0.5 * kPi * radius; }
  double bottom() const { return half_beam - radius; }
  double girth() const { return side() + bilge() + bottom(); }
  // (y, z) at arc length s.
  std::pair<double, double> at(double s) const {
    if (s <= side()) return {half_beam, -s};
    if (s <= side() + bilge()) {
      const double angle = (s - side()) / radius;  // 0 at the side, pi/2 at the bottom
      return {half_beam - radius + radius * std::cos(angle), -side() - radius * std::sin(angle)};
    }
    return {std::max(0.0, half_beam - radius - (s - side() - bilge())), -draft};
  }
};

// The arc lengths s (of the midship section, MidshipSection::at) of n + 1 points that split the
// section scaled by f in y, (f y(s), z(s)), into n pieces of equal length. The scaled section's
// arc length is int sqrt(f^2 y'(s)^2 + z'(s)^2) ds: ds on the side (y' = 0, z' = -1),
// sqrt(f^2 sin^2 t + cos^2 t) ds on the bilge (t = (s - side) / R the angle from the side), f ds
// on the bottom; integrated by the trapezoidal rule on a fine grid and inverted by linear
// interpolation.
std::vector<double> equal_girth_points(const MidshipSection& section, double f, std::size_t n) {
  constexpr std::size_t kSamples = 4096;
  const double girth = section.girth();
  std::vector<double> s(kSamples + 1), length(kSamples + 1, 0.0);
  const auto speed = [&](double at) {
    if (at <= section.side()) return 1.0;
    if (at <= section.side() + section.bilge()) {
      const double t = (at - section.side()) / section.radius;
      return std::sqrt(f * f * std::sin(t) * std::sin(t) + std::cos(t) * std::cos(t));
    }
    return f;
  };
  for (std::size_t m = 0; m <= kSamples; ++m) {
    s[m] = girth * static_cast<double>(m) / kSamples;
    if (m > 0) length[m] = length[m - 1] + 0.5 * (speed(s[m - 1]) + speed(s[m])) * (s[m] - s[m - 1]);
  }
  std::vector<double> points(n + 1);
  std::size_t m = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    const double target = length.back() * static_cast<double>(k) / static_cast<double>(n);
    while (m + 1 < kSamples && length[m + 1] < target) ++m;
    const double piece = length[m + 1] - length[m];
    const double fraction = piece > 0.0 ? std::clamp((target - length[m]) / piece, 0.0, 1.0) : 0.0;
    points[k] = s[m] + fraction * (s[m + 1] - s[m]);
  }
  points.back() = girth;
  return points;
}

// Waterline factor f(x) in [0, 1].
double waterline_factor(const TankerOptions& o, double p_bow, double x) {
  const double half = 0.5 * o.length;
  const double shoulder_fore = half - o.bow_length * o.length;
  const double shoulder_aft = -half + o.stern_length * o.length;
  if (x > shoulder_fore && o.bow_length > 0.0) {
    const double t = std::min(1.0, (x - shoulder_fore) / (o.bow_length * o.length));
    return 1.0 - std::pow(t, p_bow);
  }
  if (x < shoulder_aft && o.stern_length > 0.0) {
    const double t = std::min(1.0, (shoulder_aft - x) / (o.stern_length * o.length));
    return 1.0 - std::pow(t, o.stern_fullness * p_bow);
  }
  return 1.0;
}

}  // namespace

void TankerOptions::validate() const {
  detail::require_positive(length, "length");
  detail::require_positive(beam, "beam");
  detail::require_positive(draft, "draft");
  if (!std::isfinite(bilge_radius) || bilge_radius < 0.0 ||
      bilge_radius > std::min(draft, 0.5 * beam)) {
    throw InputError("", 0, "bilge radius", number(bilge_radius) +
                     " m must lie between 0 and min(draft, beam / 2) = " +
                     number(std::min(draft, 0.5 * beam)) + " m");
  }
  const std::pair<double, const char*> fractions[] = {{bow_length, "bow length"},
                                                      {stern_length, "stern length"}};
  for (const auto& [value, field] : fractions) {
    if (!std::isfinite(value) || value <= 0.0 || value >= 1.0) {
      throw InputError("", 0, field, number(value) + " (a fraction of the length) must lie in (0, 1)");
    }
  }
  if (bow_length + stern_length > 1.0) {
    throw InputError("", 0, "stern length", "bow length + stern length = " +
                     number(bow_length + stern_length) + " exceeds 1");
  }
  if (!std::isfinite(stern_fullness) || stern_fullness <= 0.0) {
    throw InputError("", 0, "stern fullness", number(stern_fullness) + " must be positive");
  }
  const double cm = midship_coefficient(*this);
  const double low = cm * (1.0 - bow_length - stern_length);
  if (!std::isfinite(block_coefficient) || block_coefficient <= low || block_coefficient >= cm) {
    throw InputError("", 0, "block coefficient", number(block_coefficient) +
                     " cannot be reached: with these bilge radius, bow and stern lengths it must lie in (" +
                     number(low) + ", " + number(cm) + ")");
  }
  if (panels < 16) {
    throw InputError("", 0, "panels", std::to_string(panels) + " is too few; ask for at least 16");
  }
}

double tanker_bow_exponent(const TankerOptions& options) {
  options.validate();
  const double target = options.block_coefficient / midship_coefficient(options);
  // Cp increases monotonically with p_bow; bisection on log p.
  double lo = 1e-6, hi = 1e6;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double mid = std::sqrt(lo * hi);
    (prismatic(options, mid) < target ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

Mesh generate_tanker(const TankerOptions& options) {
  const double p_bow = tanker_bow_exponent(options);  // validates
  const MidshipSection section{0.5 * options.beam, options.draft, options.bilge_radius};
  const double girth = section.girth();
  const double l = options.length;
  // Half body: nx stations x ns girth divisions; square panels amidships when L / nx = G / ns.
  const std::size_t half_target = options.panels / 2;
  const std::size_t ideal = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::sqrt(half_target * girth / l)));
  auto stations_for = [&](std::size_t ns) {
    return std::max<std::size_t>(2, std::lround(static_cast<double>(half_target) / ns));
  };
  const std::size_t ns = detail::choose_resolution(
      options.panels, 2, 3 * ideal + 4,
      [&](std::size_t k) {
        const std::size_t nx = stations_for(k);
        return CountCandidate{2 * nx * k, std::abs(std::log((l / nx) / (girth / k)))};
      },
      "panels");
  const std::size_t nx = stations_for(ns);
  const std::vector<double> stations =
      detail::spacing(nx, options.even_panels ? 0.0 : kStationClustering);
  std::vector<double> girths = detail::spacing(ns, kGirthClustering);
  for (double& fraction : girths) fraction *= girth;

  MeshBuilder builder(kMergeRelative * l);
  // grid[k][i]: u = along the girth (down, then inward), v = aft; (-z) x (-x) = +y on the side.
  std::vector<std::vector<int>> grid(ns + 1, std::vector<int>(nx + 1));
  for (std::size_t i = 0; i <= nx; ++i) {
    const double x = 0.5 * l - l * stations[i];  // bow (i = 0) to stern
    const bool stem = i == 0 || i == nx;
    const double f = stem ? 0.0 : waterline_factor(options, p_bow, x);
    if (options.even_panels) girths = equal_girth_points(section, f, ns);
    for (std::size_t k = 0; k <= ns; ++k) {
      auto [y, z] = section.at(girths[k]);
      if (k == 0) z = 0.0;
      if (k == ns) y = 0.0;
      grid[k][i] = builder.vertex(Vec3(x, f * y, z));
    }
  }
  for (std::size_t k = 0; k < ns; ++k) {
    for (std::size_t i = 0; i < nx; ++i) {
      builder.quad(grid[k][i], grid[k + 1][i], grid[k + 1][i + 1], grid[k][i + 1]);
    }
  }
  return builder.finish("tanker L=" + number(l) + " B=" + number(options.beam) +
                            " T=" + number(options.draft) + " Cb=" + number(options.block_coefficient),
                        options.half);
}

EssoOsakaModel esso_osaka(std::size_t panels, bool half, bool even_panels) {
  EssoOsakaModel model;
  model.hull.panels = panels;
  model.hull.half = half;
  model.hull.even_panels = even_panels;
  HydrostaticsOptions fresh;
  fresh.rho = model.rho;
  const double target_volume = kEssoOsakaMass / model.rho;
  // The volume of the mesh is nearly proportional to T: fixed-point iteration T <- T V* / V(T).
  double center_of_buoyancy_x = 0.0;
  bool converged = false;
  for (int iteration = 0; iteration < 20 && !converged; ++iteration) {
    model.mesh = generate_tanker(model.hull);
    const Hydrostatics h = compute_hydrostatics(model.mesh, fresh);
    center_of_buoyancy_x = h.center_of_buoyancy.x();
    const double ratio = target_volume / h.volume;
    converged = std::abs(ratio - 1.0) < 1e-10;
    if (!converged) model.hull.draft *= ratio;
  }
  HYDROBEM_VERIFY(converged, "the esso-osaka draft iteration did not converge, T = " << model.hull.draft);
  model.mesh.name = "esso-osaka 1:100 model, T=" + number(model.hull.draft) + " m";
  model.mass.mass = kEssoOsakaMass;
  // Floating level (no trim): the COG is above the centre of buoyancy.
  model.mass.cog = Vec3(center_of_buoyancy_x, 0.0, kEssoOsakaKG - model.hull.draft);
  model.mass.gyration_radii = Vec3(0.1705, 0.7947, 0.80);
  return model;
}

}  // namespace hydrobem::meshes
