// The amplitude spectrum of experiments/spectral.hpp: a harmonic on a bin comes back as its
// amplitude, a constant as its value at DC, and the bins without a negative-frequency twin (DC,
// Nyquist) are not doubled.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "experiments/spectral.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
// A harmonic on a bin is exact up to the FFT's rounding (about N eps of the amplitude).
constexpr double kDftRounding = 1e-12;

Eigen::VectorXd harmonic(Eigen::Index n, double amplitude, Eigen::Index bin, double phase) {
  Eigen::VectorXd x(n);
  for (Eigen::Index j = 0; j < n; ++j)
    x[j] = amplitude * std::sin(2.0 * kPi * static_cast<double>(bin * j) / static_cast<double>(n) + phase);
  return x;
}

TEST(AmplitudeSpectrum, GivesTheAmplitudeOfASineOnAnExactBinAndNothingElsewhere) {
  constexpr Eigen::Index n = 1000, bin = 37;
  const std::vector<double> a = amplitude_spectrum(harmonic(n, 0.8, bin, 0.3));
  ASSERT_EQ(a.size(), static_cast<std::size_t>(n / 2 + 1));
  EXPECT_NEAR(a[bin], 0.8, kDftRounding);
  for (std::size_t k = 0; k < a.size(); ++k)
    if (k != static_cast<std::size_t>(bin)) EXPECT_NEAR(a[k], 0.0, kDftRounding) << "bin " << k;
}

TEST(AmplitudeSpectrum, GivesAConstantItsValueAtDc) {
  const std::vector<double> a = amplitude_spectrum(Eigen::VectorXd::Constant(999, -2.5));
  ASSERT_EQ(a.size(), 500u);
  EXPECT_NEAR(a[0], 2.5, kDftRounding);
  for (std::size_t k = 1; k < a.size(); ++k) EXPECT_NEAR(a[k], 0.0, kDftRounding) << "bin " << k;
}

TEST(AmplitudeSpectrum, DoesNotDoubleTheNyquistBinOfAnEvenLengthButTheLastBinOfAnOddOne) {
  // Even N: a cos(pi n) lies on the Nyquist bin alone; odd N: the last bin (N - 1) / 2 has its twin.
  const std::vector<double> even = amplitude_spectrum(harmonic(64, 0.4, 32, kPi / 2.0));
  EXPECT_NEAR(even.back(), 0.4, kDftRounding);
  const std::vector<double> odd = amplitude_spectrum(harmonic(65, 0.4, 32, 0.1));
  EXPECT_NEAR(odd.back(), 0.4, kDftRounding);
}

}  // namespace
}  // namespace hydrobem::experiments
