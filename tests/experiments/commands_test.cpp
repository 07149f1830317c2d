// The commands as a user runs them, on a synthetic experiment folder of the FPSO
// (tests/data/wamit/07): two wave-group repeats made by the frequency-domain replay of a known
// model plus sensor noise. replay must reproduce them to the noise level and rao-from-records
// must write its tables and plots; a broken record is refused naming file, line and column.
// (calibrate's numerics are tested in calibration_test.cpp; its stepper fits are too slow to
// repeat here within the test budget.)
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/calibration.hpp"
#include "experiments/ship_model.hpp"
#include "experiments/replay.hpp"
#include "tests/experiments/fpso_model.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMotionNoise = 0.03;     // of each mode's RMS

// Runs `hydrobem ARGS` and returns its stdout; the test fails on a non-zero exit.
std::string run_hydrobem(const std::string& arguments) {
  const std::string command = std::string(HYDROBEM_BINARY) + " " + arguments;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return "";
  }
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

class SyntheticExperiment : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest runs this fixture's tests in parallel processes.
    root_ = std::filesystem::temp_directory_path() /
            ("hydrobem_experiments_commands_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "decay");
    std::filesystem::create_directories(root_ / "runs");
    std::ofstream(root_ / "experiment.toml") << testing::valid_experiment_toml() << "\n[[runs]]\nfile = \"runs/T02.csv\"\nheading_deg = 140.0\n";
    // The model experiment.toml states (mass 9.0e7 kg, radii 16.3, 54, 54 m), with roll damping.
    ShipModel ship = testing::fpso_ship();
    ship.mass.mass = 9.0e7;
    ship.damping.linear[3] = 6e8;
    std::mt19937 random(17);
    std::normal_distribution<double> normal(0.0, 1.0);
    {
      const DecaySimulation d = simulate_decay(ship, Mode::Roll, 10.0 * kPi / 180.0, 0.5, 480, 0.0, 10);
      std::ofstream csv(root_ / "decay" / "roll_01.csv");
      csv << "t_s,roll_deg\n";
      for (std::size_t k = 0; k < d.values.size(); ++k) csv << d.time[k] << ',' << (d.values[k] + 2e-4 * normal(random)) * 180.0 / kPi << '\n';
    }
    for (const char* name : {"T01", "T02"}) {
      GaugeRecord gauge;
      gauge.step = 0.5, gauge.x = 0.0, gauge.y = -80.0;
      gauge.elevation = Eigen::VectorXd::Zero(1200);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (int c = 0; c < 40; ++c) {
        const double w = 0.3 + 0.9 * unit(random), phase = 2.0 * kPi * unit(random);
        for (Eigen::Index k = 0; k < gauge.elevation.size(); ++k) {
          const double t = 0.5 * static_cast<double>(k);
          gauge.elevation[k] += 0.3 * std::exp(-std::pow((t - 300.0) / 80.0, 2)) * std::cos(w * t + phase);
        }
      }
      const ReplayResult r = replay_frequency_domain(ship, gauge, 140.0);
      std::ofstream csv(root_ / "runs" / (std::string(name) + ".csv"));
      csv << "t_s,S1_m,heave_m,roll_deg,pitch_deg\n";
      Eigen::Vector3d rms;
      for (int i = 0; i < 3; ++i) rms[i] = std::sqrt(r.motions.col(2 + i).squaredNorm() / 1200.0);
      for (Eigen::Index k = 0; k < 1200; ++k) {
        csv << 0.5 * static_cast<double>(k) << ',' << gauge.elevation[k];
        for (int i = 0; i < 3; ++i)
          csv << ',' << (r.motions(k, 2 + i) + kMotionNoise * rms[i] * normal(random)) * (i > 0 ? 180.0 / kPi : 1.0);
        csv << '\n';
      }
    }
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_;
};

TEST_F(SyntheticExperiment, ReplayReproducesTheRepeatsToTheNoiseAndRaosAreWritten) {
  // replay uses the experiment's model, without the roll damping the records were made with:
  // heave and pitch hardly feel it and must sit at the noise level.
  const nlohmann::json replay = nlohmann::json::parse(run_hydrobem("replay " + root_.string() + " --method frequency --json"));
  ASSERT_EQ(replay["runs"].size(), 2u);
  for (const auto& run : replay["runs"])
    for (const char* mode : {"heave", "pitch"}) {
      EXPECT_LT(run["modes"][mode]["nrmse"].get<double>(), 2.0 * kMotionNoise) << run["file"] << " " << mode;
      EXPECT_GT(run["modes"][mode]["correlation"].get<double>(), 0.99) << run["file"] << " " << mode;
    }
  const std::filesystem::path results = root_ / "results";
  for (const char* file : {"misfit.csv", "replay_T01.csv", "replay_T01.svg", "replay_T02.svg"})
    EXPECT_TRUE(std::filesystem::exists(results / file)) << file;

  const nlohmann::json raos = nlohmann::json::parse(run_hydrobem("rao-from-records " + root_.string() + " --json --heading-range 10"));
  EXPECT_EQ(raos["modes"]["roll"]["segments"].get<int>(), 16);
  for (const char* file : {"rao_h1_roll.csv", "rao_peaks_roll.csv", "rao_roll.svg", "rao_pitch.svg", "rao_heave.svg"})
    EXPECT_TRUE(std::filesystem::exists(results / file)) << file;
}

TEST_F(SyntheticExperiment, CalibrateRefusesABrokenFolderWithFileLineAndColumn) {
  std::ofstream(root_ / "decay" / "roll_01.csv") << "t_s,roll_deg\n0.0,1.0\n0.5,abc\n";
  const std::string command = std::string(HYDROBEM_BINARY) + " calibrate " + root_.string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  EXPECT_NE(pclose(pipe), 0);
  EXPECT_NE(out.find("roll_01.csv:3: column 2 (roll_deg)"), std::string::npos) << out;
}

}  // namespace
}  // namespace hydrobem::experiments
