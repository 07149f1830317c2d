// Detection of the passing ship's causes (tests/diagnosis/detection_fixture.hpp states the case
// and the passing ship: 250 m at 12 m/s, 300 m to starboard, abeam at 300 s; 8 m/s in one case).
// frequency_dependent_heading: the sea is the passing ship's Kelvin wake (PassingShip waves), its
// components from 0 to about 75 deg, each at the Kelvin angle of its frequency; the runs state one
// nominal heading, as the seed experiment did. passing_ship_suction: the suction pulse of the
// same ship acting on the FPSO in a moderate JONSWAP sea (Hs 1.5 m, Tp 10 s at 150 deg).
#include <algorithm>
#include <utility>

#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::DetectionCase;
using testing::parameter_check;

class WakeDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(WakeDetection, NamesTheHiddenCauseAndRecoversItsParameter) { testing::expect_detected(GetParam()); }

const testing::Sea kCalm{SyntheticWaveKind::Spectrum, 1.5, 10.0, 150.0, 12.0};
// A response switched off scores NRMSE 1 (predicting no motion); 0.01 allows what is left of it.
constexpr double kSwitchedOffNrmseTolerance = 0.01;
testing::Sea wake(double nominal_heading_deg, double speed) { return {SyntheticWaveKind::PassingShip, 0.0, 10.0, nominal_heading_deg, speed}; }

// The Kelvin wake's sizes: stated at 35 deg, and at 16 deg, the best single heading a
// heading_offset fit finds for this wake (so the plain model is as right as one heading can be;
// a 10 m/s ship stated at 20 deg gave 10.0006 +- 0.006 m/s as well), and the wake of an 8 m/s
// ship stated at 50 deg (its own test below). The suction's: its
// gain 1 and 0.7, the smallest found with 5 repeats (0.5 needs 6: t = 4.8 > 4.1; with 5, t = 4.1
// < 4.7).
// Tolerances: 0.5 m/s on the speed (fits within 0.003 m/s, standard error 0.008 m/s; at 8 m/s
// 8.0022 +- 0.0076) and 0.1 on the suction gain (fits within 0.035, standard error 0.02).
INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, WakeDetection,
    ::testing::Values(
        DetectionCase{"kelvin_35", {Cause::FrequencyDependentHeading, {{"speed_m_s", 12.0}}}, parameter_check("speed_m_s", 0.5), 2, {}, wake(35.0, 12.0)},
        DetectionCase{"kelvin_16", {Cause::FrequencyDependentHeading, {{"speed_m_s", 12.0}}}, parameter_check("speed_m_s", 0.5), 7, {}, wake(16.0, 12.0)},
        DetectionCase{"suction_1", {Cause::PassingShipSuction, {{"suction_gain", 1.0}}}, parameter_check("suction_gain", 0.1), 2, {}, kCalm},
        DetectionCase{"suction_07", {Cause::PassingShipSuction, {{"suction_gain", 0.7}}}, parameter_check("suction_gain", 0.1), 7, {}, kCalm}),
    testing::case_name);

// The wake of an 8 m/s ship stated at 50 deg: its waves are shorter than 5 s, which the FPSO
// barely answers, so the plain model over-predicts every wave-frequency mode (roll NRMSE 6.8).
// Fits that switch a response off gain held-out error there without explaining anything: a
// gauge gain at its bound 4 gains more than the Kelvin speed (rejected by rule (d)), and roll
// and pitch damping fitted at 1e17-1e20 predict no roll or pitch (NRMSE 1.00; rejected by rule
// (e): docs/diagnosis.md, sec. 3). The Kelvin speed must still be named.
TEST(KelvinWakeDetection, NamesTheSpeedOfAShortWakeAndRejectsTheDampingThatSwitchesTheMotionOff) {
  const DetectionCase c{"kelvin_8ms_50", {Cause::FrequencyDependentHeading, {{"speed_m_s", 8.0}}}, parameter_check("speed_m_s", 0.5), 2, {},
                        wake(50.0, 8.0)};
  const testing::Detected out = testing::diagnose_case(c);
  testing::check_detected(c, out);
  if (HasFatalFailure()) return;
  for (const auto& [cause, mode] : {std::pair{Cause::ViscousRollDamping, Mode::Roll}, std::pair{Cause::ViscousPitchDamping, Mode::Pitch}}) {
    const CandidateFit* damping = testing::first_pass_candidate(out.diagnosis, cause);
    ASSERT_NE(damping, nullptr) << to_string(cause);
    EXPECT_FALSE(damping->significant) << damping->evidence;
    // The mode switched off is among those it improves without explaining (a coupled mode, e.g.
    // heave beside pitch, may be nudged too and stays unexplained).
    const auto switched = std::find_if(damping->explains_nothing.begin(), damping->explains_nothing.end(),
                                       [&](const UnexplainedMode& m) { return m.mode == mode; });
    ASSERT_NE(switched, damping->explains_nothing.end()) << damping->evidence;
    EXPECT_NEAR(switched->after, 1.0, kSwitchedOffNrmseTolerance) << damping->evidence;
    EXPECT_NE(damping->evidence.find("rejected: explains none of the motion it improves"), std::string::npos) << damping->evidence;
  }
}

}  // namespace
}  // namespace hydrobem::diagnosis
