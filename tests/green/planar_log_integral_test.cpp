// The exact planar log integral (green/planar_log_integral.hpp) against a high-order Duffy rule
// (green/panel_quadrature.hpp, integrate_singular: 12 points, 16 graded levels, whose error on
// r log r integrands is below 1e-13 here), which shares nothing with the closed form but the
// panel's frame; and one value in closed form. The distance integral likewise.
#include "green/planar_log_integral.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "green/panel_quadrature.hpp"

namespace hydrobem::green {
namespace {

double log_by_quadrature(const FlatPanel& panel, const Vec3& point) {
  return integrate_singular(panel, point, 12, 16,
                            [&](const Vec3& xi) { return std::log((xi - point).norm()); });
}

TEST(PlanarLogIntegral, MatchesAGradedDuffyRuleOnLidLikePanels) {
  // A lid square, a triangle, a thin quadrilateral cut by a waterline, a tilted quadrilateral.
  const std::array<std::array<Vec3, 4>, 4> panels = {{
      {Vec3(0, 0, 0), Vec3(0.24, 0, 0), Vec3(0.24, 0.24, 0), Vec3(0, 0.24, 0)},
      {Vec3(0, 0, 0), Vec3(0.24, 0, 0), Vec3(0.05, 0.17, 0), Vec3(0.05, 0.17, 0)},
      {Vec3(1, 2, 0), Vec3(1.24, 2, 0), Vec3(1.24, 2.03, 0), Vec3(1, 2.01, 0)},
      {Vec3(0, 0, -1), Vec3(2, 0, -1.5), Vec3(2.2, 1.4, -1.2), Vec3(-0.1, 1.1, -0.8)},
  }};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const FlatPanel panel = make_flat_panel(panels[k]);
    // The centroid, and an interior point off it (3/4 of the way from a vertex to the centroid).
    const Vec3 vertex = panel.origin + panel.vertex[0].x() * panel.e1 + panel.vertex[0].y() * panel.e2;
    const Vec3 off_centre = vertex + 0.75 * (panel.centroid - vertex);
    for (const Vec3& point : {panel.centroid, off_centre}) {
      const double expected = log_by_quadrature(panel, point);
      EXPECT_NEAR(planar_log_integral(panel, point), expected, 1e-12 * std::abs(expected))
          << "panel " << k;
    }
  }
}

TEST(PlanarDistanceIntegral, MatchesAGradedDuffyRuleInsideAndOutsideThePanel) {
  const std::array<std::array<Vec3, 4>, 3> panels = {{
      {Vec3(0, 0, 0), Vec3(0.24, 0, 0), Vec3(0.24, 0.24, 0), Vec3(0, 0.24, 0)},
      {Vec3(0, 0, 0), Vec3(0.24, 0, 0), Vec3(0.05, 0.17, 0), Vec3(0.05, 0.17, 0)},
      {Vec3(1, 2, 0), Vec3(1.24, 2, 0), Vec3(1.24, 2.03, 0), Vec3(1, 2.01, 0)},
  }};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const FlatPanel panel = make_flat_panel(panels[k]);
    // The centroid, and points beside the panel (its neighbours' centroids on a lid).
    const Vec3 side = panel.origin + panel.vertex[1].x() * panel.e1 + panel.vertex[1].y() * panel.e2;
    for (const Vec3& point : {panel.centroid, Vec3(panel.centroid + 1.0 * (side - panel.centroid)),
                              Vec3(panel.centroid + 1.6 * (side - panel.centroid))}) {
      // The polar rule about the point: |xi - p| is smooth along its rays, so it converges on
      // either side of the polygon (its signed triangles).
      const double expected = integrate_singular(
          panel, point, 12, 16, [&](const Vec3& xi) { return (xi - point).norm(); });
      EXPECT_NEAR(planar_distance_integral(panel, point), expected, 1e-13 * std::abs(expected))
          << "panel " << k;
    }
  }
  // About a corner of the unit square: int_0^1 int_0^1 sqrt(x^2 + y^2) dx dy = (sqrt 2 + asinh 1) / 3.
  const FlatPanel square = make_flat_panel({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  EXPECT_NEAR(planar_distance_integral(square, Vec3::Zero()),
              (std::sqrt(2.0) + std::asinh(1.0)) / 3.0, 1e-15);
}

TEST(PlanarLogIntegral, UnitSquareAboutItsCornerHasItsClosedForm) {
  // ∫_0^1 ∫_0^1 ln √(x² + y²) dx dy = (ln 2 − 3)/2 + π/4 (the header's antiderivative on the two
  // far sides, h = 1, t from 0 to 1: 2 × [(1/2)(ln √2 − 3/2) + π/8]).
  const FlatPanel square = make_flat_panel({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  EXPECT_NEAR(planar_log_integral(square, Vec3::Zero()),
              0.5 * (std::log(2.0) - 3.0) + std::numbers::pi / 4.0, 1e-15);
}

}  // namespace
}  // namespace hydrobem::green
