// Detection on the second ship with the time-domain truth (diagnosis/synthesize.hpp): the 246 m
// tanker of our own tables (tests/data/tanker; roll at 12.7 s, 1 % of critical stated and true),
// whose exact-synthesis cases are in detection_exact_test.cpp. The case is detection_fixture.hpp's
// with the tanker in the FPSO's place: gauge 80 m to starboard, JONSWAP Hs 3 m, Tp 10 s at
// 150 deg, the passing ship stated (abeam at 1100 s: the tanker's repeats are scored from about
// 620 s, four e-folding times of its roll), noise 3 % of the gauge's rms and 5 % of each
// motion's, 5 repeats of 1800 s at 1 Hz. As for the FPSO's time-domain cases the diagnosis is
// given the stepper's radiation model (the truth's), one pass. Every cause at two sizes (the
// mooring springs at the exact cases' 2e7 N/m and a stiffer 4e7: their softer 8e6 is a known
// miss there), two null experiments.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "diagnosis/diagnosis.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/diagnosis/detection_fixture.hpp"
#include "tests/diagnosis/exact_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::Ship;

ShipModel stated_tanker() {
  ShipModel ship;
  ship.hydrodynamics = testing::hydrodynamics_of(Ship::Tanker);
  ship.mass = testing::stated_mass(Ship::Tanker);
  ship.damping.linear[3] = testing::kTankerRollDamping;
  return ship;
}

struct TankerCase {
  std::string tag;
  std::vector<Effect> hidden;  // empty: a null experiment
  testing::Check check;        // ignored for a null experiment
  std::uint64_t seed = 7;
};

void PrintTo(const TankerCase& c, std::ostream* os) { *os << c.tag; }
std::string tanker_case_name(const ::testing::TestParamInfo<TankerCase>& info) { return info.param.tag; }

Diagnosis diagnose_tanker(const TankerCase& c, Experiment& experiment) {
  SynthesisSpec spec;
  spec.name = "tanker-detection";
  spec.ship = stated_tanker();
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {Gauge{"S1", 0.0, -80.0}};
  spec.waves.kind = SyntheticWaveKind::Spectrum;
  spec.waves.spectrum.significant_height = 3.0;
  spec.waves.spectrum.peak_period = 10.0;
  spec.waves.spectrum.heading_deg = 150.0;
  spec.noise.gauge_fraction = 0.03;
  spec.noise.motion_fraction = 0.05;
  spec.repeats = 5;
  spec.duration = 1800.0;
  spec.sample_rate = 1.0;
  spec.seed = c.seed;
  spec.ship_length = 246.0, spec.ship_beam = 32.0, spec.ship_draft = 12.0;
  spec.passing_ship = testing::stated_passing_ship(12.0);
  spec.passing_ship->abeam_time = 1100.0;
  spec.hidden = c.hidden;
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / ("tanker_detection_" + c.tag);
  std::filesystem::remove_all(folder);
  synthesize_experiment(spec, folder);
  experiment = load_experiment(folder);
  std::filesystem::remove_all(folder);
  DiagnosisOptions options;
  options.max_causes = 1;
  options.replay.radiation = RadiationModel::StateSpace;  // the truth's (detection_fixture.hpp)
  return diagnose(experiment, stated_tanker(), options);
}

class TankerDetection : public ::testing::TestWithParam<TankerCase> {};

TEST_P(TankerDetection, NamesTheHiddenCauseAndRecoversItsParameterOrNamesNone) {
  const TankerCase& c = GetParam();
  Experiment experiment;
  const Diagnosis d = diagnose_tanker(c, experiment);
  if (c.hidden.empty()) {
    EXPECT_EQ(to_string(d.cause), "none") << testing::explain(d);
    EXPECT_TRUE(d.findings.empty()) << testing::explain(d);
    return;
  }
  ASSERT_EQ(to_string(d.cause), to_string(c.hidden.front().cause)) << testing::explain(d);
  const CandidateFit* finding = testing::finding_of(d, c.hidden.front().cause);
  ASSERT_NE(finding, nullptr);
  const double truth = c.check.hidden(c.hidden.front(), experiment), value = c.check.fitted(*finding, experiment);
  const double tolerance = c.check.relative > 0.0 ? c.check.relative * std::abs(truth) : c.check.tolerance;
  ::testing::Test::RecordProperty("fitted", std::to_string(value));
  EXPECT_NEAR(value, truth, tolerance) << c.check.what << testing::explain(d);
}

