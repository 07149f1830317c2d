#include "meshes/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "meshes/generator_support.hpp"

namespace hydrobem::meshes {
namespace {

using detail::CountCandidate;
using detail::MeshBuilder;
using detail::spacing;

constexpr double kPi = std::numbers::pi;
// Vertices closer than this fraction of the body size are one vertex.
constexpr double kMergeRelative = 1e-9;
// Blend of cosine spacing toward edges (0 = uniform, 1 = cosine).
constexpr double kEdgeClustering = 0.5;

void require_panels(std::size_t panels) {
  if (panels < 8) {
    throw InputError("", 0, "panels", std::to_string(panels) + " is too few; ask for at least 8");
  }
}

// A dimension for a mesh name: 6 significant digits, no trailing zeros.
std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Each main dimension of a ship-like body (m) > 0, and enough panels.
void require_hull(double length, double beam, double draft, std::size_t panels) {
  detail::require_positive(length, "length");
  detail::require_positive(beam, "beam");
  detail::require_positive(draft, "draft");
  require_panels(panels);
}

// "barge 80 x 10 x 5": the mesh name of a ship-like body.
std::string hull_name(const std::string& kind, double length, double beam, double draft) {
  return kind + " " + format(length) + " x " + format(beam) + " x " + format(draft);
}

double aspect_error(double length_a, double length_b) { return std::abs(std::log(length_a / length_b)); }

// Adds the quads of a structured grid of vertex indices: grid[i][j], i along u, j along v, with
// the (u, v) order giving the outward normal ((P_{i+1,j} - P_ij) x (P_{i,j+1} - P_ij) outward).
void add_grid(MeshBuilder& builder, const std::vector<std::vector<int>>& grid) {
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    for (std::size_t j = 0; j + 1 < grid[i].size(); ++j) {
      builder.quad(grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]);
    }
  }
}

}  // namespace

void HemisphereOptions::validate() const {
  detail::require_positive(radius, "radius");
  require_panels(panels);
}

Mesh generate_hemisphere(const HemisphereOptions& options) {
  options.validate();
  // Half body: n_polar rings x n_azimuth sectors over phi in [0, pi]; square at the waterline
  // when (pi/2) / n_polar = pi / n_azimuth.
  const std::size_t half_target = options.panels / 2;
  const std::size_t ideal = static_cast<std::size_t>(std::sqrt(half_target / 2.0));
  auto azimuth_for = [&](std::size_t n_polar) {
    return std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(
                                        static_cast<double>(half_target) / n_polar)));
  };
  const std::size_t n_polar = detail::choose_resolution(
      options.panels, std::max<std::size_t>(1, ideal / 2), 2 * ideal + 2,
      [&](std::size_t k) {
        const std::size_t n_az = azimuth_for(k);
        return CountCandidate{2 * k * n_az, aspect_error((kPi / 2) / k, kPi / n_az)};
      },
      "panels");
  const std::size_t n_azimuth = azimuth_for(n_polar);

  const double r = options.radius;
  MeshBuilder builder(kMergeRelative * r);
  std::vector<std::vector<int>> grid(n_polar + 1, std::vector<int>(n_azimuth + 1));
  for (std::size_t i = 0; i <= n_polar; ++i) {
    // Polar angle from the waterline (0) down to the pole (pi/2).
    const double alpha = 0.5 * kPi * static_cast<double>(i) / n_polar;
    const double radial = i == n_polar ? 0.0 : r * std::cos(alpha);
    const double z = i == 0 ? 0.0 : -r * std::sin(alpha);
    for (std::size_t j = 0; j <= n_azimuth; ++j) {
      const double phi = kPi * static_cast<double>(j) / n_azimuth;
      const double y = (j == 0 || j == n_azimuth) ? 0.0 : radial * std::sin(phi);
      grid[i][j] = builder.vertex(Vec3(radial * std::cos(phi), y, z));
    }
  }
  // u = polar angle (downwards), v = azimuth (towards +y): (-z) x (+y) = +x, outward.
  add_grid(builder, grid);
  return builder.finish("hemisphere R=" + format(r), options.half);
}

void CylinderOptions::validate() const {
  detail::require_positive(radius, "radius");
  detail::require_positive(draft, "draft");
  require_panels(panels);
}

