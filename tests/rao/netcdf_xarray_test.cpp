// Our NetCDF dataset as the Python tools see it: opened with xarray (the Debian packages
// python3-xarray and python3-netcdf4, which scripts/setup.sh installs) and read the way WEC-Sim's
// BEMIO reads a Capytaine file (tests/rao/read_like_bemio.py). The numbers xarray gives back must
// be the database's, with Capytaine's e^{-iwt} sign of the imaginary parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "python_reader.hpp"
#include "rao/netcdf_dataset.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;

// Values pass through text as repr() of doubles: exact; allow the last place for safety.
constexpr double kRelativeTolerance = 1e-14;

bool xarray_available() { return test_python::available("xarray, netCDF4"); }

// The hemisphere's WAMIT tables (with their .8 and .9 mean drift) written as our dataset and read
// back by tests/rao/read_like_bemio.py.
nlohmann::json hemisphere_read_like_bemio(HydroDatabase& db) {
  const fs::path data = fs::path(HYDROBEM_TEST_DATA);
  db = read_wamit_tables(data / "wamit/01_hemisphere_R1_deep_quarter/sphere",
                         {1025.0, 9.80665, 1.0});
  // One file per test: CTest runs the tests of this file in parallel processes.
  const fs::path file = fs::temp_directory_path() /
                        ("hydrobem_netcdf_xarray_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + ".nc");
  write_netcdf(db, file);
  const std::string out =
      test_python::run(data.parent_path() / "rao" / "read_like_bemio.py", file.string());
  fs::remove(file);
  EXPECT_FALSE(out.empty()) << "the Python reader printed nothing";
  return nlohmann::json::parse(out);
}

void expect_near(double got, double want) {
  EXPECT_NEAR(got, want, kRelativeTolerance * std::max(1.0, std::abs(want)));
}

TEST(NetcdfXarray, HemisphereDatasetOpensInXarrayWithEveryVariableBemioNeedsAndTheSameNumbers) {
  if (!xarray_available()) GTEST_SKIP() << "python3-xarray / python3-netcdf4 not installed";
  HydroDatabase db;
  const auto json = hemisphere_read_like_bemio(db);

  EXPECT_TRUE(json["missing"].empty()) << json["missing"].dump();
  EXPECT_EQ(json["complex"], (nlohmann::json{"re", "im"}));
  EXPECT_EQ(json["added_mass_dims"], (nlohmann::json{"omega", "radiating_dof", "influenced_dof"}));
  EXPECT_EQ(json["dofs"], (nlohmann::json{"surge", "sway", "heave", "roll", "pitch", "yaw"}));
  EXPECT_DOUBLE_EQ(json["rho"].get<double>(), db.rho);
  EXPECT_EQ(json["water_depth"], "inf");  // deep water, stored as Capytaine stores it
  ASSERT_EQ(json["omega"].size(), db.omega.size());
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    expect_near(json["omega"][k].get<double>(), db.omega[k]);
    expect_near(json["a33"][k].get<double>(), db.added_mass[k](2, 2));
    expect_near(json["b11"][k].get<double>(), db.damping[k](0, 0));
    // Capytaine's time factor e^{-iwt}: the complex conjugate of ours.
    expect_near(json["x3_re"][k].get<double>(), db.excitation[k](2, 0).real());
    expect_near(json["x3_im"][k].get<double>(), -db.excitation[k](2, 0).imag());
  }
}

TEST(NetcdfXarray, MeanDriftOfTheHemisphereOpensInXarrayAlongOmegaHeadingAndMode) {
  if (!xarray_available()) GTEST_SKIP() << "python3-xarray / python3-netcdf4 not installed";
  HydroDatabase db;
  const auto json = hemisphere_read_like_bemio(db);
  ASSERT_FALSE(db.mean_drift_far_field.empty());
  ASSERT_FALSE(db.mean_drift_near_field.empty());
  const std::pair<const char*, const std::vector<Eigen::MatrixXd>*> tables[] = {
      {"mean_drift_far_field", &db.mean_drift_far_field},
      {"mean_drift_near_field", &db.mean_drift_near_field}};
  for (const auto& [name, table] : tables) {
    const auto& drift = json["drift"][name];
    ASSERT_TRUE(drift.is_object()) << name << " is not in the dataset";
    EXPECT_EQ(drift["dims"], (nlohmann::json{"omega", "wave_direction", "influenced_dof"}));
    ASSERT_EQ(drift["surge"].size(), db.omega.size());
    for (std::size_t k = 0; k < db.omega.size(); ++k) {
      // Real mean forces, no conjugation: the same numbers as the database's.
      expect_near(drift["surge"][k].get<double>(), (*table)[k](0, 0));
      expect_near(drift["heave"][k].get<double>(), (*table)[k](2, 0));
    }
  }
}

}  // namespace
}  // namespace hydrobem::rao