// Every cause at two sizes, as the exact-synthesis cases hide them, with their tolerances
// (detection_exact_test.cpp).
Effect springs(double c11, double c22, double c66) {
  return Effect{Cause::HorizontalRestoring, {{"c11_n_per_m", c11}, {"c22_n_per_m", c22}, {"c66_n_m_per_rad", c66}}};
}

INSTANTIATE_TEST_SUITE_P(
    TimeDomainTruth, TankerDetection,
    ::testing::Values(
        TankerCase{"none", {}, {}, 11},
        TankerCase{"none_12", {}, {}, 12},
        TankerCase{"roll_3e8", {{Cause::ViscousRollDamping, {{"b44_linear", 3e8}}}},
                   testing::equivalent_damping_check(Mode::Roll, 12.7, 0.1)},
        TankerCase{"roll_15e7", {{Cause::ViscousRollDamping, {{"b44_linear", 1.5e8}}}},
                   testing::equivalent_damping_check(Mode::Roll, 12.7, 0.1)},
        TankerCase{"pitch_4e10", {{Cause::ViscousPitchDamping, {{"b55_linear", 4e10}}}},
                   testing::equivalent_damping_check(Mode::Pitch, 9.4, 0.1)},
        TankerCase{"pitch_2e10", {{Cause::ViscousPitchDamping, {{"b55_linear", 2e10}}}},
                   testing::equivalent_damping_check(Mode::Pitch, 9.4, 0.1)},
        TankerCase{"heading_10", {{Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}}, testing::parameter_check("heading_offset_deg", 1.0)},
        TankerCase{"heading_4", {{Cause::HeadingOffset, {{"heading_offset_deg", -4.0}}}}, testing::parameter_check("heading_offset_deg", 1.0)},
        TankerCase{"kelvin_12", {{Cause::FrequencyDependentHeading, {{"speed_m_s", 12.0}}}}, testing::relative_parameter_check("speed_m_s", 0.1)},
        TankerCase{"kelvin_14", {{Cause::FrequencyDependentHeading, {{"speed_m_s", 14.0}}}}, testing::relative_parameter_check("speed_m_s", 0.1)},
        TankerCase{"suction_1", {{Cause::PassingShipSuction, {{"suction_gain", 1.0}}}}, testing::relative_parameter_check("suction_gain", 0.1)},
        TankerCase{"suction_2", {{Cause::PassingShipSuction, {{"suction_gain", 2.0}}}}, testing::relative_parameter_check("suction_gain", 0.1)},
        TankerCase{"time_1", {{Cause::GaugeTimeOffset, {{"time_offset_s", 1.0}}}}, testing::relative_parameter_check("time_offset_s", 0.1)},
        TankerCase{"time_05", {{Cause::GaugeTimeOffset, {{"time_offset_s", -0.5}}}}, testing::relative_parameter_check("time_offset_s", 0.1)},
        TankerCase{"inertia_13225", {{Cause::InertiaError, {{"roll_inertia_factor", 1.3225}}}},
                   testing::relative_parameter_check("roll_inertia_factor", 0.1)},
        TankerCase{"inertia_11025", {{Cause::InertiaError, {{"roll_inertia_factor", 1.1025}}}},
                   testing::relative_parameter_check("roll_inertia_factor", 0.1)},
        TankerCase{"gm_minus05", {{Cause::GmError, {{"gm_change_m", -0.5}}}}, testing::relative_parameter_check("gm_change_m", 0.1)},
        TankerCase{"gm_plus03", {{Cause::GmError, {{"gm_change_m", 0.3}}}}, testing::relative_parameter_check("gm_change_m", 0.1)},
        TankerCase{"springs_2e7", {springs(2.0e7, 2.0e7, 7.5e10)}, testing::relative_parameter_check("c22_n_per_m", 0.1)},
        TankerCase{"springs_4e7", {springs(4.0e7, 4.0e7, 1.5e11)}, testing::relative_parameter_check("c22_n_per_m", 0.1)},
        TankerCase{"misaligned_frame_6", {{Cause::SensorMisalignment, {{"misalignment_deg", 6.0}}}}, testing::frame_rotation_check(0.6)},
        TankerCase{"misaligned_frame_3", {{Cause::SensorMisalignment, {{"misalignment_deg", 3.0}}}}, testing::frame_rotation_check(0.6)},
        TankerCase{"gain_110", {{Cause::WaveGaugeGain, {{"gauge_gain", 1.10}}}}, testing::parameter_check("gauge_gain", 0.015)},
        TankerCase{"gain_105", {{Cause::WaveGaugeGain, {{"gauge_gain", 1.05}}}}, testing::parameter_check("gauge_gain", 0.0075)}),
    tanker_case_name);

}  // namespace
}  // namespace hydrobem::diagnosis