Mesh generate_cylinder(const CylinderOptions& options) {
  options.validate();
  const double r = options.radius, t = options.draft;
  // Half body: n_azimuth sectors over [0, pi] and m rings split between the side (n_side) and
  // the bottom (n_bottom) in the ratio T : R, so that panels are near square at the waterline
  // (azimuthal step pi R / n_azimuth) when m = n_azimuth (T + R) / (pi R).
  const std::size_t half_target = options.panels / 2;
  auto layout = [&](std::size_t n_azimuth) {
    const std::size_t rings = std::max<std::size_t>(
        2, std::lround(static_cast<double>(half_target) / n_azimuth));
    const std::size_t n_side = std::clamp<std::size_t>(std::lround(rings * t / (t + r)), 1, rings - 1);
    return std::pair{n_side, rings - n_side};
  };
  const std::size_t ideal = static_cast<std::size_t>(std::sqrt(half_target * kPi * r / (t + r)));
  const std::size_t n_azimuth = detail::choose_resolution(
      options.panels, 2, 2 * ideal + 4,
      [&](std::size_t k) {
        const auto [n_side, n_bottom] = layout(k);
        return CountCandidate{2 * k * (n_side + n_bottom),
                              aspect_error(t / n_side, kPi * r / k)};
      },
      "panels");
  const auto [n_side, n_bottom] = layout(n_azimuth);

  // One grid running down the side and in along the bottom to the axis: u = down the side, then
  // inward; v = towards +y. (-z) x (+y) = +x on the side, (-x) x (+y) = -z on the bottom.
  const std::vector<double> side = spacing(n_side, kEdgeClustering);
  const std::vector<double> bottom = spacing(n_bottom, kEdgeClustering);
  std::vector<double> radial, depth;
  for (double s : side) {
    radial.push_back(r);
    depth.push_back(-t * s);
  }
  depth.front() = 0.0;
  for (std::size_t k = 1; k <= n_bottom; ++k) {
    // Rings toward the axis, clustered toward the corner (and the axis) like the side.
    radial.push_back(k == n_bottom ? 0.0 : r * (1.0 - bottom[k]));
    depth.push_back(-t);
  }
  MeshBuilder builder(kMergeRelative * std::max(r, t));
  std::vector<std::vector<int>> grid(radial.size(), std::vector<int>(n_azimuth + 1));
  for (std::size_t i = 0; i < radial.size(); ++i) {
    for (std::size_t j = 0; j <= n_azimuth; ++j) {
      const double phi = kPi * static_cast<double>(j) / n_azimuth;
      const double y = (j == 0 || j == n_azimuth) ? 0.0 : radial[i] * std::sin(phi);
      grid[i][j] = builder.vertex(Vec3(radial[i] * std::cos(phi), y, depth[i]));
    }
  }
  add_grid(builder, grid);
  return builder.finish("cylinder R=" + format(r) + " T=" + format(t), options.half);
}

void BargeOptions::validate() const { require_hull(length, beam, draft, panels); }

Mesh generate_barge(const BargeOptions& options) {
  options.validate();
  const double l = options.length, b = options.beam, t = options.draft;
  // Half body: nz panels down the draft, ny = nz (B/2) / T across the half beam (square panels on
  // the ends), and nx along the length to make up the count: half = nx (nz + ny) + 2 ny nz.
  const std::size_t half_target = options.panels / 2;
  auto layout = [&](std::size_t nz) {
    const std::size_t ny = std::max<std::size_t>(1, std::lround(nz * 0.5 * b / t));
    const double rest = static_cast<double>(half_target) - 2.0 * ny * nz;
    const std::size_t nx = std::max<std::size_t>(1, std::lround(std::max(rest, 1.0) / (nz + ny)));
    return std::tuple{nx, ny, nz};
  };
  const double area = l * t + l * 0.5 * b + b * t;  // half-body area
  const std::size_t ideal = static_cast<std::size_t>(t / std::sqrt(area / half_target)) + 1;
  const std::size_t nz_chosen = detail::choose_resolution(
      options.panels, 1, 3 * ideal + 4,
      [&](std::size_t k) {
        const auto [nx, ny, nz] = layout(k);
        return CountCandidate{2 * (nx * nz + nx * ny + 2 * ny * nz),
                              std::max(aspect_error(l / nx, t / nz), aspect_error(0.5 * b / ny, t / nz))};
      },
      "panels");
  // Plain variables, not a structured binding: the lambdas below capture them, which clang
  // before 16 refuses for bindings (the fuzzing and sanitizer build uses clang 14).
  const auto counts = layout(nz_chosen);
  const std::size_t nx = std::get<0>(counts), ny = std::get<1>(counts), nz = std::get<2>(counts);

  MeshBuilder builder(kMergeRelative * std::max({l, b, t}));
  auto point = [&](std::size_t i, std::size_t j, std::size_t k) {  // grid indices in x, y, z
    return builder.vertex(Vec3(-0.5 * l + l * static_cast<double>(i) / nx,
                               0.5 * b * static_cast<double>(j) / ny,
                               -t + t * static_cast<double>(k) / nz));
  };
  auto face = [&](std::size_t nu, std::size_t nv, auto&& at) {
    std::vector<std::vector<int>> grid(nu + 1, std::vector<int>(nv + 1));
    for (std::size_t u = 0; u <= nu; ++u) {
      for (std::size_t v = 0; v <= nv; ++v) grid[u][v] = at(u, v);
    }
    add_grid(builder, grid);
  };
  // Each face with (u, v) ordered so that u x v points out of the box.
  face(nx, nz, [&](std::size_t u, std::size_t v) { return point(nx - u, ny, v); });  // side y = B/2: (-x) x (+z) = +y
  face(nx, ny, [&](std::size_t u, std::size_t v) { return point(nx - u, v, 0); });   // bottom: (-x) x (+y) = -z
  face(ny, nz, [&](std::size_t u, std::size_t v) { return point(nx, u, v); });       // bow x = L/2: (+y) x (+z) = +x
  face(ny, nz, [&](std::size_t u, std::size_t v) { return point(0, ny - u, v); });   // stern: (-y) x (+z) = -x
  return builder.finish(hull_name("barge", l, b, t), options.half);
}

