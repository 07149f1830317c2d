// The diagnosis's own parts on data made by its own frequency-domain forward model (inverse-crime
// unit tests; the detection tests on the time-domain truth of synthesize_experiment are in
// detection_*_test.cpp): the forward model without effects is the replay, each cause's
// fit recovers what was put in, and the noise rule's statistics are right.
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "diagnosis/diagnosis.hpp"
#include "diagnosis/fit.hpp"
#include "diagnosis/selection.hpp"
#include "diagnosis/model_extension.hpp"
#include "tests/diagnosis/fpso_ship.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kPi = std::numbers::pi;

ShipModel damped_fpso() {
  ShipModel ship = testing::fpso_ship();
  ship.damping.linear[3] = 6e8;     // N m s/rad: about 2 % of critical in roll
  ship.damping.quadratic[3] = 2e10; // N m s^2/rad^2
  return ship;
}

// An experiment in memory: `repeats` runs of random waves (25 components, 0.35 to 1.0 rad/s,
// Hs about 3 m) at a gauge 80 m to starboard, heading 150 deg, every mode recorded as zeros;
// `fill` then writes the "measured" motions.
Experiment wave_experiment(int repeats, double duration, double step, unsigned seed) {
  Experiment e;
  e.name = "inverse-crime";
  e.depth = std::numeric_limits<double>::infinity();
  e.rho = 1025.0, e.g = 9.80665;
  e.gauges = {Gauge{"S1", 0.0, -80.0}};
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto n = static_cast<Eigen::Index>(std::lround(duration / step));
  for (int r = 0; r < repeats; ++r) {
    Run run;
    run.heading_deg = 150.0;
    run.record.step = step;
    run.record.samples = static_cast<std::size_t>(n);
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(n);
    for (int c = 0; c < 25; ++c) {
      const double w = 0.35 + 0.65 * unit(random), phase = 2.0 * kPi * unit(random);
      for (Eigen::Index k = 0; k < n; ++k) eta[k] += 0.3 * std::cos(w * step * static_cast<double>(k) + phase);
    }
    run.record.gauges["S1"] = eta;
    for (auto& motion : run.record.motions) motion = Eigen::VectorXd::Zero(n);
    run.record.file = "T" + std::to_string(r + 1) + ".csv";
    e.runs.push_back(std::move(run));
  }
  return e;
}

// The runs' motions replaced by what `truth` predicts plus white noise of `noise` times each
// channel's rms.
void fill(Experiment& e, const ShipModel& ship, const std::vector<Effect>& truth, double noise, unsigned seed) {
  const ForwardModel model(ship, e);
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int r = 0; r < model.runs(); ++r) {
    const Eigen::MatrixXd motions = model.predict(r, truth).motions;
    for (int m = 0; m < 6; ++m) {
      Eigen::VectorXd x = motions.col(m);
      const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(x.size()));
      for (Eigen::Index k = 0; k < x.size(); ++k) x[k] += noise * rms * normal(random);
      e.runs[static_cast<std::size_t>(r)].record.motions[static_cast<std::size_t>(m)] = x;
    }
  }
}

// Rounding only: the same bins, the same solves, the same linearisation.
constexpr double kSameAsReplay = 1e-10;

TEST(ForwardModel, WithoutEffectsEqualsTheFrequencyDomainReplay) {
  const ShipModel ship = damped_fpso();
  const Experiment e = wave_experiment(1, 300.0, 0.5, 3);
  ForwardModelOptions options;  // the replay's options, wave band included
  const ForwardModel model(ship, e, options);
  const experiments::Run& run = e.runs.front();
  const GaugeRecord gauge{run.record.gauge("S1"), run.record.step, 0.0, -80.0};
  const ReplayResult replay = replay_frequency_domain(ship, gauge, 150.0, options.replay);
  const Eigen::MatrixXd predicted = model.predict(0, {}).motions;
  for (int m = 0; m < 6; ++m)
    EXPECT_LE((predicted.col(m) - replay.motions.col(m)).norm(), kSameAsReplay * replay.motions.col(m).norm()) << "mode " << m;
}

