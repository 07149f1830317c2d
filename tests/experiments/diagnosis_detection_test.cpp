// Detection: an effect hidden in a synthetic experiment made by synthesize_experiment (the
// time-domain truth: the Cummins stepper with the hidden effect, plus sensor noise), then
// diagnosed as a user would (load the folder, default candidates, compare the outcome). The test
// knows what it hid only to check the answer.
//
// The case: the FPSO of tests/data/wamit/07 (roll damping 2 % of critical stated and true), long-
// crested JONSWAP waves Hs 3 m, Tp 10 s at 150 deg, a gauge 80 m to starboard, a passing ship
// stated (250 m at 12 m/s on the track y = -300 m, abeam at 300 s) so that the wake causes are
// candidates too; noise 3 % of the gauge's rms, 5 % of each motion's; repeats of 600 s, 6 at 2 Hz
// for the realistic sizes, 5 at 1 Hz for the cases near the detection limit and with nothing hidden.
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "experiments/diagnosis.hpp"
#include "experiments/synthesize.hpp"
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::experiments {
namespace {

ShipModel stated_fpso() {
  ShipModel ship = testing::fpso_ship();
  ship.damping.linear[3] = 6e8;  // N m s/rad: about 2 % of critical in roll
  return ship;
}

struct Sampling {
  int repeats = 6;
  double rate = 2.0;  // Hz; the spectrum ends at 4 w_p = 2.5 rad/s, below pi rad/s (1 Hz's Nyquist)
};

SynthesisSpec fpso_spec(const std::vector<Effect>& hidden, std::uint64_t seed, Sampling sampling) {
  SynthesisSpec spec;
  spec.name = "fpso-detection";
  spec.ship = stated_fpso();
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {Gauge{"S1", 0.0, -80.0}};
  spec.waves.kind = SyntheticWaveKind::Spectrum;
  spec.waves.spectrum.significant_height = 3.0;
  spec.waves.spectrum.peak_period = 10.0;
  spec.waves.spectrum.heading_deg = 150.0;
  spec.noise.gauge_fraction = 0.03;
  spec.noise.motion_fraction = 0.05;
  spec.repeats = sampling.repeats;
  spec.duration = 600.0;
  spec.sample_rate = sampling.rate;
  spec.seed = seed;
  spec.ship_length = 200.0, spec.ship_beam = 44.0, spec.ship_draft = 12.0;
  PassingShip passing;
  passing.length = 250.0, passing.beam = 40.0, passing.draft = 12.0;
  passing.speed = 12.0, passing.track_y = -300.0, passing.direction_deg = 0.0, passing.abeam_time = 300.0;
  spec.passing_ship = passing;
  spec.hidden = hidden;
  return spec;
}

// passes: 1 where one effect (or none) is hidden, so that `cause` (decided in the first pass) is
// checked at half the cost; the two-effect test uses the default two.
Diagnosis diagnose_synthetic(const std::vector<Effect>& hidden, std::uint64_t seed, const std::string& tag, int passes,
                             Sampling sampling = {}) {
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / ("diagnosis_detection_" + tag);
  std::filesystem::remove_all(folder);
  synthesize_experiment(fpso_spec(hidden, seed, sampling), folder);
  const Experiment experiment = load_experiment(folder);
  DiagnosisOptions options;
  options.max_causes = passes;
  const Diagnosis d = diagnose(experiment, stated_fpso(), options);
  std::filesystem::remove_all(folder);
  return d;
}

std::string explain(const Diagnosis& d) {
  std::string out;
  if (!d.passes.empty())
    for (const CandidateFit& c : d.passes.front().candidates)
      out += "\n  " + to_string(c.effects.back().cause) + (c.significant ? " [significant] " : " ") + c.evidence;
  return out;
}

double fitted(const CandidateFit& finding, const std::string& name) {
  for (const FittedParameter& p : finding.parameters)
    if (p.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

struct DetectionCase {
  std::string tag;
  Effect hidden;
  std::string parameter;  // checked against the hidden value
  double tolerance;       // absolute, in the parameter's unit
  std::uint64_t seed;
  Sampling sampling;
};

class Detection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(Detection, NamesTheHiddenCauseAndRecoversItsParameter) {
  const DetectionCase& c = GetParam();
  const Diagnosis d = diagnose_synthetic({c.hidden}, c.seed, c.tag, 1, c.sampling);
  ASSERT_EQ(to_string(d.cause), to_string(c.hidden.cause)) << explain(d);
  EXPECT_NEAR(fitted(d.findings.front(), c.parameter), c.hidden.parameter(c.parameter), c.tolerance) << explain(d);
}

// Tolerances: 1 deg on a heading, 0.1 s on a time offset (a few standard errors of the fits seen;
// the fitted values were 10.05, 3.09 deg and 1.001, 0.295 s).
INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, Detection,
    ::testing::Values(
        DetectionCase{"heading_10", {Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}, "heading_offset_deg", 1.0, 2, {6, 2.0}},
        DetectionCase{"time_1", {Cause::GaugeTimeOffset, {{"time_offset_s", 1.0}}}, "time_offset_s", 0.1, 2, {6, 2.0}},
        DetectionCase{"heading_3", {Cause::HeadingOffset, {{"heading_offset_deg", 3.0}}}, "heading_offset_deg", 1.0, 7, {5, 1.0}},
        DetectionCase{"time_03", {Cause::GaugeTimeOffset, {{"time_offset_s", 0.3}}}, "time_offset_s", 0.1, 7, {5, 1.0}}),
    [](const ::testing::TestParamInfo<DetectionCase>& info) { return info.param.tag; });

TEST(Detection, NamesNoCauseWhenNothingIsHidden) {
  const Diagnosis d = diagnose_synthetic({}, 1, "none_1", 1);
  EXPECT_EQ(d.cause, Cause::None) << explain(d);
}

TEST(Detection, NamesNoCauseWhenNothingIsHiddenInShorterExperiments) {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Diagnosis d = diagnose_synthetic({}, seed, "none_" + std::to_string(seed), 1, {5, 1.0});
    EXPECT_EQ(d.cause, Cause::None) << "seed " << seed << explain(d);
  }
}

}  // namespace
}  // namespace hydrobem::experiments
