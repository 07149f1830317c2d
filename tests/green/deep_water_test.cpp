// The fast infinite-depth Green function against the long-double reference, its far field,
// the radiated energy, reciprocity, the gradient and the limits K → 0 and K → ∞.
#include "green/deep_water.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/green/reference_green.hpp"

namespace hydrobem::green {
namespace {

using std::numbers::pi;

// The accuracy the issue asks of the fast function: 6 significant digits of G_wave and of its
// gradient, relative to max(|G_wave|, |∇G_wave|/K) (= K max(|F|, |∇F|)) where a value is near 0.
constexpr double six_digits = 1e-6;

double kernel_error(const DeepWaterKernel& fast, const reference::Kernel& ref) {
  const auto c = [](std::complex<long double> z) { return std::complex<double>(z); };
  const double scale = std::max({std::abs(c(ref.F)), std::abs(c(ref.dF_dX)), std::abs(c(ref.dF_dY))});
  return std::max({std::abs(fast.F - c(ref.F)), std::abs(fast.dF_dX - c(ref.dF_dX)),
                   std::abs(fast.dF_dY - c(ref.dF_dY))}) / scale;
}

// Log-uniform points over X, Y ∈ [1e-4, 1e3], with every 8th on the free surface (Y = 0) and
// every 9th on the vertical axis (X = 0).
std::vector<std::pair<double, double>> domain_sample(int count) {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> exponent(-4.0, 3.0);
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < count; ++i) {
    double X = std::pow(10.0, exponent(random)), Y = std::pow(10.0, exponent(random));
    if (i % 8 == 0) Y = 0.0;
    if (i % 9 == 0) X = 0.0;
    if (X == 0.0 && Y == 0.0) X = 1e-4;
    points.emplace_back(X, Y);
  }
  return points;
}

TEST(DeepWaterGreen, MatchesTheReferenceToSixDigitsOverTheWholeDomain) {
  double worst = 0.0, worst_X = 0.0, worst_Y = 0.0;
  for (const auto& [X, Y] : domain_sample(3000)) {
    const double error = kernel_error(deep_water_kernel(X, Y), reference::deep_water_kernel_reference(X, Y));
    if (error > worst) {
      worst = error;
      worst_X = X;
      worst_Y = Y;
    }
  }
  EXPECT_LT(worst, six_digits) << "worst at X = " << worst_X << ", Y = " << worst_Y;
  std::ostringstream worst_text;
  worst_text << std::scientific << worst;
  RecordProperty("worst_relative_error", worst_text.str());
}

TEST(DeepWaterGreen, MatchesTheReferenceAcrossEveryRegionBoundary) {
  // Both sides of X, Y = 2 (near field / squares), of the square edges and of 24 (tables / far).
  for (const double edge : {2.0, 4.0, 24.0})
    for (const double other : {0.0, 0.7, 1.9, 3.0, 23.0, 30.0})
      for (const double side : {1.0 - 1e-12, 1.0 + 1e-12}) {
        for (const auto& [X, Y] : {std::pair{edge * side, other}, std::pair{other, edge * side}}) {
          const double error = kernel_error(deep_water_kernel(X, Y), reference::deep_water_kernel_reference(X, Y));
          EXPECT_LT(error, six_digits) << "X = " << X << ", Y = " << Y;
        }
      }
}

TEST(DeepWaterGreen, MatchesTheReferenceAcrossTheFarFieldPieces) {
  // The far field's pieces: ρ = 24/t at t = k/6 (the non-oscillatory table), μ = 1/3 and 2/3,
  // and X = 128 (Bessel table / Hankel's expansion); both sides of each, at several angles.
  for (const double rho : {24.0, 144.0 / 5, 36.0, 48.0, 72.0, 144.0})
    for (const double mu : {0.0, 0.2, 1.0 / 3.0, 0.5, 2.0 / 3.0, 0.9, 1.0})
      for (const double side : {1.0 - 1e-12, 1.0 + 1e-12}) {
        const double r = rho * side, Y = r * mu, X = r * std::sqrt(1.0 - mu * mu);
        if (X < 24.0 && Y < 24.0) continue;  // inside the middle squares
        const double error = kernel_error(deep_water_kernel(X, Y), reference::deep_water_kernel_reference(X, Y));
        EXPECT_LT(error, six_digits) << "X = " << X << ", Y = " << Y;
      }
  for (const double Y : {0.0, 0.3, 3.0, 30.0})
    for (const double X : {128.0 * (1.0 - 1e-12), 128.0 * (1.0 + 1e-12)}) {
      const double error = kernel_error(deep_water_kernel(X, Y), reference::deep_water_kernel_reference(X, Y));
      EXPECT_LT(error, six_digits) << "X = " << X << ", Y = " << Y;
    }
}

TEST(DeepWaterGreen, WaveTermsScaleTheKernelByTheWaveNumber) {
  // G_wave = K F(KR, −Kv), dG/dR = K² F_X, dG/dv = −K² F_Y.
  const double K = 2.5, R = 1.3, v = -0.4;
  const WaveTerms t = deep_water_wave_terms(R, v, K);
  const reference::Kernel ref = reference::deep_water_kernel_reference(K * R, -K * v);
  const double scale = K * std::abs(std::complex<double>(ref.F));
  EXPECT_LT(std::abs(t.G - K * std::complex<double>(ref.F)) / scale, six_digits);
  EXPECT_LT(std::abs(t.dG_dR - K * K * std::complex<double>(ref.dF_dX)) / (K * scale), six_digits);
  EXPECT_LT(std::abs(t.dG_dv + K * K * std::complex<double>(ref.dF_dY)) / (K * scale), six_digits);
}

TEST(DeepWaterGreen, ValueAloneHasTheBitsOfTheFullEvaluation) {
  // deep_water_kernel_value / deep_water_wave_green skip the derivative series but must return
  // F and G_wave exactly as the full evaluation does, in every region: near (X, Y < 2), middle
  // (< 24), far with the tabulated Bessel functions (24 <= X < 128) and with Hankel's expansion
  // (X >= 128), and far with Y >= 24 and X < 24; both points on the surface (Y = 0) included.
  for (const double X : {0.0, 1e-3, 0.7, 1.99, 2.0, 5.3, 23.9, 24.0, 60.5, 127.9, 128.0, 400.0}) {
    for (const double Y : {0.0, 1e-4, 0.3, 1.99, 2.0, 11.0, 23.99, 24.0, 70.0}) {
      if (X == 0.0 && Y == 0.0) continue;  // the singular point
      const DeepWaterKernel full = deep_water_kernel(X, Y);
      const std::complex<double> value = deep_water_kernel_value(X, Y);
      EXPECT_EQ(value.real(), full.F.real()) << "X = " << X << ", Y = " << Y;
      EXPECT_EQ(value.imag(), full.F.imag()) << "X = " << X << ", Y = " << Y;
      const double K = 1.7, R = X / K, v = -Y / K;
      EXPECT_EQ(deep_water_wave_green(R, v, K), deep_water_wave_terms(R, v, K).G)
          << "X = " << X << ", Y = " << Y;
    }
  }
}

TEST(DeepWaterGreen, FarFieldMatchesTheOutgoingHankelAsymptote) {
  // e^{iωt}: outgoing is H0^(2): F → −2πi e^{−Y} H0^(2)(X) − 2/ρ + O(1/ρ²) (Newman 1985 far field).
  // H0^(1) (incoming) would flip the sign of the real oscillation, by 2π e^{−Y}|Y0| ≫ 3/ρ².
  for (const double Y : {0.0, 0.5, 2.0})
    for (const double X : {60.0, 150.0, 400.0, 1000.0}) {
      const DeepWaterKernel k = deep_water_kernel(X, Y);
      const double rho = std::hypot(X, Y);
      const std::complex<double> H0_2(std::cyl_bessel_j(0.0, X), -std::cyl_neumann(0.0, X));
      const std::complex<double> outgoing = std::complex<double>(0.0, -2.0 * pi) * std::exp(-Y) * H0_2;
      EXPECT_LT(std::abs(k.F + 2.0 / rho - outgoing), 3.0 / (rho * rho)) << "X = " << X << ", Y = " << Y;
    }
}

TEST(DeepWaterGreen, RadiatedEnergyFluxIsPositiveAndEqualsItsFarFieldValue) {
  // A source at depth d: time-averaged flux through the cylinder R = 100/K is proportional to
  // 2πR ∫ Im{G conj(∂G/∂R)} dz (p = −ρ ∂Φ/∂t, Re{·e^{iωt}}), whose far-field value is
  // 8π² K e^{−2Kd} > 0 for outgoing waves (−8π² K e^{−2Kd} for incoming). 1/(KR) corrections: 1%.
  constexpr double flux_tolerance = 0.01;
  const double K = 1.0, d = 0.5, R = 100.0;
  const Eigen::Vector3d source(0.0, 0.0, -d);
  double flux = 0.0;
  const double dz = 0.01;
  for (double z = -0.5 * dz; z > -30.0; z -= dz) {  // midpoint rule, e^{2Kz} < e^{−60} below
    const GreenValue g = deep_water_green(Eigen::Vector3d(R, 0.0, z), source, K);
    flux += std::imag(g.G * std::conj(g.gradient.x())) * dz;
  }
  flux *= 2.0 * pi * R;
  const double far_field = 8.0 * pi * pi * K * std::exp(-2.0 * K * d);
  EXPECT_GT(flux, 0.0);
  EXPECT_NEAR(flux / far_field, 1.0, flux_tolerance);
}

TEST(DeepWaterGreen, IsSymmetricInFieldAndSourcePoint) {
  const Eigen::Vector3d a(0.3, -1.2, -0.7), b(2.1, 0.4, -0.1);
  for (const double K : {0.1, 1.0, 10.0}) {
    const GreenValue ab = deep_water_green(a, b, K), ba = deep_water_green(b, a, K);
    EXPECT_LT(std::abs(ab.G - ba.G), 1e-14 * std::abs(ab.G)) << "K = " << K;
  }
}

TEST(DeepWaterGreen, GradientIsTheDerivativeOfTheValue) {
  // Central differences, step 1e-5 m: truncation ~1e-10 relative, round-off ~1e-11/1e-5.
  constexpr double difference_tolerance = 1e-6;
  const Eigen::Vector3d xi(0.2, -0.3, -0.4);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1.1, 0.7, -0.3), Eigen::Vector3d(0.25, -0.2, -1e-3),
                                   Eigen::Vector3d(7.0, -3.0, -2.0)}) {
    const GreenValue g = deep_water_green(x, xi, 1.7);
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      step[i] = 1e-5;
      const std::complex<double> derivative =
          (deep_water_green(x + step, xi, 1.7).G - deep_water_green(x - step, xi, 1.7).G) / 2e-5;
      EXPECT_LT(std::abs(derivative - g.gradient[i]), difference_tolerance * g.gradient.norm())
          << "component " << i << " at " << x.transpose();
    }
  }
}