void WigleyOptions::validate() const { require_hull(length, beam, draft, panels); }

Mesh generate_wigley(const WigleyOptions& options) {
  options.validate();
  const double l = options.length, b = options.beam, t = options.draft;
  // Half body: nx stations x nz waterlines; square panels when L / nx = T / nz (the girth of a
  // Wigley section is close to its draft for slender hulls).
  const std::size_t half_target = options.panels / 2;
  const std::size_t ideal = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::sqrt(half_target * t / l)));
  auto stations_for = [&](std::size_t nz) {
    return std::max<std::size_t>(2, std::lround(static_cast<double>(half_target) / nz));
  };
  const std::size_t nz = detail::choose_resolution(
      options.panels, 1, 3 * ideal + 4,
      [&](std::size_t k) {
        const std::size_t nx = stations_for(k);
        return CountCandidate{2 * nx * k, aspect_error(l / nx, t / k)};
      },
      "panels");
  const std::size_t nx = stations_for(nz);
  const std::vector<double> stations = spacing(nx, kEdgeClustering);
  const std::vector<double> waterlines = spacing(nz, kEdgeClustering);

  MeshBuilder builder(kMergeRelative * l);
  std::vector<std::vector<int>> grid(nx + 1, std::vector<int>(nz + 1));
  for (std::size_t i = 0; i <= nx; ++i) {
    const double xi = 2.0 * stations[i] - 1.0;  // 2x/L from the stern (-1) to the bow (+1)
    for (std::size_t k = 0; k <= nz; ++k) {
      const double zeta = waterlines[k];       // -z/T from the waterline (0) to the keel (1)
      const bool on_centreplane = i == 0 || i == nx || k == nz;
      const double y = on_centreplane ? 0.0 : 0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta);
      grid[i][k] = builder.vertex(Vec3(0.5 * l * xi, y, -t * zeta));
    }
  }
  // Grid order for the outward (+y) normal on the port side: u = down (-z), v = aft (-x),
  // (-z) x (-x) = +y.
  std::vector<std::vector<int>> by_depth(nz + 1, std::vector<int>(nx + 1));
  for (std::size_t i = 0; i <= nx; ++i) {
    for (std::size_t k = 0; k <= nz; ++k) by_depth[k][nx - i] = grid[i][k];
  }
  add_grid(builder, by_depth);
  return builder.finish(hull_name("wigley", l, b, t), options.half);
}

std::string to_string(GeneratorKind kind) {
  switch (kind) {
    case GeneratorKind::Hemisphere: return "hemisphere";
    case GeneratorKind::Cylinder: return "cylinder";
    case GeneratorKind::Barge: return "barge";
    case GeneratorKind::Wigley: return "wigley";
    case GeneratorKind::Tanker: return "tanker";
    case GeneratorKind::EssoOsaka: return "esso-osaka";
  }
  return "unknown";
}

GeneratorKind generator_kind_from_string(const std::string& text) {
  for (GeneratorKind kind : {GeneratorKind::Hemisphere, GeneratorKind::Cylinder,
                             GeneratorKind::Barge, GeneratorKind::Wigley, GeneratorKind::Tanker,
                             GeneratorKind::EssoOsaka}) {
    if (to_string(kind) == text) return kind;
  }
  throw InputError("", 0, "kind",
                   "'" + text + "' is not one of: hemisphere, cylinder, barge, wigley, tanker, esso-osaka");
}

}  // namespace hydrobem::meshes
