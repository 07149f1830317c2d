// The seed's Figures 9-11: amplitude spectra of every run's gauge and motions in frequency bands
// (experiments/records_rao_workflow.hpp). Harmonics placed on DFT bins must come back as their
// amplitudes, only the bins inside the bands are kept, and the files hold the same numbers with
// rotations in degrees.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "experiments/records_rao_workflow.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
// A harmonic on a bin is exact up to rounding in the FFT of 1000 samples.
constexpr double kDftRounding = 1e-12;

// 40 s at the seed's 25 Hz: bins every 0.025 Hz. S1 carries 1.2 cm at 1.95 Hz (the wake's
// transverse waves) and 0.4 cm at 3.0 Hz; roll 0.5 deg at 0.75 Hz (the resonance) and 0.05 deg at
// 1.95 Hz; pitch 0.2 deg at 0.75 Hz. Each run scales the amplitudes by its number (T01 x1, T02 x2).
constexpr double kStep = 0.04;
constexpr Eigen::Index kSamples = 1000;

Eigen::VectorXd harmonics(std::initializer_list<std::pair<double, double>> amplitude_at_hz, double phase) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(kSamples, 0.3);  // an offset: the mean is removed
  for (Eigen::Index k = 0; k < kSamples; ++k)
    for (const auto& [a, f] : amplitude_at_hz) x[k] += a * std::cos(2.0 * kPi * f * kStep * static_cast<double>(k) + phase);
  return x;
}

Experiment two_runs() {
  Experiment e;
  e.folder = "seed";
  e.gauges = {{"S1", 0.0, 0.485}};
  for (int i = 1; i <= 2; ++i) {
    Run run;
    run.heading_deg = 250.0;
    Record& r = run.record;
    r.file = "runs/T0" + std::to_string(i) + ".csv";
    r.step = kStep;
    r.samples = kSamples;
    const double s = i, deg = kPi / 180.0;
    r.gauges["S1"] = harmonics({{0.012 * s, 1.95}, {0.004 * s, 3.0}}, 0.7 * i);
    r.motions[index(Mode::Roll)] = harmonics({{0.5 * deg * s, 0.75}, {0.05 * deg * s, 1.95}}, 0.2 * i);
    r.motions[index(Mode::Pitch)] = harmonics({{0.2 * deg * s, 0.75}}, -0.4 * i);
    e.runs.push_back(std::move(run));
  }
  return e;
}

// The amplitude at the bin nearest f (Hz).
double amplitude_at(const RunSpectrum& s, double f) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < s.frequency_hz.size(); ++k)
    if (std::abs(s.frequency_hz[k] - f) < std::abs(s.frequency_hz[best] - f)) best = k;
  EXPECT_NEAR(s.frequency_hz[best], f, 1e-9) << s.run << ": no bin at " << f << " Hz";
  return s.amplitude[best];
}

TEST(SeedAmplitudeSpectra, ReturnTheAmplitudeOfEveryHarmonicOnItsBin) {
  const std::vector<ChannelSpectra> spectra = amplitude_spectra(two_runs());
  ASSERT_EQ(spectra.size(), 3u);
  EXPECT_EQ(spectra[0].channel, "S1");
  EXPECT_FALSE(spectra[0].mode.has_value());
  EXPECT_EQ(spectra[1].channel, "roll");
  EXPECT_EQ(spectra[2].channel, "pitch");
  const double deg = kPi / 180.0;
  for (int i = 0; i < 2; ++i) {
    const double s = i + 1;
    EXPECT_EQ(spectra[0].runs[i].run, "T0" + std::to_string(i + 1));
    EXPECT_NEAR(amplitude_at(spectra[0].runs[i], 1.95), 0.012 * s, kDftRounding);
    EXPECT_NEAR(amplitude_at(spectra[0].runs[i], 3.0), 0.004 * s, kDftRounding);
    EXPECT_NEAR(amplitude_at(spectra[1].runs[i], 0.75), 0.5 * deg * s, kDftRounding);
    EXPECT_NEAR(amplitude_at(spectra[1].runs[i], 1.95), 0.05 * deg * s, kDftRounding);
    EXPECT_NEAR(amplitude_at(spectra[2].runs[i], 0.75), 0.2 * deg * s, kDftRounding);
    // Every other bin is empty: the offset (the mean) is removed, the harmonics leak nowhere.
    double others = 0.0;
    for (std::size_t k = 0; k < spectra[0].runs[i].frequency_hz.size(); ++k) {
      const double f = spectra[0].runs[i].frequency_hz[k];
      if (std::abs(f - 1.95) > 1e-9 && std::abs(f - 3.0) > 1e-9) others = std::max(others, spectra[0].runs[i].amplitude[k]);
    }
    EXPECT_LT(others, kDftRounding);
  }
}

TEST(SeedAmplitudeSpectra, KeepOnlyTheBinsInsideTheSeedsBands) {
  const std::vector<ChannelSpectra> spectra = amplitude_spectra(two_runs());
  const RunSpectrum& s = spectra[1].runs[0];
  ASSERT_FALSE(s.frequency_hz.empty());
  EXPECT_NEAR(s.frequency_hz.front(), 0.025, 1e-12);  // the first bin above DC
  EXPECT_LE(s.frequency_hz.back(), 5.0 + 1e-12);
  // 0.025 Hz apart: 200 bins from 0.025 to 5 Hz (1.5 Hz is in both bands, kept once).
  EXPECT_EQ(s.frequency_hz.size(), 200u);
  AmplitudeSpectraOptions options;
  options.bands = {{0.5, 1.0}, {2.0, 2.5}};
  const RunSpectrum narrow = amplitude_spectra(two_runs(), options)[1].runs[0];
  for (double f : narrow.frequency_hz) EXPECT_TRUE((f >= 0.5 && f <= 1.0) || (f >= 2.0 && f <= 2.5)) << f;
  EXPECT_EQ(narrow.frequency_hz.size(), 21u + 21u);
}

TEST(SeedAmplitudeSpectra, WriteOneTableAndOnePlotPerChannelWithRotationsInDegrees) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "hydrobem_seed_spectra_test";
  std::filesystem::remove_all(folder);
  const auto files = write_amplitude_spectra(amplitude_spectra(two_runs()), kSeedSpectrumBands, folder);
  ASSERT_EQ(files.size(), 6u);
  for (const char* name : {"spectrum_S1.csv", "spectrum_S1.svg", "spectrum_roll.csv", "spectrum_roll.svg", "spectrum_pitch.svg"})
    EXPECT_TRUE(std::filesystem::exists(folder / name)) << name;
  std::ifstream in(folder / "spectrum_roll.csv");
  std::string line, header;
  std::getline(in, line);
  EXPECT_EQ(line.front(), '#');
  std::getline(in, header);
  EXPECT_EQ(header, "run,f_hz,amplitude_deg");
  // T02's roll at 0.75 Hz: 2 x 0.5 deg.
  bool found = false;
  while (std::getline(in, line))
    if (line.rfind("T02,0.75,", 0) == 0) {
      EXPECT_NEAR(std::stod(line.substr(9)), 1.0, 1e-7);
      found = true;
    }
  EXPECT_TRUE(found);
  std::filesystem::remove_all(folder);
}

TEST(SeedAmplitudeSpectra, RefuseABandThatEndsBeforeItStarts) {
  AmplitudeSpectraOptions options;
  options.bands = {{1.5, 0.5}};
  try {
    amplitude_spectra(two_runs(), options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "bands.f_max_hz");
  }
  EXPECT_THROW(amplitude_spectra(Experiment{}), InputError);
}

}  // namespace
}  // namespace hydrobem::experiments
