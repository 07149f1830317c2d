// `--band-edges` of `hydrobem replay` and `hydrobem rao-from-records` as a user gives it: good
// edges put each band's numbers into the JSON and the CSV files, over the frequencies (Hz) of
// that band only; bad edges (descending, negative, a single edge) are refused before any work,
// naming the option and the value.
//
// The record (the FPSO of tests/data/wamit/07, 1200 samples at 0.5 s: bins every 1/600 Hz) has
// its motions on two exact DFT bins, 0.05 Hz and 0.15 Hz, amplitudes 1.0 and 0.5 deg in roll: the
// band 0-0.1 Hz holds 1 / (1 + 0.5^2) = 0.8 of roll's variance, and a band read in rad/s
// instead of Hz would hold none of it.
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"
#include "tests/experiments/folder_fixture.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLowHz = 0.05, kHighHz = 0.15;      // the record's two frequencies, on bins 30 and 90
constexpr double kRollLowDeg = 1.0, kRollHighDeg = 0.5;
// The misfit's bands are of the detrended record: removing a line changes a whole number of
// cycles by a few 1e-4 of its variance.
constexpr double kShareTolerance = 2e-3;
// The spectra take the DFT of the record with its mean removed: exact on a bin, to the file's
// 8 significant digits.
constexpr double kAmplitudeTolerance = 1e-7;

class BandEdgesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ostringstream csv;
    csv.precision(12);
    csv << "t_s,S1_m,heave_m,roll_deg,pitch_deg\n";
    for (int k = 0; k < 1200; ++k) {
      const double t = 0.5 * k, low = 2.0 * kPi * kLowHz * t, high = 2.0 * kPi * kHighHz * t;
      csv << t << ',' << 0.5 * std::cos(low) + 0.25 * std::cos(high) << ',' << 0.2 * std::cos(low) + 0.05 * std::cos(high) << ','
          << kRollLowDeg * std::sin(low) + kRollHighDeg * std::sin(high) << ',' << 0.3 * std::sin(low) + 0.1 * std::sin(high) << '\n';
    }
    folder_.write("runs/T01.csv", csv.str());
  }

  std::string experiment() const { return "\"" + folder_.path().string() + "\""; }
  std::string output() const { return "\"" + (folder_.path() / "out").string() + "\""; }

  testing::ExperimentFolder folder_;
};

// The rows (f_Hz, amplitude) of one run in a spectrum_<channel>.csv (run,f,amplitude).
std::vector<std::pair<double, double>> spectrum_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("run,", 0) == 0) continue;
    std::istringstream fields(line);
    std::string run, f, a;
    std::getline(fields, run, ',');
    std::getline(fields, f, ',');
    std::getline(fields, a, ',');
    rows.emplace_back(std::stod(f), std::stod(a));
  }
  return rows;
}

TEST_F(BandEdgesCli, ReplayReportsEveryBandWithTheShareOfItsOwnFrequencies) {
  const auto scratch = hydrobem::test::scratch_folder();
  const auto r = hydrobem::test::run_hydrobem(
      "replay " + experiment() + " --method frequency --band-edges 0,0.1,1.5 --json -o " + output(), scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  ASSERT_EQ(summary["runs"].size(), 1u);
  const auto& bands = summary["runs"][0]["modes"]["roll"]["bands"];
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_NEAR(bands[0]["f_min_hz"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(bands[0]["f_max_hz"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(bands[1]["f_min_hz"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(bands[1]["f_max_hz"].get<double>(), 1.5, 1e-12);
  const double low_share = 1.0 / (1.0 + std::pow(kRollHighDeg / kRollLowDeg, 2));
  EXPECT_NEAR(bands[0]["measured_share"].get<double>(), low_share, kShareTolerance);
  EXPECT_NEAR(bands[1]["measured_share"].get<double>(), 1.0 - low_share, kShareTolerance);

  const std::string table = hydrobem::test::read_text(folder_.path() / "out" / "misfit.csv");
  EXPECT_NE(table.find("band1 = 0-0.1 Hz; band2 = 0.1-1.5 Hz;"), std::string::npos) << table.substr(0, 300);
  EXPECT_NE(table.find(",band2_residual,band2_amplitude_ratio,band2_measured_share\n"), std::string::npos) << table.substr(0, 300);
  EXPECT_EQ(table.find("band3"), std::string::npos);
}

TEST_F(BandEdgesCli, RaoFromRecordsSpectraHoldTheBinsOfTheGivenBandsOnly) {
  const auto scratch = hydrobem::test::scratch_folder();
  const auto r = hydrobem::test::run_hydrobem(
      "rao-from-records " + experiment() + " --band-edges 0.1,0.2 --quiet -o " + output(), scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = spectrum_rows(folder_.path() / "out" / "spectrum_roll.csv");
  ASSERT_FALSE(rows.empty());
  double largest = 0.0, at = 0.0;
  for (const auto& [f, a] : rows) {
    EXPECT_GE(f, 0.1 - 1e-9);
    EXPECT_LE(f, 0.2 + 1e-9);
    if (a > largest) largest = a, at = f;
  }
  EXPECT_NEAR(at, kHighHz, 1e-9);
  EXPECT_NEAR(largest, kRollHighDeg, kAmplitudeTolerance);
  EXPECT_TRUE(std::filesystem::exists(folder_.path() / "out" / "spectrum_roll.svg"));
}

TEST_F(BandEdgesCli, BadEdgesAreRefusedNamingTheOptionAndTheValue) {
  struct Case {
    std::string edges, message;
  };
  const Case cases[] = {{"1.5,0", "--band-edges: value 0: the edges must ascend, and it follows 1.5"},
                        {"-1,1.5", "--band-edges: value -1: an edge must be a frequency >= 0 Hz"},
                        {"1.5", "--band-edges: value 1.5: give at least two edges"}};
  const auto scratch = hydrobem::test::scratch_folder();
  for (const char* command : {"replay", "rao-from-records"})
    for (const Case& c : cases) {
      const auto r = hydrobem::test::run_hydrobem(std::string(command) + " " + experiment() + " --band-edges=" + c.edges + " -o " + output(),
                                                  scratch);
      EXPECT_EQ(r.exit_code, 1) << command << " " << c.edges << ": " << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << command << " " << c.edges << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(folder_.path() / "out")) << command << " " << c.edges << " wrote files";
    }
}

}  // namespace
}  // namespace hydrobem::experiments
