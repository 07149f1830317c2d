// Wave excitation: spectra, and a gauge record moved to the body by FFT.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "rao/wamit_reader.hpp"
#include "timedomain/wave_excitation.hpp"

namespace hydrobem::timedomain {
namespace {

const std::filesystem::path kData = HYDROBEM_TEST_DATA;

TEST(WaveSpectrum, JonswapComponentsCarryTheVarianceOfTheSignificantHeight) {
  SpectrumOptions options;
  options.significant_height = 2.0;
  options.peak_period = 8.0;
  options.omega_max = 0.0;
  options.component_count = 400;
  double variance = 0.0;
  for (const auto& c : spectrum_components(options)) variance += 0.5 * c.amplitude * c.amplitude;
  // m0 = Hs^2 / 16 within the ~1-2% of the normalising factor 1 - 0.287 ln(gamma) and of the
  // spectrum's tails outside 0.5..4 wp.
  constexpr double kTolerance = 0.03;
  EXPECT_NEAR(variance / (2.0 * 2.0 / 16.0), 1.0, kTolerance);
  options.kind = SpectrumKind::PiersonMoskowitz;
  options.gamma = 1.0;
  variance = 0.0;
  for (const auto& c : spectrum_components(options)) variance += 0.5 * c.amplitude * c.amplitude;
  EXPECT_NEAR(variance / (2.0 * 2.0 / 16.0), 1.0, kTolerance);
}

TEST(WaveSpectrum, SameSeedSamePhasesOtherSeedOthers) {
  SpectrumOptions options;
  const auto a = spectrum_components(options), b = spectrum_components(options);
  options.seed = 2;
  const auto c = spectrum_components(options);
  EXPECT_EQ(a[7].phase, b[7].phase);
  EXPECT_NE(a[7].phase, c[7].phase);
}

TEST(WaveRecord, ARegularWaveAtAGaugeUpstreamGivesTheForceOfThatWaveAtTheOrigin) {
  // Cylinder table, 3 m of water: a 3 rad/s wave seen at a gauge 4 m upstream of the body.
  rao::HydroDatabase table = rao::read_wamit_tables(kData / "wamit/03_cylinder_R0.35_T0.63_h3/cyl", {1000.0, 9.81, 1.0});
  table.depth = 3.0;  // WAMIT's numeric files do not carry the depth
  const ExcitationTable excitation(table, "cyl");
  const double w = 3.0, a = 0.1, gauge_x = -4.0;
  const double k = core::wave_number(w, 3.0, 9.81);
  WaveRecord record;
  record.step = 0.02;
  record.gauge_x = gauge_x;
  record.remove_mean = false;  // the truncated cosine's mean belongs to it
  for (int n = 0; n < 6000; ++n) record.elevation.push_back(a * std::cos(w * n * record.step - k * gauge_x));
  std::vector<std::string> warnings;
  const ForceSeries from_record = record_excitation(record, excitation, warnings);
  EXPECT_TRUE(warnings.empty());
  const ForceSeries direct = components_excitation({{a, w, 0.0, 0.0}}, excitation, record.step, 6000, 0.0);
  const double scale = direct.values.row(2).cwiseAbs().maxCoeff();
  // The record is finite, so its transform leaks; away from its ends the force is the wave's.
  constexpr double kTolerance = 0.01;  // of the heave force amplitude
  for (Eigen::Index n = 1000; n < 5000; n += 7)
    for (int mode : {0, 2, 4})
      EXPECT_NEAR(from_record.values(mode, n), direct.values(mode, n), kTolerance * scale) << "mode " << mode + 1 << ", n = " << n;
}

TEST(ExcitationTable, RejectsAHeadingTheTableDoesNotHave) {
  const rao::HydroDatabase table =
      rao::read_wamit_tables(kData / "wamit/03_cylinder_R0.35_T0.63_h3/cyl", {1000.0, 9.81, 1.0});
  const ExcitationTable excitation(table, "cyl");
  EXPECT_THROW(excitation.at(1.0, 45.0), InputError);
  EXPECT_NO_THROW(excitation.at(1.0, 360.0));
}

}  // namespace
}  // namespace hydrobem::timedomain
