// Replay of a gauge record on the FPSO of tests/data/wamit/07: the frequency-domain replay is the
// exact linear counterpart of the stepper, and a repeat made by the stepper itself is replayed
// to the noise level.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/dispersion.hpp"
#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

// A wave group seen at a gauge 80 m to starboard, quiet at both ends (Gaussian envelope centred at
// 300 s, e-folding 80 s) so that both replays start from rest: 40 components, 0.3 to 1.2 rad/s.
GaugeRecord wave_group(unsigned seed) {
  GaugeRecord gauge;
  gauge.step = 0.5;
  gauge.x = 0.0;
  gauge.y = -80.0;
  const Eigen::Index n = 1200;
  gauge.elevation = Eigen::VectorXd::Zero(n);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 40; ++c) {
    const double w = 0.3 + 0.9 * unit(random), phase = 2.0 * kPi * unit(random);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = gauge.step * static_cast<double>(k);
      gauge.elevation[k] += 0.3 * std::exp(-std::pow((t - 300.0) / 80.0, 2)) * std::cos(w * t + phase);
    }
  }
  return gauge;
}

ShipModel linear_fpso() {
  ShipModel ship = testing::fpso_ship();
  ship.damping.linear[3] = 6e8;  // N m s/rad: about 2 % of critical in roll
  return ship;
}

// Heave, roll and pitch have restoring, so the stepper's start from rest and the frequency
// domain's periodic solution of the zero-padded record coincide once the group has passed
// through; surge, sway and yaw of a free-floating ship keep any displacement (no restoring) and
// are compared elsewhere. 1 % NRMSE leaves room for the RK4 step (1/40 of the shortest table
// period) and nothing else: the radiation model, excitation and wave shift are the same.
constexpr double kDomainAgreement = 0.01;

TEST(Replay, FrequencyDomainReplayAgreesWithTheStepperForALinearModel) {
  const ShipModel ship = linear_fpso();
  const GaugeRecord gauge = wave_group(3);
  const double heading = 150.0;
  const ReplayResult td = replay_time_domain(ship, gauge, heading);
  FrequencyDomainReplayOptions stepper_radiation;  // the stepper's own radiation model: same model, two domains
  stepper_radiation.radiation = RadiationModel::StateSpace;
  const ReplayResult fd = replay_frequency_domain(ship, gauge, heading, stepper_radiation);
  for (int mode : {2, 3, 4}) {
    const Misfit m = compare_motion(td.motions.col(mode), fd.motions.col(mode), gauge.step);
    EXPECT_LT(m.nrmse, kDomainAgreement) << "mode " << mode + 1;
    EXPECT_GT(m.correlation, 0.9999) << "mode " << mode + 1;
    EXPECT_GT(td.motions.col(mode).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Replay, ElevationShiftedToTheOriginMatchesTheDispersionRelation) {
  // One component on a bin of the padded record: its phase at the origin leads the gauge's by k d.
  GaugeRecord gauge;
  gauge.step = 0.5;
  gauge.x = 30.0, gauge.y = -80.0;
  const Eigen::Index n = 1024;  // padded to 2048 bins
  const double w = 2.0 * kPi * 40.0 / (2048 * 0.5);
  gauge.elevation.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) gauge.elevation[k] = std::cos(w * 0.5 * static_cast<double>(k));
  const double heading = 140.0, beta = heading * kPi / 180.0;
  const double kd = core::wave_number(w, std::numeric_limits<double>::infinity(), 9.81) * (30.0 * std::cos(beta) - 80.0 * std::sin(beta));
  const Eigen::VectorXd origin = elevation_at_origin(gauge, heading, 9.81, std::numeric_limits<double>::infinity());
  // Away from the record's ends (the zero padding smears them), eta_0 = cos(w t + k d).
  for (Eigen::Index k = 300; k < 700; k += 37)
    EXPECT_NEAR(origin[k], std::cos(w * 0.5 * static_cast<double>(k) + kd), 0.02) << "sample " << k;
}

TEST(Replay, ReplayOfARepeatMadeByTheStepperGivesTheNoiseLevel) {
  ShipModel ship = linear_fpso();
  ship.damping.quadratic[3] = 1.5e10;  // N m s^2/rad^2: the stepper's nonlinear damping
  const GaugeRecord gauge = wave_group(5);
  const double heading = 160.0;
  const ReplayResult truth = replay_time_domain(ship, gauge, heading);
  // The "measurement": the stepper's motions plus white sensor noise of 5 % of each mode's RMS.
  constexpr double kNoise = 0.05;
  std::mt19937 random(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const ReplayResult replay = replay_time_domain(ship, gauge, heading);
  for (int mode : {2, 3, 4}) {
    const Eigen::VectorXd clean = truth.motions.col(mode);
    const double rms = std::sqrt((clean.array() - clean.mean()).square().mean());
    Eigen::VectorXd measured = clean;
    for (Eigen::Index k = 0; k < measured.size(); ++k) measured[k] += kNoise * rms * normal(random);
    const Misfit m = compare_motion(measured, replay.motions.col(mode), gauge.step);
    // NRMSE = noise / rms(measured) = 0.05 / sqrt(1 + 0.05^2), to the sampling error of 1200 samples.
    EXPECT_NEAR(m.nrmse, kNoise, 0.2 * kNoise) << "mode " << mode + 1;
    EXPECT_NEAR(m.amplitude_ratio, 1.0, 0.01) << "mode " << mode + 1;
    EXPECT_NEAR(m.period_ratio, 1.0, 0.05) << "mode " << mode + 1;
  }
}

TEST(Misfit, ScoresAScaledAndShiftedCopyAsItShould) {
  const Eigen::Index n = 2000;
  Eigen::VectorXd measured(n), simulated(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    measured[k] = std::sin(0.7 * t) + 0.01 * t;  // a drift that detrending removes
    simulated[k] = 1.5 * std::sin(0.7 * t);
  }
  MisfitOptions options;
  options.bands = {{0.5, 0.9}, {1.0, 3.0}};
  const Misfit m = compare_motion(measured, simulated, 0.1, options);
  EXPECT_NEAR(m.amplitude_ratio, 1.5, 0.02);
  EXPECT_NEAR(m.nrmse, 0.5, 0.02);  // rms(0.5 sin) / rms(sin)
  EXPECT_NEAR(m.correlation, 1.0, 1e-3);
  EXPECT_NEAR(m.period_ratio, 1.0, 1e-3);
  ASSERT_EQ(m.bands.size(), 2u);
  EXPECT_NEAR(m.bands[0].amplitude_ratio, 1.5, 0.05);
  EXPECT_GT(m.bands[0].measured_share, 0.95);
}

}  // namespace
}  // namespace hydrobem::experiments
