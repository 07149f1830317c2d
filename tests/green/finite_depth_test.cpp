// The finite-depth Green function: agreement of the fast and of the accurate evaluation with the
// long-double integral reference over kh from 0.05 to 50, the switches between methods,
// reciprocity, the outgoing far field and the approach to deep water as the depth grows. (The fast
// evaluation on thousands of points: finite_depth_fast_test.cpp; the dispersion relation:
// tests/core/dispersion_test.cpp.)
#include "green/finite_depth.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "green/deep_water.hpp"
#include "tests/green/reference_green.hpp"

namespace hydrobem::green {
namespace {

using std::numbers::pi;

// The accuracy the issue asks of finite depth: 1e-5 of max(|G_wave|, h |∇G_wave|).
constexpr double finite_depth_tolerance = 1e-5;

double terms_error(const FiniteDepthWaveTerms& a, const reference::FiniteDepthTerms& b, double h) {
  const auto c = [](std::complex<long double> z) { return std::complex<double>(z); };
  const double scale = std::max({std::abs(c(b.G)), h * std::abs(c(b.dG_dR)), h * std::abs(c(b.dG_dz))});
  return std::max({std::abs(a.G - c(b.G)), h * std::abs(a.dG_dR - c(b.dG_dR)), h * std::abs(a.dG_dz - c(b.dG_dz))}) /
         scale;
}

TEST(FiniteDepthGreen, MatchesTheIntegralReferenceFromShallowToDeepWater) {
  const double h = 2.0;
  for (const double Kh : {0.05, 0.2, 1.0, 3.0, 10.0, 50.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    for (const double R_over_h : {0.0, 0.05, 0.3, 0.6, 2.0, 5.0})
      for (const auto& [z, zeta] : {std::pair{-0.2, -0.4}, std::pair{-0.5, -1.0}, std::pair{-1.0, -0.9},
                                    std::pair{-0.05, -2.0}, std::pair{-2.0, -2.0}}) {
        const double R = R_over_h * h;
        if (R == 0.0 && z == -2.0) continue;  // the bottom image coincides with the point
        const reference::FiniteDepthTerms ref = reference::finite_depth_wave_reference(R, z, zeta, Kh / h, h);
        EXPECT_LT(terms_error(green.wave_terms(R, z, zeta), ref, h), finite_depth_tolerance)
            << "fast, Kh = " << Kh << ", R = " << R << ", z = " << z << ", ζ = " << zeta;
        EXPECT_LT(terms_error(green.accurate_wave_terms(R, z, zeta), ref, h), finite_depth_tolerance)
            << "accurate, Kh = " << Kh << ", R = " << R << ", z = " << z << ", ζ = " << zeta;
      }
  }
}

TEST(FiniteDepthGreen, SeriesAndNearFieldAgreeWhereTheySwitch) {
  // John's series (R ≥ h/2) and the integral form (R < h/2) are independent: on either side of
  // R = h/2 they agree far below the tolerance, free surface and bottom included.
  constexpr double methods_agree_to = 1e-7;
  const double h = 2.0;
  for (const double Kh : {0.05, 0.3, 1.0, 3.0, 10.0, 25.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    for (const auto& [z, zeta] : {std::pair{0.0, 0.0}, std::pair{-0.3, -1.1}, std::pair{-2.0, -1.9}}) {
      const FiniteDepthWaveTerms a = green.accurate_wave_terms(h / 2 * (1 - 1e-12), z, zeta);
      const FiniteDepthWaveTerms b = green.accurate_wave_terms(h / 2 * (1 + 1e-12), z, zeta);
      const double scale = std::max({std::abs(a.G), h * std::abs(a.dG_dR), h * std::abs(a.dG_dz)});
      EXPECT_LT(std::abs(a.G - b.G) / scale, methods_agree_to) << "Kh = " << Kh << ", z = " << z;
      EXPECT_LT(h * std::abs(a.dG_dR - b.dG_dR) / scale, methods_agree_to) << "Kh = " << Kh << ", z = " << z;
      EXPECT_LT(h * std::abs(a.dG_dz - b.dG_dz) / scale, methods_agree_to) << "Kh = " << Kh << ", z = " << z;
    }
  }
}

TEST(FiniteDepthGreen, TablesAndFastSeriesAgreeWhereTheySwitch) {
  // The fast evaluation switches from the tables to John's series with polynomial Bessel
  // functions (~1e-7) at R = 4h.
  constexpr double fast_methods_agree_to = 1e-6;
  const double h = 2.0;
  for (const double Kh : {0.05, 0.3, 1.0, 3.0, 10.0, 25.0}) {
    const FiniteDepthGreen green(Kh / h, h);
    for (const auto& [z, zeta] : {std::pair{0.0, 0.0}, std::pair{-0.3, -1.1}, std::pair{-2.0, -1.9}}) {
      const FiniteDepthWaveTerms a = green.wave_terms(4 * h * (1 - 1e-12), z, zeta);
      const FiniteDepthWaveTerms b = green.wave_terms(4 * h * (1 + 1e-12), z, zeta);
      const double scale = std::max({std::abs(a.G), h * std::abs(a.dG_dR), h * std::abs(a.dG_dz)});
      EXPECT_LT(std::abs(a.G - b.G) / scale, fast_methods_agree_to) << "Kh = " << Kh << ", z = " << z;
      EXPECT_LT(h * std::abs(a.dG_dR - b.dG_dR) / scale, fast_methods_agree_to) << "Kh = " << Kh << ", z = " << z;
      EXPECT_LT(h * std::abs(a.dG_dz - b.dG_dz) / scale, fast_methods_agree_to) << "Kh = " << Kh << ", z = " << z;
    }
  }
}

TEST(FiniteDepthGreen, IsSymmetricInFieldAndSourcePoint) {
  const double h = 3.0;
  const FiniteDepthGreen green(0.7, h);
  const Eigen::Vector3d a(0.3, -1.2, -0.7), b(1.1, 0.4, -2.5), c(4.0, 1.0, -0.1);
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{a, c}, std::pair{b, c}}) {
    const std::complex<double> pq = green.green(p, q).G, qp = green.green(q, p).G;
    EXPECT_LT(std::abs(pq - qp), 1e-8 * std::abs(pq));
  }
}

TEST(FiniteDepthGreen, FarFieldIsTheOutgoingPropagatingMode) {
  // R ≫ h: G → −2πi C0 cosh k0(z+h) cosh k0(ζ+h) H0^(2)(k0 R) (evanescent modes ~ e^{−πR/h}).
  const double h = 1.0, K = 0.8;
  const FiniteDepthGreen green(K, h);
  const double k0 = green.k0(), z = -0.3, zeta = -0.6, R = 40.0;
  const double C0 = (k0 * k0 - K * K) / ((k0 * k0 - K * K) * h + K);
  const std::complex<double> H0_2(std::cyl_bessel_j(0.0, k0 * R), -std::cyl_neumann(0.0, k0 * R));
  const std::complex<double> expected = std::complex<double>(0.0, -2.0 * pi) * C0 * std::cosh(k0 * (z + h)) *
                                        std::cosh(k0 * (zeta + h)) * H0_2;
  const double rankine = 1.0 / std::hypot(R, z - zeta) + 1.0 / std::hypot(R, z + zeta);
  EXPECT_LT(std::abs(green.accurate_wave_terms(R, z, zeta).G + rankine - expected), 1e-10 * std::abs(expected));
  // The fast evaluation's Bessel functions are Abramowitz & Stegun's polynomials (~1e-7).
  constexpr double polynomial_bessel_tolerance = 3e-7;
  const GreenValue g = green.green(Eigen::Vector3d(R, 0.0, z), Eigen::Vector3d(0.0, 0.0, zeta));
  EXPECT_LT(std::abs(g.G - expected), polynomial_bessel_tolerance * std::abs(expected));
}

TEST(FiniteDepthGreen, TendsToDeepWaterAsTheDepthGrows) {
  // At fixed K and points the difference, the bottom images, falls like h^{-3}: below 1e-5 of
  // G_wave by K h = 60.
  const double K = 1.0, R = 1.0, z = -0.2, zeta = -0.3;
  const WaveTerms deep = deep_water_wave_terms(R, z + zeta, K);
  double previous = std::numeric_limits<double>::infinity();
  for (const double h : {3.0, 10.0, 30.0, 60.0}) {
    const FiniteDepthWaveTerms finite = FiniteDepthGreen(K, h).wave_terms(R, z, zeta);
    const double difference = std::abs(finite.G - deep.G) / std::abs(deep.G);
    EXPECT_LT(difference, previous) << "h = " << h;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-5);
}

}  // namespace
}  // namespace hydrobem::green
