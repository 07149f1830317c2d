// Issue 16's first test: an experiment synthesized exactly from the tables (the exact
// synthesizer, diagnosis/exact_synthesis.hpp, sharing no code with the replay), without noise,
// replayed by experiments::replay_frequency_domain with the table's radiation
// (RadiationModel::Table, set explicitly) is within 0.5 % NRMSE in every mode.
//
// The synthesis is a steady state; the replay is the response to the record alone (the zero-
// padded DFT of the finite record), so its ends differ from the steady state for reasons of the
// replay, not of the model: at the start the ship is at rest before the first sample (the roll
// transient's e-folding time 2 (M + A44) / B44 is about 80 s for the FPSO, 150 s for the tanker), and at
// the end the waves after the last sample are missing although the excitation of a 200 m hull
// answers them ahead of time (X(w) relative to the elevation at the origin is not causal over
// about L / c), so 600 s at the start and 100 s at the end of 1800 s records are left out.
// Measured (seed 7, 2 repeats, 1 Hz; the worst repeat, NRMSE after detrending; table radiation):
//            surge    sway     heave    roll     pitch    yaw
//   FPSO     0.0012   0.0016   0.0013   0.0004   0.0006   0.0006
//   tanker   0.0008   0.0034   0.0019   0.0043   0.0007   0.0013
// Forced with every bin instead of the gauge's wave band (FrequencyDomainReplayOptions::
// wave_band_factor = 0), surge and sway were 0.68 and 0.64 (FPSO), 9.7 and 6.6 (tanker, yaw 2.1):
// the record's truncation leaks into bins below the waves where 1 / (w^2 (M + A)) is large and the
// coefficients are held below the table's first frequency; with the band cut sharply, 0.06
// (ringing of the replay's start at the band's edge); faded in over an octave
// (experiments/wave_band.hpp), the numbers above. The state-space fit instead of the tables costs
// the tanker's sharp roll resonance 2.5 % (issue 16: 2-4 %), the FPSO's (2 % of critical stated) 0.3 %.
#include <gtest/gtest.h>

#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "tests/diagnosis/exact_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using experiments::Mode;
using experiments::RadiationModel;

constexpr double kTolerance = 0.005;  // issue 16
constexpr Eigen::Index kSkipStart = 600, kSkipEnd = 100;  // samples at 1 Hz, see the top

using Misfits = Eigen::Matrix<double, 6, 1>;

// The worst NRMSE over the repeats, per mode, on the samples [kSkipStart, N - kSkipEnd).
Misfits replay_misfit(const testing::ExactExperiment& e, RadiationModel radiation) {
  experiments::FrequencyDomainReplayOptions options;
  options.radiation = radiation;  // explicit: the default is being changed
  Misfits worst = Misfits::Zero();
  for (const experiments::Run& run : e.experiment.runs) {
    const experiments::Gauge& gauge = e.experiment.gauge("S1");
    const experiments::GaugeRecord record{run.record.gauge("S1"), run.record.step, gauge.x, gauge.y};
    const experiments::ReplayResult replay = experiments::replay_frequency_domain(e.stated, record, *run.heading_deg, options);
    const Eigen::Index n = static_cast<Eigen::Index>(run.record.samples) - kSkipStart - kSkipEnd;
    for (int mode = 0; mode < 6; ++mode) {
      const Eigen::VectorXd& measured = run.record.motion(experiments::mode_at(mode));
      const double nrmse =
          experiments::compare_motion(measured.segment(kSkipStart, n), replay.motions.col(mode).segment(kSkipStart, n), run.record.step).nrmse;
      worst[mode] = std::max(worst[mode], nrmse);
    }
  }
  return worst;
}

struct Replayed {
  Misfits table, state_space;
};

Replayed replayed(testing::Ship ship) {
  testing::ExactCase c;
  c.ship = ship;
  c.repeats = 2;
  c.duration = 1800.0;
  c.gauge_noise = c.motion_noise = 0.0;
  const testing::ExactExperiment e = testing::exact_experiment(c, "replay_" + testing::to_string(ship));
  Replayed out{replay_misfit(e, RadiationModel::Table), replay_misfit(e, RadiationModel::StateSpace)};
  for (int mode = 0; mode < 6; ++mode) {
    const std::string name = experiments::to_string(experiments::mode_at(mode));
    ::testing::Test::RecordProperty(name + "_table_nrmse", std::to_string(out.table[mode]));
    ::testing::Test::RecordProperty(name + "_state_space_nrmse", std::to_string(out.state_space[mode]));
  }
  return out;
}

void expect_within(const Replayed& r, std::initializer_list<Mode> modes) {
  for (Mode m : modes) {
    const int mode = experiments::index(m);
    EXPECT_LT(r.table[mode], kTolerance) << to_string(m) << " (state space: " << r.state_space[mode] << ")";
    // The state-space fit's 2-4 % in B (its own warnings) moves the motions by a few %: recorded,
    // bounded only against a different answer.
    EXPECT_LT(r.state_space[mode], 0.2) << to_string(m);
  }
}

TEST(ExactReplay, TankerSynthesizedFromItsTablesReplaysWithinHalfAPercentInEveryMode) {
  expect_within(replayed(testing::Ship::Tanker), {Mode::Surge, Mode::Sway, Mode::Heave, Mode::Roll, Mode::Pitch, Mode::Yaw});
}

TEST(ExactReplay, FpsoSynthesizedFromItsTablesReplaysWithinHalfAPercentInEveryMode) {
  expect_within(replayed(testing::Ship::Fpso), {Mode::Surge, Mode::Sway, Mode::Heave, Mode::Roll, Mode::Pitch, Mode::Yaw});
}

}  // namespace
}  // namespace hydrobem::diagnosis
