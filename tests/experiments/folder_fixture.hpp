#pragma once
// A small experiment folder written by a test into its own temporary directory: a valid one by
// default, which a test then breaks one rule at a time.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/input_error_of.hpp"

namespace hydrobem::experiments::testing {

inline const std::filesystem::path kTestData(HYDROBEM_TEST_DATA);
inline const std::filesystem::path kFpsoTables = kTestData / "wamit" / "07_fpso_ship_higherorder_deep" / "fpso";

inline std::string valid_experiment_toml() {
  return "name = \"synthetic\"\n"
         "water_depth_m = \"infinite\"\n"
         "density_kg_m3 = 1025.0\n"
         "gravity_m_s2 = 9.80665\n"
         "\n"
         "[ship]\n"
         "tables = \"" + kFpsoTables.string() + "\"\n"
         "mass_kg = 9.0e7\n"
         "cog_m = [0.0, 0.0, -1.0]\n"
         "gyration_radii_m = [16.3, 54.0, 54.0]\n"
         "\n"
         "[[gauges]]\n"
         "name = \"S1\"\n"
         "x_m = 0.0\n"
         "y_m = -80.0\n"
         "\n"
         "[[decay]]\n"
         "file = \"decay/roll_01.csv\"\n"
         "mode = \"roll\"\n"
         "\n"
         "[[runs]]\n"
         "file = \"runs/T01.csv\"\n"
         "heading_deg = 140.0\n";
}

inline std::string valid_decay_csv() {
  return "# roll decay, released at 5 degrees\n"
         "t_s,roll_deg\n"
         "0.0,5.0\n"
         "0.5,4.0\n"
         "1.0,2.0\n"
         "1.5,0.0\n"
         "2.0,-2.0\n";
}

inline std::string valid_run_csv() {
  return "t_s,S1_m,heave_m,roll_deg,pitch_deg\n"
         "0.00,0.10,0.01,1.0,0.5\n"
         "0.25,0.05,0.02,2.0,0.4\n"
         "0.50,-0.02,0.00,0.0,0.3\n"
         "0.75,-0.08,-0.01,-1.0,0.2\n";
}

// A folder per test: <tmp>/hydrobem_experiments_<test name>/.
class ExperimentFolder {
 public:
  ExperimentFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::temp_directory_path() / (std::string("hydrobem_experiments_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "decay");
    std::filesystem::create_directories(root_ / "runs");
    write("experiment.toml", valid_experiment_toml());
    write("decay/roll_01.csv", valid_decay_csv());
    write("runs/T01.csv", valid_run_csv());
  }
  ~ExperimentFolder() { std::filesystem::remove_all(root_); }
  ExperimentFolder(const ExperimentFolder&) = delete;
  ExperimentFolder& operator=(const ExperimentFolder&) = delete;

  void write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((root_ / name).parent_path());
    std::ofstream(root_ / name) << text;
  }
  // Replaces the first occurrence of `from` in file `name` by `to` (the test fails when absent).
  void replace(const std::string& name, const std::string& from, const std::string& to) const {
    std::ifstream in(root_ / name);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << name;
    text.replace(at, from.size(), to);
    write(name, text);
  }
  const std::filesystem::path& path() const { return root_; }

 private:
  std::filesystem::path root_;
};

// The InputError `action` throws (a test failure when it throws none).
using hydrobem::test::input_error_of;

}  // namespace hydrobem::experiments::testing
