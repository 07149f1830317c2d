// `hydrobem diagnose` as a user runs it, on a small synthetic experiment of the FPSO
// (tests/data/wamit/07) made by synthesize_experiment: it exits 0, its --json file parses with the
// spec's keys (spec/measured-data.md), its --report folder holds report.md; bad input (a folder
// that does not exist, an unknown cause) exits non-zero with a message naming what is wrong.
// Whether the named cause is the right one is diagnose()'s test, not this one.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "diagnosis/cause.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/apps/cli_runner.hpp"
#include "tests/diagnosis/fpso_synthetic_experiment.hpp"
#include "tests/diagnosis/fpso_ship.hpp"

namespace hydrobem::diagnosis {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::run_hydrobem;
using test::scratch_folder;

// The FPSO experiment with roll damping hidden (fpso_experiment.hpp): 3 repeats of 300 s at 2 Hz
// in a JONSWAP sea of Hs = 3 m, Tp = 11 s, after 100 s of warm-up.
fs::path synthetic_experiment(const fs::path& scratch) {
  SynthesisSpec spec = testing::fpso_hidden_roll_damping_spec("cli", testing::fpso_ship(), 3, 300.0, 2.0);
  spec.waves.spectrum.significant_height = 3.0;
  spec.waves.spectrum.peak_period = 11.0;
  spec.warm_up = 100.0;
  const fs::path folder = scratch / "experiment";
  synthesize_experiment(spec, folder);
  return folder;
}

TEST(DiagnoseCommand, SyntheticExperimentExitsZeroWritingTheSpecJsonAndTheReport) {
  const fs::path scratch = scratch_folder();
  const fs::path folder = synthetic_experiment(scratch);
  const fs::path json = scratch / "diagnosis.json", report = scratch / "report";
  const auto run = run_hydrobem("diagnose \"" + folder.string() + "\" --json \"" + json.string() + "\" --report \"" +
                                    report.string() + "\" --causes viscous_roll_damping,heading_offset --max-causes 1",
                                scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(read_text(json));
  ASSERT_TRUE(j.contains("cause") && j["cause"].is_string());
  EXPECT_NO_THROW(cause_from_string(j["cause"].get<std::string>()));
  EXPECT_EQ(j["baseline"]["metric"], "nrmse");
  for (const char* mode : {"surge", "sway", "heave", "roll", "pitch", "yaw"}) EXPECT_TRUE(j["baseline"]["error"].contains(mode)) << mode;
  // The named cause is one of the findings (or none when there are none).
  const auto& findings = j["findings"];
  if (j["cause"] == "none") {
    EXPECT_TRUE(findings.empty());
  } else {
    EXPECT_TRUE(std::any_of(findings.begin(), findings.end(), [&](const nlohmann::json& f) { return f["cause"] == j["cause"]; }));
  }
  // The two causes asked for, and no other, were tried, in one pass (--max-causes 1).
  ASSERT_EQ(j["candidates"].size(), 2u);
  for (const auto& c : j["candidates"]) {
    EXPECT_EQ(c["pass"], 1);
    EXPECT_TRUE(c["cause"] == "viscous_roll_damping" || c["cause"] == "heading_offset") << c["cause"];
  }
  // What a person reads: the summary names the cause, and the report folder is complete.
  EXPECT_NE(run.out.find("cause: " + j["cause"].get<std::string>()), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(report / "report.md"));
  EXPECT_TRUE(fs::exists(report / "extended_simulation.toml"));
  EXPECT_EQ(nlohmann::json::parse(read_text(report / "diagnosis.json")), j);
}

// [ship] names a run file and states no main dimensions: the suction's moored hull takes those of
// the run file's wetted hull (a 300 x 50 x 20 m barge here, not the FPSO: only where the numbers
// come from is tested), and the report says so with the numbers.
TEST(DiagnoseCommand, SuctionTakesTheMainDimensionsFromTheShipsRunFile) {
  const fs::path scratch = scratch_folder();
  SynthesisSpec spec = testing::fpso_hidden_roll_damping_spec("suction", testing::fpso_ship(), 3, 300.0, 2.0);
  spec.passing_ship = PassingShip{150.0, 24.0, 8.0, 6.0, -150.0, 0.0, 100.0};
  spec.warm_up = 100.0;
  const fs::path folder = scratch / "experiment";
  synthesize_experiment(spec, folder);
  std::string toml = read_text(folder / "experiment.toml");
  const std::size_t ship = toml.find("[ship]");
  ASSERT_NE(ship, std::string::npos);
  ASSERT_EQ(toml.substr(ship, toml.find("\n[", ship) - ship).find("length_m"), std::string::npos)
      << "the synthesized [ship] already states its dimensions";
  toml.replace(ship, 6, "[ship]\nrun = \"ship.toml\"");
  std::ofstream(folder / "experiment.toml") << toml;
  std::ofstream(folder / "ship.toml") << "[mesh]\ngenerator = \"barge\"\npanels = 200\nlength = 300.0\nbeam = 50.0\ndraft = 20.0\n"
                                         "[frequencies]\nunit = \"rad/s\"\nvalues = [0.5]\n[headings]\nvalues = [0.0]\n";
  const fs::path json = scratch / "diagnosis.json";
  const auto run = run_hydrobem("diagnose \"" + folder.string() + "\" --json \"" + json.string() +
                                    "\" --causes passing_ship_suction --max-causes 1 --quiet",
                                scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(read_text(json));
  const auto& warnings = j["warnings"];
  const auto note = std::find_if(warnings.begin(), warnings.end(), [](const nlohmann::json& w) {
    return w.get<std::string>().find("suction: the main dimensions of the moored ship from the wetted hull of its run file") == 0;
  });
  ASSERT_NE(note, warnings.end()) << warnings.dump(1);
  EXPECT_NE(note->get<std::string>().find("L = 300 m, B = 50 m, T = 20 m"), std::string::npos) << *note;
}

TEST(DiagnoseCommand, MissingExperimentFolderExitsNonZeroNamingIt) {
  const fs::path scratch = scratch_folder();
  const fs::path missing = scratch / "no-such-experiment";
  const auto run = run_hydrobem("diagnose \"" + missing.string() + "\" --quiet", scratch);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find(missing.string()), std::string::npos) << run.err;
}

TEST(DiagnoseCommand, UnknownCauseExitsNonZeroNamingTheOptionAndTheKnownCauses) {
  const fs::path scratch = scratch_folder();
  const auto run = run_hydrobem("diagnose \"" + scratch.string() + "\" --causes heading_offset,rogue_wave", scratch);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--causes"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("rogue_wave"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("viscous_roll_damping"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace hydrobem::diagnosis
