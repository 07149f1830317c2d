// The seed's Figures 6-7: every run replayed at its heading and at heading -+ spread (240, 250,
// 260 deg in the seed), each compared with the measured motions, per frequency band
// (experiments/replay_workflow.hpp). On the FPSO of tests/data/wamit/07: the "measured" motions
// are the model's own frequency-domain replay at 150 deg, so the replay at 150 deg must match to
// rounding and the spread headings must not.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "experiments/replay_workflow.hpp"
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
// The same linear replay twice: equal to rounding (FFT of 2048 bins, one complex solve per bin).
constexpr double kSameReplay = 1e-9;
// Roll and pitch of the FPSO change by more than this between 140, 150 and 160 deg.
constexpr double kHeadingSensitivity = 0.02;

// A wave group seen at a gauge 80 m to starboard, quiet at both ends: 30 components, 0.3 to
// 1.2 rad/s (as tests/experiments/replay_test.cpp).
Eigen::VectorXd wave_group() {
  const Eigen::Index n = 1200;
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < 30; ++c) {
    const double w = 0.3 + 0.03 * c, phase = 2.4 * c;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = 0.5 * static_cast<double>(k);
      eta[k] += 0.3 * std::exp(-std::pow((t - 300.0) / 80.0, 2)) * std::cos(w * t + phase);
    }
  }
  return eta;
}

struct MeasuredFpso {
  ShipModel ship = testing::fpso_ship();
  Experiment experiment;
};

MeasuredFpso measured_at_150_deg() {
  MeasuredFpso m;
  m.ship.damping.linear[3] = 6e8;  // N m s/rad: about 2 % of critical in roll
  m.experiment.folder = "fpso";
  m.experiment.gauges = {{"S1", 0.0, -80.0}};
  Run run;
  run.heading_deg = 150.0;
  Record& r = run.record;
  r.file = "runs/T01.csv";
  r.step = 0.5;
  r.gauges["S1"] = wave_group();
  r.samples = static_cast<std::size_t>(r.gauges["S1"].size());
  const ReplayResult truth = replay_frequency_domain(m.ship, GaugeRecord{r.gauges["S1"], r.step, 0.0, -80.0}, 150.0);
  for (Mode mode : {Mode::Roll, Mode::Pitch}) r.motions[index(mode)] = truth.motions.col(index(mode));
  m.experiment.runs.push_back(std::move(run));
  return m;
}

ReplayWorkflowOptions spread_in_two_bands() {
  ReplayWorkflowOptions options;
  options.method = ReplayMethod::FrequencyDomain;
  options.heading_spread_deg = 10.0;
  // Below and above 0.6 rad/s, up to the record's Nyquist frequency (2 pi rad/s at 0.5 s).
  options.misfit.bands = {{0.0, 0.6}, {0.6, 2.0 * kPi}};
  return options;
}

TEST(SeedReplay, ComparesTheMeasuredMotionsWithTheReplayAtEachHeadingOfTheSpread) {
  const MeasuredFpso m = measured_at_150_deg();
  const RunReplay r = replay_run(m.ship, m.experiment, m.experiment.runs.front(), spread_in_two_bands());
  ASSERT_EQ(r.misfits.size(), 2u);
  ASSERT_EQ(r.spread.size(), 2u);
  EXPECT_DOUBLE_EQ(r.spread[0].heading_deg, 140.0);
  EXPECT_DOUBLE_EQ(r.spread[1].heading_deg, 160.0);
  for (const ModeMisfit& mm : r.misfits) {
    EXPECT_LT(mm.misfit.nrmse, kSameReplay) << to_string(mm.mode);
    EXPECT_NEAR(mm.misfit.amplitude_ratio, 1.0, kSameReplay) << to_string(mm.mode);
  }
  for (const HeadingReplay& h : r.spread) {
    ASSERT_EQ(h.misfits.size(), 2u);
    for (const ModeMisfit& mm : h.misfits) EXPECT_GT(mm.misfit.nrmse, kHeadingSensitivity) << to_string(mm.mode) << " at " << h.heading_deg;
  }
}

TEST(SeedReplay, SplitsTheMeasuredVarianceOverTheBands) {
  const MeasuredFpso m = measured_at_150_deg();
  const RunReplay r = replay_run(m.ship, m.experiment, m.experiment.runs.front(), spread_in_two_bands());
  for (const HeadingReplay& h : r.spread)
    for (const ModeMisfit& mm : h.misfits) {
      ASSERT_EQ(mm.misfit.bands.size(), 2u);
      // The bands cover every bin above DC: their shares add up to the whole measured variance
      // (Parseval), and the squared band residuals weighted by the shares to the NRMSE squared.
      double share = 0.0, nrmse2 = 0.0;
      for (const BandMisfit& b : mm.misfit.bands) {
        share += b.measured_share;
        nrmse2 += b.measured_share * b.residual * b.residual;
      }
      EXPECT_NEAR(share, 1.0, 1e-6) << to_string(mm.mode);
      EXPECT_NEAR(std::sqrt(nrmse2), mm.misfit.nrmse, 1e-3 * mm.misfit.nrmse) << to_string(mm.mode);
    }
}

TEST(SeedReplay, WritesARowPerHeadingAndTheBandColumnsIntoTheMisfitTable) {
  const MeasuredFpso m = measured_at_150_deg();
  const std::vector<RunReplay> replays{replay_run(m.ship, m.experiment, m.experiment.runs.front(), spread_in_two_bands())};
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "hydrobem_seed_replay_test";
  std::filesystem::remove_all(folder);
  write_replays(replays, m.experiment, folder);
  std::ifstream in(folder / "misfit.csv");
  std::string comment, header, line;
  std::getline(in, comment);
  EXPECT_NE(comment.find("band1 = 0-0.0954"), std::string::npos) << comment;
  std::getline(in, header);
  EXPECT_NE(header.find(",band2_residual,band2_amplitude_ratio,band2_measured_share"), std::string::npos) << header;
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 6u);  // roll and pitch at 150, 140 and 160 deg
  for (const std::string expected : {"T01,S1,roll,150,", "T01,S1,pitch,150,", "T01,S1,roll,140,", "T01,S1,pitch,160,"}) {
    bool found = false;
    for (const std::string& row : rows) found = found || row.rfind(expected, 0) == 0;
    EXPECT_TRUE(found) << expected;
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace hydrobem::experiments
