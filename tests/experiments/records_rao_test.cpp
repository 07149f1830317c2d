// RAOs from records of a known linear system: a damped oscillator H(w) = 1 / (1 - (w/w_n)^2 +
// 2 i zeta w/w_n) driven by irregular waves seen at a gauge off the ship, with sensor noise.
// Both estimators must recover H with the gauge-to-ship phase accounted for, and H1 must beat
// the seed's 10-peak DFT ratio.
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "experiments/records_rao.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
const double kDeep = std::numeric_limits<double>::infinity();

std::complex<double> oscillator(double w) {
  const double wn = 0.8, zeta = 0.15, r = w / wn;
  return 1.0 / std::complex<double>(1.0 - r * r, 2.0 * zeta * r);
}

// One repeat: 200 components of a Pierson-Moskowitz-like spectrum peaked at 0.6 rad/s between
// 0.3 and 1.5 rad/s (random phases; random frequencies, or on the DFT bins when `on_bins`),
// 1200 s at 4 Hz as the tanker records; the gauge at (20, -80) m, the waves heading 140 deg.
// Noise: `motion_noise` and 1 % of the respective RMS on motion and gauge (none when on_bins).
RaoRecord repeat(std::mt19937& random, double motion_noise, bool on_bins = false) {
  RaoRecord r;
  r.heading_deg = 140.0;
  r.gauge.step = 0.25;
  r.gauge.x = 20.0, r.gauge.y = -80.0;
  const Eigen::Index n = 4800;
  r.gauge.elevation = Eigen::VectorXd::Zero(n);
  r.motion = Eigen::VectorXd::Zero(n);
  const double beta = r.heading_deg * kPi / 180.0, d = r.gauge.x * std::cos(beta) + r.gauge.y * std::sin(beta);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double wp = 0.6;
  const double bin = 2.0 * kPi / (static_cast<double>(n) * r.gauge.step);
  for (int c = 0; c < 200; ++c) {
    double w = 0.3 + 1.2 * unit(random);
    if (on_bins) w = bin * std::round(w / bin);
    const double phase = 2.0 * kPi * unit(random);
    const double a = 0.1 * std::sqrt(std::pow(wp / w, 5) * std::exp(-1.25 * std::pow(wp / w, 4)));
    const double k = core::wave_number(w, kDeep, kG);
    // eta_g = Re{a e^{i(wt + phase - k d)}} (the origin's wave arrives k d later) and
    // x = Re{H a e^{i(wt + phase)}}, advanced sample by sample by the rotation e^{i w dt}.
    std::complex<double> eta = std::polar(a, phase - k * d), x = oscillator(w) * std::polar(a, phase);
    const std::complex<double> turn = std::polar(1.0, w * r.gauge.step);
    for (Eigen::Index t = 0; t < n; ++t) {
      r.gauge.elevation[t] += eta.real();
      r.motion[t] += x.real();
      eta *= turn, x *= turn;
    }
  }
  std::normal_distribution<double> normal(0.0, 1.0);
  const double eta_rms = std::sqrt(r.gauge.elevation.squaredNorm() / static_cast<double>(n));
  const double x_rms = std::sqrt(r.motion.squaredNorm() / static_cast<double>(n));
  const double gauge_noise = on_bins ? 0.0 : 0.01;
  for (Eigen::Index t = 0; t < n; ++t) {
    r.gauge.elevation[t] += gauge_noise * eta_rms * normal(random);
    r.motion[t] += motion_noise * x_rms * normal(random);
  }
  return r;
}

double relative_error(std::complex<double> estimate, double w) { return std::abs(estimate - oscillator(w)) / std::abs(oscillator(w)); }

