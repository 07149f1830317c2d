// The wave band of experiments/wave_band.hpp: a gauge record of waves in a band plus white noise
// gives the band's edges within the smoothing window, and the noise density of the white noise.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "experiments/spectral.hpp"
#include "experiments/wave_band.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

// n samples at `step`: components of equal amplitude between w_lo and w_hi (random phases), plus
// white Gaussian noise of standard deviation `sigma`.
Eigen::VectorXd waves_and_noise(Eigen::Index n, double step, double w_lo, double w_hi, double amplitude, double sigma, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < 60; ++c) {
    const double w = w_lo + (w_hi - w_lo) * (c + unit(random)) / 60.0, phase = 2.0 * kPi * unit(random);
    for (Eigen::Index k = 0; k < n; ++k) x[k] += amplitude * std::cos(w * step * static_cast<double>(k) + phase);
  }
  for (Eigen::Index k = 0; k < n; ++k) x[k] += sigma * normal(random);
  return x;
}

TEST(WaveBand, FindsTheBandOfTheWavesAboveTheWhiteNoiseAndItsDensity) {
  const Eigen::Index n = 4800;  // 1200 s at 4 Hz
  const double step = 0.25, sigma = 0.02;
  const Eigen::VectorXd x = waves_and_noise(n, step, 0.5, 1.2, 0.02, sigma, 3);
  const Eigen::Index length = padded_length(n);
  const ComplexVector bins = real_fft(x, length);
  const WaveBand band = wave_band(bins, static_cast<double>(length) / static_cast<double>(n));
  const double lo = bin_frequency(static_cast<Eigen::Index>(band.first), length, step);
  const double hi = bin_frequency(static_cast<Eigen::Index>(band.last), length, step);
  // The band holds the waves' 0.5-1.2 rad/s (their density 500 times the noise's), widened by at
  // most the smoothing window (bins / 50 of the Nyquist frequency 4 pi rad/s, 0.25 rad/s) and the
  // leakage of the record's ends.
  const double window = static_cast<double>(bins.size()) / 50.0 * (2.0 * kPi / (static_cast<double>(length) * step));
  EXPECT_LT(lo, 0.5);
  EXPECT_GT(lo, 0.5 - 2.0 * window);
  EXPECT_GT(hi, 1.2);
  EXPECT_LT(hi, 1.2 + 2.0 * window);
  // E|Y_k|^2 = n sigma^2 for white noise: the bias-corrected decile within 15 % of it.
  EXPECT_NEAR(band.noise_density / (static_cast<double>(n) * sigma * sigma), 1.0, 0.15);
}

TEST(WaveBand, NoiseFreeWavesKeepTheirBandAndPureNoiseHasNone) {
  const Eigen::Index n = 2400;
  const double step = 0.5;
  const ComplexVector clean = real_fft(waves_and_noise(n, step, 0.4, 0.9, 0.1, 0.0, 5), padded_length(n));
  const WaveBand band = wave_band(clean, static_cast<double>(padded_length(n)) / static_cast<double>(n));
  ASSERT_LE(band.first, band.last);
  EXPECT_LT(bin_frequency(static_cast<Eigen::Index>(band.first), padded_length(n), step), 0.4);
  EXPECT_GT(bin_frequency(static_cast<Eigen::Index>(band.last), padded_length(n), step), 0.9);
  // White noise alone: no smoothed bin stands 10 times above the lower decile.
  std::mt19937_64 random(9);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd noise(n);
  for (Eigen::Index k = 0; k < n; ++k) noise[k] = normal(random);
  const WaveBand none = wave_band(real_fft(noise, padded_length(n)), static_cast<double>(padded_length(n)) / static_cast<double>(n));
  EXPECT_GT(none.first, none.last);
}

}  // namespace
}  // namespace hydrobem::experiments
