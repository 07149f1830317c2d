// The WAMIT input set route as WAMIT reads it: the old POT layout (IALTPOT = 1) given directly
// takes its geometry file from fnames.wam; the .frc's IOPTN switches decide what is computed and
// written (WAMIT User Manual v7, secs. 4.2, 4.3, 4.8).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "rao/wamit_inputs.hpp"
#include "rao/wamit_reader.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

namespace fs = std::filesystem;

// WAMIT's 7 printed digits (see solve_command_test.cpp).
constexpr double kWamitDigits = 2e-6;

const fs::path kSphereGdf = test_data("wamit/01_hemisphere_R1_deep_quarter/sphere.GDF");

// The hemisphere of tests/data/runs/sphere_two_frequencies.pot in the old one-body POT layout
// (WAMIT v6 manual sec. 4.2: ISOR, IRR, HBOT + XBODY, IQUAD ILOG IDIAG, IRAD IDIFF, IMODE, NPER,
// PER, NBETA, BETA), its .gdf under another name that only fnames.wam gives.
fs::path write_old_layout_case(const fs::path& folder, bool with_fnames) {
  fs::copy_file(kSphereGdf, folder / "hemi.gdf");
  std::ofstream(folder / "old.pot") << "old.pot  hemisphere R = 1, old one-body layout\n"
                                       "0  ISOR\n0  IRR\n-1.0 0.0 0.0 0.0 0.0  HBOT XBODY\n"
                                       "0 1 0  IQUAD ILOG IDIAG\n1 1  IRAD IDIFF\n"
                                       "1 1 1 1 1 1  IMODE\n2  NPER\n1.0 2.0\n2  NBETA\n0.0 45.0\n";
  std::ofstream(folder / "old.cfg") << "IALTPOT=1\nIPERIN=2\nILOG=1\nNUMHDR=1\n";
  fs::copy_file(test_data("runs/sphere_two_frequencies.frc"), folder / "old.frc");
  if (with_fnames) std::ofstream(folder / "fnames.wam") << "old.cfg\nold.pot\nold.frc\nhemi.gdf\n";
  return folder / "old.pot";
}

CommandResult solve(const fs::path& input, const fs::path& out) {
  return run_hydrobem("solve --quiet \"" + input.string() + "\" -o \"" + out.string() + "\"",
                      out.parent_path());
}

TEST(WamitRoute, OldPotLayoutGivenDirectlyTakesItsGdfFromFnamesWamBesideIt) {
  const auto folder = scratch_folder();
  const fs::path pot = write_old_layout_case(folder, true);
  const rao::WamitInputSet set = rao::read_wamit_input_set(pot);
  ASSERT_EQ(set.pot.bodies.size(), 1u);
  EXPECT_EQ(fs::path(set.pot.bodies[0].gdf).filename(), "hemi.gdf");

  const CommandResult old_run = solve(pot, folder / "old_out");
  ASSERT_EQ(old_run.exit_code, 0) << old_run.err;
  const CommandResult standard =
      solve(test_data("runs/sphere_two_frequencies.pot"), folder / "std_out");
  ASSERT_EQ(standard.exit_code, 0) << standard.err;
  const rao::WamitScaling scaling{1025.0, 9.80665, 1.0};
  const rao::HydroDatabase a =
      rao::read_wamit_tables(folder / "std_out/sphere_two_frequencies", scaling);
  const rao::HydroDatabase b = rao::read_wamit_tables(folder / "old_out/old", scaling);
  ASSERT_EQ(b.frequency_count(), 2u);
  for (std::size_t f = 0; f < 2; ++f) {
    const double sa = a.added_mass[f].cwiseAbs().maxCoeff(),
                 sx = a.excitation[f].cwiseAbs().maxCoeff();
    EXPECT_LE((b.added_mass[f] - a.added_mass[f]).cwiseAbs().maxCoeff(), kWamitDigits * sa);
    EXPECT_LE((b.excitation[f] - a.excitation[f]).cwiseAbs().maxCoeff(), kWamitDigits * sx);
  }
}