TEST(DeepWaterGreen, TendsToTheRigidLidSourceAsFrequencyVanishes) {
  // K → 0: G_wave = K F = O(K ln K): at K = 1e-9, within 1e-7 of 1/r + 1/r'.
  const Eigen::Vector3d x(1.0, 2.0, -0.5), xi(-0.5, 0.3, -1.2);
  const GreenValue g = deep_water_green(x, xi, 1e-9), limit = zero_frequency_green(x, xi);
  EXPECT_LT(std::abs(g.G - limit.G), 1e-7 * std::abs(limit.G));
  EXPECT_LT((g.gradient - limit.gradient).norm(), 1e-7 * limit.gradient.norm());
}

TEST(DeepWaterGreen, TendsToTheAntisymmetricImageAsFrequencyGrows) {
  // K → ∞: G_wave → −2/r' + O(1/(K r'²)): at K = 1e6 and r' ~ 2 m, within 1e-5 of 1/r − 1/r'.
  const Eigen::Vector3d x(1.0, 2.0, -0.5), xi(-0.5, 0.3, -1.2);
  const GreenValue g = deep_water_green(x, xi, 1e6), limit = infinite_frequency_green(x, xi);
  EXPECT_LT(std::abs(g.G - limit.G), 1e-5 * std::abs(limit.G));
  EXPECT_LT((g.gradient - limit.gradient).norm(), 1e-5 * limit.gradient.norm());
}

TEST(DeepWaterGreen, BesselFunctionsMatchTheStandardLibrary) {
  // The Chebyshev series below 128 reach ~1e-12; Hankel's expansion (8 terms) ~1e-16 at 128.
  constexpr double bessel_tolerance = 1e-10;
  for (double x = 0.0; x < 200.0; x += 0.173) {
    const auto [J0, J1] = bessel_j0_j1(x);
    EXPECT_NEAR(J0, std::cyl_bessel_j(0.0, x), bessel_tolerance) << "x = " << x;
    EXPECT_NEAR(J1, std::cyl_bessel_j(1.0, x), bessel_tolerance) << "x = " << x;
  }
}

TEST(DeepWaterGreen, RealPartIsLogarithmicallyInfiniteWithBothPointsOnTheSurface) {
  const DeepWaterKernel k = deep_water_kernel(0.0, 0.0);
  EXPECT_TRUE(std::isinf(k.F.real()) && k.F.real() < 0.0);
  EXPECT_DOUBLE_EQ(k.F.imag(), -2.0 * pi);
}

}  // namespace
}  // namespace hydrobem::green
