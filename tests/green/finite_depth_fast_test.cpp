// The fast finite-depth Green function (tables + John's series with polynomial Bessel
// functions, green/finite_depth.hpp) against the accurate evaluation on thousands of points
// from K h = 0.05 to 50, against the long-double reference, and its parts: the remainder
// tables against their own quadrature, the source derivative, the polynomial Bessel functions.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/dispersion.hpp"
#include "green/finite_depth.hpp"
#include "green/finite_depth_bessel.hpp"
#include "green/finite_depth_tables.hpp"
#include "tests/green/reference_green.hpp"

namespace hydrobem::green {
namespace {

// The accuracy: 1e-5 of max(|G_wave|, ℓ |∇G_wave|), ℓ = min(h, 1/k0) (the stricter of
// the depth and the wave length scale).
constexpr double fast_tolerance = 1e-5;

struct Point {
  double R, z, zeta;
};

// R from 0 to 8h (a third of them below h/2), z and ζ over the water column, one in six on the
// free surface and one in eight on the bottom; never both at the free-surface or bottom
// singularity.
std::vector<Point> sample_points(double h, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> points;
  while (static_cast<int>(points.size()) < count) {
    const int i = static_cast<int>(points.size());
    Point p{(i % 3 == 0 ? 0.5 : 8.0) * h * unit(rng), -h * unit(rng), -h * unit(rng)};
    if (i % 6 == 0) p.zeta = 0.0;
    if (i % 8 == 0) p.z = -h;
    if (p.R < 1e-3 * h && (p.z + p.zeta > -1e-3 * h || p.z + p.zeta < -2.0 * h + 1e-3 * h)) continue;
    points.push_back(p);
  }
  return points;
}

double relative_error(const FiniteDepthWaveTerms& fast, const FiniteDepthWaveTerms& exact, double length) {
  const double scale = std::max({std::abs(exact.G), length * std::abs(exact.dG_dR), length * std::abs(exact.dG_dz)});
  return std::max({std::abs(fast.G - exact.G), length * std::abs(fast.dG_dR - exact.dG_dR),
                   length * std::abs(fast.dG_dz - exact.dG_dz)}) /
         scale;
}

TEST(FastFiniteDepthGreen, MatchesTheAccurateEvaluationOnThousandsOfPointsFromShallowToDeepWater) {
  const double h = 0.82;
  for (const double Kh : {0.05, 0.2, 1.0, 3.0, 10.0, 50.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    const double length = std::min(h, 1.0 / green.k0());
    for (const Point& p : sample_points(h, 600, 7)) {
      EXPECT_LT(relative_error(green.wave_terms(p.R, p.z, p.zeta), green.accurate_wave_terms(p.R, p.z, p.zeta), length),
                fast_tolerance)
          << "Kh = " << Kh << ", R = " << p.R << ", z = " << p.z << ", ζ = " << p.zeta;
    }
  }
}

TEST(FastFiniteDepthGreen, MatchesTheLongDoubleReferenceBelowTheFreeSurface) {
  // The reference converges for v = z + ζ ≤ −h/4.
  const double h = 3.0;
  for (const double Kh : {0.05, 0.5, 2.0, 7.0, 20.0, 50.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    const double length = std::min(h, 1.0 / green.k0());
    int checked = 0;
    for (const Point& p : sample_points(h, 40, 11)) {
      if (p.z + p.zeta > -0.25 * h) continue;
      const reference::FiniteDepthTerms r = reference::finite_depth_wave_reference(p.R, p.z, p.zeta, Kh / h, h);
      const FiniteDepthWaveTerms exact{std::complex<double>(r.G), std::complex<double>(r.dG_dR),
                                       std::complex<double>(r.dG_dz)};
      EXPECT_LT(relative_error(green.wave_terms(p.R, p.z, p.zeta), exact, length), fast_tolerance)
          << "Kh = " << Kh << ", R = " << p.R << ", z = " << p.z << ", ζ = " << p.zeta;
      ++checked;
    }
    EXPECT_GT(checked, 12);
  }
}

TEST(FastFiniteDepthGreen, SourceDerivativeIsTheFieldDerivativeWithThePointsSwapped) {
  // ∂G/∂ζ(R, z, ζ) = ∂G/∂z(R, ζ, z) by reciprocity; both come from the same tables or series.
  constexpr double reciprocity_tolerance = 1e-12;
  const double h = 0.82;
  for (const double Kh : {0.1, 2.0, 12.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    for (const Point& p : sample_points(h, 200, 3)) {
      const FiniteDepthWaveAndSourceTerms both = green.wave_and_source_terms(p.R, p.z, p.zeta);
      const FiniteDepthWaveTerms swapped = green.wave_terms(p.R, p.zeta, p.z);
      const double scale = std::max(std::abs(both.G), h * std::abs(both.dG_dzeta));
      EXPECT_LT(h * std::abs(both.dG_dzeta - swapped.dG_dz), reciprocity_tolerance * scale)
          << "Kh = " << Kh << ", R = " << p.R << ", z = " << p.z << ", ζ = " << p.zeta;
      EXPECT_LT(std::abs(both.G - swapped.G), reciprocity_tolerance * scale);
    }
  }
}

TEST(FiniteDepthRemainder, TablesReproduceTheirQuadratureBetweenTheNodes) {
  // Chebyshev interpolation of A(R, v) + B(R, |u|) (green/finite_depth_tables.hpp) between its
  // nodes, against the quadrature the nodes came from, relative to the remainder's size.
  constexpr double interpolation_tolerance = 1e-7;
  const double h = 2.0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double Kh : {0.05, 1.0, 5.0, 15.0}) {
    const double K = Kh / h, k0 = core::wave_number_from_deep(K, h);
    const detail::FiniteDepthRemainder remainder(K, h, k0);
    double largest = 0.0, worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double R = 4.0 * h * unit(rng), z = -h * unit(rng), zeta = -h * unit(rng);
      const detail::RemainderParts exact = remainder.by_quadrature(R, z + zeta, std::abs(z - zeta));
      const detail::RemainderTerms table = remainder(R, z, zeta);
      const double sign = z < zeta ? -1.0 : 1.0;
      largest = std::max({largest, std::abs(exact.A[0] + exact.B[0]), h * std::abs(exact.A[1] + exact.B[1]),
                          h * std::abs(exact.A[2] + sign * exact.B[2])});
      worst = std::max({worst, std::abs(table.Q - exact.A[0] - exact.B[0]),
                        h * std::abs(table.dQ_dR - exact.A[1] - exact.B[1]),
                        h * std::abs(table.dQ_dz - exact.A[2] - sign * exact.B[2]),
                        h * std::abs(table.dQ_dzeta - exact.A[2] + sign * exact.B[2])});
    }
    EXPECT_LT(worst, interpolation_tolerance * largest) << "Kh = " << Kh;
  }
}

TEST(FiniteDepthBessel, PolynomialsMeetAbramowitzAndStegunBounds) {
  // J0, J1, Y0, Y1 within 1.5e-7 of the envelope max(|f|, 1/√x) (A&S 9.4.1–9.4.6), e^x K0 and
  // e^x K1 within 2.5e-7 relative (9.8.6, 9.8.8), against the standard library.
  constexpr double jy_tolerance = 1.5e-7, k_tolerance = 2.5e-7;
  for (double x = 0.01; x < 300.0; x *= 1.01) {
    const detail::BesselJY b = detail::bessel_jy(x);
    const auto check = [&](double value, double exact, const char* name) {
      EXPECT_LT(std::abs(value - exact), jy_tolerance * std::max(std::abs(exact), 1.0 / std::sqrt(x)))
          << name << "(" << x << ")";
    };
    check(b.J0, std::cyl_bessel_j(0.0, x), "J0");
    check(b.J1, std::cyl_bessel_j(1.0, x), "J1");
    check(b.Y0, std::cyl_neumann(0.0, x), "Y0");
    check(b.Y1, std::cyl_neumann(1.0, x), "Y1");
    if (x < 2.0 || x > 600.0) continue;
    const detail::BesselK k = detail::scaled_bessel_k(x);
    EXPECT_NEAR(k.K0 * std::exp(-x) / std::cyl_bessel_k(0.0, x), 1.0, k_tolerance) << "K0(" << x << ")";
    EXPECT_NEAR(k.K1 * std::exp(-x) / std::cyl_bessel_k(1.0, x), 1.0, k_tolerance) << "K1(" << x << ")";
  }
}

}  // namespace
}  // namespace hydrobem::green