TEST(WamitRoute, OldPotLayoutWithoutAGdfNameIsAnErrorNamingThePotNeverAnEmptyFile) {
  const auto folder = scratch_folder();
  const fs::path pot = write_old_layout_case(folder, false);
  const CommandResult r = solve(pot, folder / "out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("old.pot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fnames.wam"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(folder / "out/old.1"));
  // A fnames.wam that lists no .gdf is named itself.
  std::ofstream(folder / "fnames.wam") << "old.cfg\nold.pot\nold.frc\n";
  const CommandResult listed = solve(pot, folder / "out");
  EXPECT_EQ(listed.exit_code, 1);
  EXPECT_NE(listed.err.find("fnames.wam"), std::string::npos) << listed.err;
  EXPECT_NE(listed.err.find("names no .gdf"), std::string::npos) << listed.err;
}

// The hemisphere of sphere_two_frequencies.pot with the .frc `frc` (IALTFRC = 1).
fs::path write_frc_case(const fs::path& folder, const std::string& frc) {
  for (const char* ext : {".pot", ".cfg"}) {
    fs::copy_file(test_data(std::string("runs/sphere_two_frequencies") + ext),
                  folder / (std::string("s") + ext));
  }
  fs::copy_file(test_data("runs/sphere.gdf"), folder / "sphere.gdf");
  std::ofstream(folder / "s.frc") << frc;
  return folder / "s.pot";
}

TEST(WamitRoute, NoMotionsAskedAndNoRadiiGivenWritesTheTablesAndStopsThere) {
  // IOPTN(4) = 0 and every radius of gyration 0: no inertia in roll, pitch and yaw, so the
  // equations of motion are singular; WAMIT writes .1 and .3 and stops, and so do we.
  const auto folder = scratch_folder();
  const fs::path pot = write_frc_case(folder,
                                      "no motions\n1 0 1 0 0 0 0 0 0  IOPTN\n0.0\n"
                                      "0 0 0\n0 0 0\n0 0 0\n0\n0\n");
  const CommandResult r = solve(pot, folder / "out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("singular"), std::string::npos) << r.err;
  const CommandResult summary = run_hydrobem(
      "solve --json \"" + pot.string() + "\" -o \"" + (folder / "out").string() + "\"", folder);
  EXPECT_NE(summary.out.find("\"rao\": \"not computed (IOPTN(4) = 0)\""), std::string::npos)
      << summary.out;
  EXPECT_TRUE(fs::exists(folder / "out/s.1"));
  EXPECT_TRUE(fs::exists(folder / "out/s.3"));
  EXPECT_TRUE(fs::exists(folder / "out/s.hst"));
  EXPECT_FALSE(fs::exists(folder / "out/s.2"));  // IOPTN(2) = 0
  EXPECT_FALSE(fs::exists(folder / "out/s.4"));
  EXPECT_FALSE(fs::exists(folder / "out/s_rao.csv"));
}

TEST(WamitRoute, EachSwitchLeavesItsOutputOut) {
  // .1 off, .2 on, .3 off, motions on (radii 0.4): .2 and .4 only among the tables.
  const auto folder = scratch_folder();
  const fs::path pot = write_frc_case(folder,
                                      "switches\n0 1 0 1 0 0 0 0 0  IOPTN\n0.0\n"
                                      "0.4 0 0\n0 0.4 0\n0 0 0.4\n0\n0\n");
  const CommandResult r = solve(pot, folder / "out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(folder / "out/s.1"));
  EXPECT_TRUE(fs::exists(folder / "out/s.2"));
  EXPECT_FALSE(fs::exists(folder / "out/s.3"));
  EXPECT_FALSE(fs::exists(folder / "out/s.3fk"));
  EXPECT_TRUE(fs::exists(folder / "out/s.4"));
}

}  // namespace
}  // namespace hydrobem::test