TEST(ForwardModel, ModelCausesEqualTheReplayOfTheModifiedShip) {
  const ShipModel ship = damped_fpso();
  const Experiment e = wave_experiment(1, 300.0, 0.5, 4);
  const std::vector<Effect> effects = {Effect{Cause::GmError, {{"gm_change_m", 0.5}}},
                                       Effect{Cause::InertiaError, {{"roll_inertia_factor", 1.2}}},
                                       Effect{Cause::ViscousRollDamping, {{"b44_linear", 3e8}}}};
  const ForwardModel model(ship, e);  // forced within the gauge's wave band, as the replay
  const experiments::Run& run = e.runs.front();
  const GaugeRecord gauge{run.record.gauge("S1"), run.record.step, 0.0, -80.0};
  const ReplayResult replay = replay_frequency_domain(apply_to_model(ship, effects), gauge, 150.0);
  const Eigen::MatrixXd predicted = model.predict(0, effects).motions;
  // The replay stops its linearisation at a relative change of 1e-6: agreement to that level.
  for (int m = 0; m < 6; ++m)
    EXPECT_LE((predicted.col(m) - replay.motions.col(m)).norm(), 1e-5 * replay.motions.col(m).norm()) << "mode " << m;
}

TEST(ForwardModel, HeadingOffsetEqualsTheReplayAtTheTurnedHeading) {
  const ShipModel ship = damped_fpso();
  const Experiment e = wave_experiment(1, 300.0, 0.5, 5);
  const ForwardModel model(ship, e);  // forced within the gauge's wave band, as the replay
  const experiments::Run& run = e.runs.front();
  const GaugeRecord gauge{run.record.gauge("S1"), run.record.step, 0.0, -80.0};
  const ReplayResult replay = replay_frequency_domain(ship, gauge, 162.0);
  const Eigen::MatrixXd predicted = model.predict(0, {Effect{Cause::HeadingOffset, {{"heading_offset_deg", 12.0}}}}).motions;
  for (int m = 0; m < 6; ++m)
    EXPECT_LE((predicted.col(m) - replay.motions.col(m)).norm(), 1e-5 * replay.motions.col(m).norm()) << "mode " << m;
}

TEST(StudentT, QuantilesMatchTheTables) {
  // Abramowitz & Stegun 1964, table 26.10: t_{0.975}(10) = 2.228, t_{0.995}(5) = 4.032, t_{0.95}(1) = 6.314.
  EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.2281, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.995, 5.0), 4.0321, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.95, 1.0), 6.3138, 1e-4);
  EXPECT_NEAR(student_t_cdf(0.0, 7.0), 0.5, 1e-14);
}

TEST(Selection, AcceptsAConsistentGainAndRefusesAnInconsistentOne) {
  const SelectionRule rule{0.05, 0.01, 10};
  const SelectionOutcome clear = select({0.5, 0.52, 0.49, 0.51, 0.5, 0.48}, {0.3, 0.31, 0.29, 0.33, 0.3, 0.28}, {0.001}, {}, {}, rule);
  EXPECT_TRUE(clear.significant) << clear.summary;
  const SelectionOutcome mixed = select({0.5, 0.52, 0.49, 0.51, 0.5, 0.48}, {0.3, 0.6, 0.29, 0.6, 0.3, 0.5}, {0.001}, {}, {}, rule);
  EXPECT_FALSE(mixed.significant) << mixed.summary;
  const SelectionOutcome tiny = select({0.5, 0.5, 0.5, 0.5}, {0.499, 0.499, 0.499, 0.4991}, {0.0}, {}, {}, rule);
  EXPECT_FALSE(tiny.significant) << tiny.summary;  // below the 1 % floor
  const SelectionOutcome noisy = select({0.5, 0.52, 0.49, 0.51}, {0.45, 0.47, 0.44, 0.46}, {0.06}, {}, {}, rule);
  EXPECT_FALSE(noisy.significant) << noisy.summary;  // 10 % gain, but the null experiment reached 6 %
}

