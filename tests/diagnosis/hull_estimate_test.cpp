// The main dimensions of diagnosis/hull_estimate.hpp from hydrostatics computed here by direct
// integration of a hull of wake/hull_form.hpp's family (its waterline at z = 0), not from the
// closed forms the estimate inverts.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "diagnosis/hull_estimate.hpp"
#include "wake/hull_form.hpp"

namespace hydrobem::diagnosis {
namespace {

struct Hydrostatics {
  double volume = 0.0, area = 0.0, inertia = 0.0;
};

// V = int S(x) dx, A_wp = int 2 Y(x, 0) dx, I_L = int x^2 2 Y(x, 0) dx by the midpoint rule.
Hydrostatics integrate(const wake::HullForm& hull) {
  Hydrostatics h;
  const int n = 20000;
  const double dx = hull.length / n;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * hull.length + (i + 0.5) * dx;
    const double breadth = 2.0 * hull.half_breadth(x, 0.0);
    h.volume += hull.section_area(x) * dx;
    h.area += breadth * dx;
    h.inertia += x * x * breadth * dx;
  }
  return h;
}

TEST(HullEstimate, RecoversTheDimensionsOfAFamilyHullWithTheAssumedBeamToDraftRatio) {
  const double rho = 1025.0, g = 9.80665;
  for (const double cb : {0.6, 0.8}) {
    const wake::HullForm hull = wake::hull_from_block_coefficient(240.0, 42.0, 42.0 / kAssumedBeamToDraft, cb);
    const Hydrostatics h = integrate(hull);
    std::string why_not;
    const auto d = main_dimensions_from_hydrostatics(rho * h.volume, rho, g, rho * g * h.area, rho * g * h.inertia, why_not);
    ASSERT_TRUE(d.has_value()) << why_not;
    // 1 % on each: the integration's and the exponent grid's resolution.
    EXPECT_NEAR(d->length / 240.0, 1.0, 0.01) << "Cb " << cb;
    EXPECT_NEAR(d->beam / 42.0, 1.0, 0.01) << "Cb " << cb;
    EXPECT_NEAR(d->draft / (42.0 / kAssumedBeamToDraft), 1.0, 0.01) << "Cb " << cb;
    EXPECT_NEAR(d->block_coefficient, cb, 0.01);
  }
}

TEST(HullEstimate, RefusesTablesWithoutAWaterplane) {
  std::string why_not;
  EXPECT_FALSE(main_dimensions_from_hydrostatics(1e8, 1025.0, 9.81, 0.0, 1e12, why_not).has_value());
  EXPECT_NE(why_not.find("C33 and C55"), std::string::npos) << why_not;
}

}  // namespace
}  // namespace hydrobem::diagnosis
