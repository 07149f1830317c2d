// `hydrobem solve` with the mean drift switched on and field points: the database gets both
// drift tables, and the run writes WAMIT's .8 and .9 and the field-point CSV.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run/run_file.hpp"
#include "run/run_pipeline.hpp"
#include "core/error.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

TEST(DriftRun, DriftSwitchAndFieldPointsFillTheDatabaseAndWriteTheirFiles) {
  const auto folder = scratch_folder();
  const auto path = folder / "drift.toml";
  std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = 400\n"
                         "[frequencies]\nunit = \"rad/s\"\nvalues = [3.0, 3.4]\n"
                         "[headings]\nvalues = [0.0, 45.0]\n"
                         "[mass]\ngyration_radii = [0.4, 0.4, 0.4]\n"
                         "[solver]\ndrift = true\nlimits = false\n"
                         "[field_points]\npoints = [[4.0, 0.0, 0.0], [0.0, -3.0, -0.5]]\n"
                         "[output]\nformats = [\"wamit\", \"csv\"]\n";
  const run::RunSpec spec = run::read_run_file(path);
  ASSERT_TRUE(spec.mean_drift);
  ASSERT_EQ(spec.field_points.size(), 2u);
  const run::RunResult result = run::run_case(spec);
  const rao::HydroDatabase& db = result.database;
  ASSERT_EQ(db.mean_drift_far_field.size(), 2u);
  ASSERT_EQ(db.mean_drift_near_field.size(), 2u);
  // The free hemisphere in head seas near the drift peak (K R = 0.9, 1.2): near and far surge
  // drift agree (400 panels: within 10%; at K R <= 0.6, where the drift is small, the free body's
  // two differ by up to 15%, as WAMIT's .8 and .9 do); the far field's heave is left 0.
  constexpr double kCoarseMeshTolerance = 0.10;
  for (std::size_t k = 0; k < 2; ++k) {
    const double far = db.mean_drift_far_field[k](0, 0), near = db.mean_drift_near_field[k](0, 0);
    EXPECT_GT(far, 0.0);
    EXPECT_NEAR(near, far, kCoarseMeshTolerance * far) << "omega " << db.omega[k];
    EXPECT_EQ(db.mean_drift_far_field[k](2, 0), 0.0);
  }
  ASSERT_EQ(result.field_points.pressure.size(), 2u);
  EXPECT_EQ(result.field_points.pressure[0].rows(), 2);
  EXPECT_EQ(result.field_points.pressure[0].cols(), 2);
  const auto files = run::write_outputs(spec, result);
  const auto prefix = spec.output_folder / spec.output_prefix;
  for (const char* suffix : {".8", ".9", "_field_points.csv"}) {
    const std::filesystem::path file(prefix.string() + suffix);
    EXPECT_TRUE(std::filesystem::is_regular_file(file)) << file;
    EXPECT_NE(std::find(files.begin(), files.end(), file), files.end()) << file;
  }
  std::ifstream csv(prefix.string() + "_field_points.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("omega_rad_s,heading_deg,x_m,y_m,z_m,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 2 * 2 * 2);  // frequencies x headings x points
}

TEST(DriftRun, FieldPointAboveTheWaterIsRejectedNamingItsLine) {
  const auto folder = scratch_folder();
  const auto path = folder / "bad.toml";
  std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = 64\n"
                         "[frequencies]\nunit = \"rad/s\"\nvalues = [1.0]\n"
                         "[headings]\nvalues = [0.0]\n"
                         "[field_points]\npoints = [\n  [1.0, 0.0, 0.0],\n  [2.0, 0.0, 0.5],\n]\n";
  try {
    run::read_run_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.toml:12: field_points.points"), std::string::npos) << message;
    EXPECT_NE(message.find("z <= 0"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace hydrobem::test