TEST(Selection, RejectsAClearGainWhoseFitEndedAtABoundAndSaysWhich) {
  const SelectionRule rule{0.05, 0.01, 10};
  const std::vector<double> base{0.5, 0.52, 0.49, 0.51, 0.5, 0.48}, extended{0.3, 0.31, 0.29, 0.33, 0.3, 0.28};
  // A gauge gain fitted at 3.999 (the wave response switched off) against the bound 4.
  const std::vector<ParameterAtBound> at_bound = parameters_at_bound({Effect{Cause::WaveGaugeGain, {{"gauge_gain", 3.999}}}});
  ASSERT_EQ(at_bound.size(), 1u);
  const SelectionOutcome rejected = select(base, extended, {0.001}, at_bound, {}, rule);
  EXPECT_FALSE(rejected.significant) << rejected.summary;
  EXPECT_GT(rejected.t_statistic, rejected.t_threshold);  // (a)-(c) alone would accept it
  EXPECT_NE(rejected.summary.find("rejected: parameter gauge_gain = 4 at its bound 4"), std::string::npos) << rejected.summary;
  EXPECT_EQ(at_bound.front().bound, 4.0);
}

// Rule (e), with the held-out NRMSE per mode of the 8 m/s wake case (docs/diagnosis.md, sec. 4):
// the plain model over-predicts every wave-frequency mode.
const std::map<Mode, double> kOverPredicted{{Mode::Sway, 1.10}, {Mode::Heave, 3.79}, {Mode::Roll, 6.80}, {Mode::Pitch, 3.97}};

TEST(Selection, RejectsAClearGainThatOnlySwitchesTheResponseOffAndSaysWhere) {
  const SelectionRule rule{0.05, 0.01, 10};
  const std::vector<double> base{3.6, 3.7, 3.5, 3.6, 3.7}, extended{2.4, 2.5, 2.3, 2.4, 2.4};
  // A roll damping of 9e17 N m s/rad: roll predicted zero (NRMSE 1); sway nudged by 0.01 %
  // through the coupling (below kLoweredModeFraction, not a mode it improves).
  const std::map<Mode, double> switched_off{{Mode::Sway, 1.0999}, {Mode::Heave, 3.79}, {Mode::Roll, 1.0}, {Mode::Pitch, 3.98}};
  const std::vector<UnexplainedMode> unexplained = modes_explaining_nothing(kOverPredicted, switched_off);
  ASSERT_EQ(unexplained.size(), 1u);
  EXPECT_EQ(unexplained.front().mode, Mode::Roll);
  EXPECT_EQ(unexplained.front().before, 6.8);
  EXPECT_EQ(unexplained.front().after, 1.0);
  const SelectionOutcome rejected = select(base, extended, {0.001}, {}, unexplained, rule);
  EXPECT_FALSE(rejected.significant) << rejected.summary;
  EXPECT_GT(rejected.t_statistic, rejected.t_threshold);  // (a)-(d) alone would accept it
  EXPECT_NE(rejected.summary.find("rejected: explains none of the motion it improves (NRMSE >= 0.95: roll 6.8 -> 1)"),
            std::string::npos)
      << rejected.summary;
  // A heading far off: every mode it improves is still worse than predicting no motion.
  const std::map<Mode, double> far_off{{Mode::Sway, 1.02}, {Mode::Heave, 3.11}, {Mode::Roll, 2.23}, {Mode::Pitch, 2.82}};
  EXPECT_EQ(modes_explaining_nothing(kOverPredicted, far_off).size(), 4u);
}

