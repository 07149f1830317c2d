// The highest frequency a mesh resolves (panel/mesh_resolution.hpp): a wavelength of 6 median
// panels, from the dispersion relation of the depth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/dispersion.hpp"
#include "meshes/generators.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/mesh_resolution.hpp"

namespace hydrobem::panel {
namespace {

constexpr double kRelative = 1e-12;

TEST(MeshResolution, ShortestResolvedWaveSpansSixMedianPanelsInDeepAndShallowWater) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 400;
  SolverOptions options;
  options.g = 9.81;
  const BoundarySurface surface = build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
  std::vector<double> size = surface.body.size;
  std::nth_element(size.begin(), size.begin() + static_cast<std::ptrdiff_t>(size.size() / 2), size.end());
  const double median = size[size.size() / 2];
  for (double depth : {std::numeric_limits<double>::infinity(), 0.3}) {
    options.depth = depth;
    const double omega = highest_resolved_omega(surface, options);
    const double k0 = core::wave_number(omega, depth, options.g);
    EXPECT_NEAR(2 * std::numbers::pi / k0, 6.0 * median, kRelative * median) << "depth " << depth;
  }
  // Finer meshes resolve higher frequencies: half the panel size, sqrt(2) times the frequency.
  options.depth = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(highest_resolved_omega(surface, options, 12.0),
              highest_resolved_omega(surface, options) / std::sqrt(2.0), kRelative * 10.0);
}

// Issue 17: the seed's hull at 52,000 even panels (meshes/tanker_hull.hpp,
// cases/esso-osaka/wake-headings-5hz.toml) resolves the seed's 5 Hz in the tank's 0.82 m of
// water; 50,000 of the default grid's do not (4.94 Hz: its stations amidships are longer than
// the mean, being clustered toward the stems).
TEST(MeshResolution, TheSeedHullAt52000EvenPanelsResolvesFiveHertzInTheTank) {
  SolverOptions options;
  options.g = 9.81;
  options.depth = 0.82;
  options.remove_irregular_frequencies = false;
  const double five_hz = 2.0 * std::numbers::pi * 5.0;
  const BoundarySurface even = build_boundary_surface(meshes::esso_osaka(52000, true, true).mesh, options);
  EXPECT_GT(highest_resolved_omega(even, options), five_hz);
  EXPECT_LT(highest_resolved_omega(even, options), 1.02 * five_hz);  // and not by much
  const BoundarySurface clustered = build_boundary_surface(meshes::esso_osaka(50000, true).mesh, options);
  EXPECT_LT(highest_resolved_omega(clustered, options), 0.995 * five_hz);
}

}  // namespace
}  // namespace hydrobem::panel