TEST(RecordsRao, CrossSpectralH1RecoversAKnownRaoWithTheGaugePhase) {
  std::mt19937 random(2);
  std::vector<RaoRecord> repeats;
  for (int i = 0; i < 3; ++i) repeats.push_back(repeat(random, 0.1));
  WelchOptions options;
  options.omega_min = 0.4, options.omega_max = 1.0;
  const CrossSpectralRao h = cross_spectral_rao(repeats, kG, kDeep, options);
  ASSERT_GT(h.omega.size(), 10u);
  EXPECT_EQ(h.segments, 3 * 8);
  // Tolerance: 2 % of the complex RAO where the waves carry energy (coherence > 0.9). The random
  // error at 10 % motion noise and 24 pooled segments is eps ~ 0.1 / sqrt(2 * 23) ~ 1.5 %, and the
  // Hann window's resolution bias at zeta = 0.1 stays below 1 %.
  int checked = 0, inside = 0;
  for (std::size_t k = 0; k < h.omega.size(); ++k) {
    if (h.coherence[k] < 0.9) continue;
    ++checked;
    EXPECT_LT(relative_error(h.h1[k], h.omega[k]), 0.02 + 3.0 * h.gain_error[k]) << "w = " << h.omega[k];
    const double gain = std::abs(oscillator(h.omega[k]));
    inside += gain >= h.gain_lower[k] - 0.01 * gain && gain <= h.gain_upper[k] + 0.01 * gain;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GE(inside, static_cast<int>(0.85 * checked));  // 95 % intervals, with the resolution bias allowed
}

TEST(RecordsRao, TenPeakEstimatorIsExactForComponentsOnTheBinsWithoutNoise) {
  // A periodic record (every component on a DFT bin) and no noise: the DFT ratio is exact, so
  // this checks the estimator, its gauge-to-ship phase and the amplitude to round-off.
  std::mt19937 random(4);
  const RaoRecord r = repeat(random, 0.0, true);
  const std::vector<PeakRao> peaks = peak_rao(r, kG, kDeep);
  ASSERT_EQ(peaks.size(), 10u);
  for (const PeakRao& p : peaks) {
    EXPECT_LT(relative_error(p.rao, p.omega), 1e-8) << "w = " << p.omega;
    EXPECT_GT(p.wave_amplitude, 0.0);
  }
}

TEST(RecordsRao, TenPeakEstimatorSuffersLeakageOffTheBins) {
  // Components off the bins: each bin's ratio mixes its neighbours (leakage of the unwindowed
  // DFT), an error no averaging removes. Measured here so the limitation is on record: RMS over
  // the peaks of 5 noise-free repeats between 2 % and 30 %.
  std::mt19937 random(4);
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < 5; ++i)
    for (const PeakRao& p : peak_rao(repeat(random, 0.0), kG, kDeep)) sum += std::pow(relative_error(p.rao, p.omega), 2), ++count;
  const double rms = std::sqrt(sum / count);
  RecordProperty("ten_peak_leakage_rms", std::to_string(rms));
  EXPECT_GT(rms, 0.02);
  EXPECT_LT(rms, 0.30);
}

TEST(RecordsRao, H1BeatsTheTenPeakEstimatorOnNoisyDataOverTwentySeeds) {
  // 20 seeds x 3 repeats with 20 % motion noise. Both estimates are scored at the 10-peak
  // estimator's own frequencies (H1 interpolated there): RMS relative complex error.
  double peak_sum = 0.0, h1_sum = 0.0;
  int count = 0;
  for (unsigned seed = 100; seed < 120; ++seed) {
    std::mt19937 random(seed);
    std::vector<RaoRecord> repeats;
    for (int i = 0; i < 3; ++i) repeats.push_back(repeat(random, 0.2));
    const CrossSpectralRao h = cross_spectral_rao(repeats, kG, kDeep);
    for (const RaoRecord& r : repeats)
      for (const PeakRao& p : peak_rao(r, kG, kDeep)) {
        peak_sum += std::pow(relative_error(p.rao, p.omega), 2);
        h1_sum += std::pow(relative_error(interpolate_rao(h, p.omega), p.omega), 2);
        ++count;
      }
  }
  const double peak_rms = std::sqrt(peak_sum / count), h1_rms = std::sqrt(h1_sum / count);
  RecordProperty("ten_peak_rms_error", std::to_string(peak_rms));
  RecordProperty("h1_rms_error", std::to_string(h1_rms));
  // Measured (this machine, these seeds): see the report; H1 must be at least 40 % better.
  EXPECT_LT(h1_rms, 0.6 * peak_rms) << "H1 " << h1_rms << " vs 10-peak " << peak_rms;
}

TEST(RecordsRao, RefusesRepeatsWithDifferentSteps) {
  std::mt19937 random(1);
  std::vector<RaoRecord> repeats{repeat(random, 0.1), repeat(random, 0.1)};
  repeats[1].gauge.step = 0.2;
  EXPECT_THROW(cross_spectral_rao(repeats, kG, kDeep), InputError);
}

}  // namespace
}  // namespace hydrobem::experiments