TEST(Selection, KeepsACandidateThatExplainsOneModeItImproves) {
  // The Kelvin heading of the same case: roll 6.8 -> 0.117, heave and pitch still far off.
  const std::map<Mode, double> kelvin{{Mode::Sway, 0.998}, {Mode::Heave, 3.04}, {Mode::Roll, 0.117}, {Mode::Pitch, 2.63}};
  EXPECT_TRUE(modes_explaining_nothing(kOverPredicted, kelvin).empty());
  const SelectionOutcome kept = select({3.6, 3.7, 3.5, 3.6, 3.7}, {1.8, 1.8, 1.7, 1.8, 1.9}, {0.001}, {},
                                       modes_explaining_nothing(kOverPredicted, kelvin), {0.05, 0.01, 10});
  EXPECT_TRUE(kept.significant) << kept.summary;
  EXPECT_EQ(kept.summary.find("explains none"), std::string::npos) << kept.summary;
  // Just below the threshold counts as explained (9.75 % of the variance); a candidate that
  // improves no mode is left to rule (c).
  EXPECT_TRUE(modes_explaining_nothing({{Mode::Roll, 2.0}}, {{Mode::Roll, 0.949}}).empty());
  EXPECT_EQ(modes_explaining_nothing({{Mode::Roll, 2.0}}, {{Mode::Roll, 0.95}}).size(), 1u);
  EXPECT_TRUE(modes_explaining_nothing(kOverPredicted, kOverPredicted).empty());
}

TEST(BoundReached, FlagsFactorsWithinOnePercentOfAQuarterOrFourOnly) {
  // kBoundMargin: |ln(p / B)| < 0.01, so 4 e^{-0.01} = 3.960 is the edge.
  EXPECT_EQ(bound_reached(Transform::BoundedLog, 3.97), 4.0);
  EXPECT_EQ(bound_reached(Transform::BoundedLog, 0.2510), 0.25);
  EXPECT_FALSE(bound_reached(Transform::BoundedLog, 3.95).has_value());
  EXPECT_FALSE(bound_reached(Transform::BoundedLog, 1.15).has_value());
  // A square at the neutral 0 (no damping added), or unbounded: never at a bound.
  EXPECT_FALSE(bound_reached(Transform::Square, 0.0).has_value());
  // u^2 is smooth through 0: its slope is 2u, never a clamp's 0 on one side.
  EXPECT_EQ(to_value(Transform::Square, -3.0), 9.0);
  EXPECT_EQ(slope(Transform::Square, -3.0), -6.0);
  EXPECT_EQ(to_fitted(Transform::Square, 9.0), 3.0);
  EXPECT_FALSE(bound_reached(Transform::Log, 1e6).has_value());
  // Of an effect: only its bounded parameters, by name.
  const std::vector<ParameterAtBound> inertia =
      parameters_at_bound({Effect{Cause::InertiaError, {{"roll_inertia_factor", 1.02}, {"pitch_inertia_factor", 0.2501}}}});
  ASSERT_EQ(inertia.size(), 1u);
  EXPECT_EQ(inertia.front().name, "pitch_inertia_factor");
  EXPECT_EQ(inertia.front().bound, 0.25);
}

TEST(BoundReached, KeepsAMisalignmentWithinFortyFiveDegreesAndFlagsItsEdges) {
  // BoundedAngle: 45 tanh(u / 45) never leaves (-45, 45); at the edge, 45 (1 - 0.01) = 44.55 deg.
  EXPECT_LT(std::abs(to_value(Transform::BoundedAngle, 1e3)), 45.0 + 1e-12);
  EXPECT_NEAR(to_value(Transform::BoundedAngle, to_fitted(Transform::BoundedAngle, 10.0)), 10.0, 1e-12);
  EXPECT_NEAR(slope(Transform::BoundedAngle, 0.0), 1.0, 1e-15);
  EXPECT_EQ(bound_reached(Transform::BoundedAngle, -44.7), -45.0);
  EXPECT_EQ(bound_reached(Transform::BoundedAngle, 44.6), 45.0);
  EXPECT_FALSE(bound_reached(Transform::BoundedAngle, 44.4).has_value());
  EXPECT_FALSE(bound_reached(Transform::BoundedAngle, -10.0).has_value());
  // The angle first, then the four channel fractions, unbounded.
  ASSERT_EQ(transforms(Cause::SensorMisalignment).size(), 5u);
  EXPECT_EQ(transforms(Cause::SensorMisalignment).front(), Transform::BoundedAngle);
  EXPECT_EQ(transforms(Cause::SensorMisalignment).back(), Transform::BoundedFraction);
  // BoundedFraction: 0.5 tanh(u / 0.5), at its bound beyond 0.495.
  EXPECT_LT(to_value(Transform::BoundedFraction, 1e3), 0.5 + 1e-12);
  EXPECT_EQ(bound_reached(Transform::BoundedFraction, -0.497), -0.5);
  EXPECT_FALSE(bound_reached(Transform::BoundedFraction, 0.3).has_value());
}

// The fit of each cause alone on its own forward model's data, 3 % noise: the parameter comes
// back within these tolerances (the data are exact up to the noise).
struct InverseCase {
  Effect truth;
  std::string parameter;
  double tolerance;
};

class CauseFit : public ::testing::TestWithParam<InverseCase> {};

TEST_P(CauseFit, RecoversTheParameterOfItsOwnForwardModel) {
  const InverseCase& c = GetParam();
  const ShipModel ship = damped_fpso();
  Experiment e = wave_experiment(2, 400.0, 1.0, 11);
  fill(e, ship, {c.truth}, 0.03, 12);
  const ForwardModel model(ship, e);
  const EffectsFit fit = fit_effects(model, {0, 1}, {Effect{c.truth.cause, {}}}, true);
  EXPECT_NEAR(fit.effects.back().parameter(c.parameter), c.truth.parameter(c.parameter), c.tolerance);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCause, CauseFit,
    ::testing::Values(InverseCase{{Cause::HeadingOffset, {{"heading_offset_deg", 15.0}}}, "heading_offset_deg", 0.5},
                      InverseCase{{Cause::GaugeTimeOffset, {{"time_offset_s", 1.5}}}, "time_offset_s", 0.05},
                      InverseCase{{Cause::GmError, {{"gm_change_m", -0.8}}}, "gm_change_m", 0.05},
                      InverseCase{{Cause::InertiaError, {{"roll_inertia_factor", 1.3}, {"pitch_inertia_factor", 1.0}}},
                                  "roll_inertia_factor", 0.03},
                      // A tilted roll axis: roll reads 15 % of the pitch, pitch unaffected.
                      InverseCase{{Cause::SensorMisalignment, {{"roll_from_pitch", 0.15}}}, "roll_from_pitch", 0.005},
                      InverseCase{{Cause::WaveGaugeGain, {{"gauge_gain", 0.85}}}, "gauge_gain", 0.02},
                      InverseCase{{Cause::ViscousRollDamping, {{"b44_linear", 1.2e9}}}, "b44_linear", 3e8}));

TEST(Diagnose, NamesAHeadingOffsetHiddenInItsOwnForwardModel) {
  const ShipModel ship = damped_fpso();
  Experiment e = wave_experiment(5, 400.0, 1.0, 21);
  fill(e, ship, {Effect{Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}}, 0.1, 22);
  DiagnosisOptions options;
  options.max_causes = 1;
  const Diagnosis d = diagnose(e, ship, options);
  ASSERT_EQ(d.cause, Cause::HeadingOffset) << (d.passes.empty() ? "" : d.passes[0].candidates[0].evidence);
  EXPECT_NEAR(d.findings.front().parameters.front().value, 10.0, 1.0);
}

}  // namespace
}  // namespace hydrobem::diagnosis
