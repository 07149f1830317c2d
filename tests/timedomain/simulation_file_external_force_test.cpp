// [external_force]: a force series from CSV added to whatever [waves] gives. For the linear model
// (linear damping, springs, small-angle kinematics, no lines) the response to waves plus the
// force is the sum of the responses to each alone; a bad force file is an InputError naming it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/input_error_of.hpp"
#include "timedomain/simulation_file.hpp"
#include "timedomain/simulation_run.hpp"

namespace hydrobem::timedomain {
namespace {

const std::filesystem::path kTables =
    std::filesystem::path(HYDROBEM_TEST_DATA) / "wamit" / "03_cylinder_R0.35_T0.63_h3" / "cyl";

std::filesystem::path scratch(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "hydrobem_external_force_test";
  std::filesystem::create_directories(folder);
  return folder / name;
}

// t, F1..F6 every 0.05 s over [0, duration]: surge, heave and pitch forcing at periods apart
// from the waves' (N, N m).
std::filesystem::path write_force_csv(const std::string& name, double duration) {
  const auto path = scratch(name);
  std::ofstream out(path);
  out << "t,F1,F2,F3,F4,F5,F6\n";
  const double step = 0.05;
  const auto count = static_cast<int>(std::lround(duration / step));
  for (int k = 0; k <= count; ++k) {
    const double t = k * step;
    out << t << ',' << 20.0 * std::sin(0.9 * t) << ",0," << 60.0 * std::cos(2.7 * t) << ",0," << 4.0 * std::sin(1.7 * t)
        << ",0\n";
  }
  return path;
}

// The moored cylinder of tests/data/wamit/03 made linear: springs instead of lines, linear
// damping only. `waves` and `extra` are appended as written.
std::filesystem::path write_simulation(const std::string& name, const std::string& waves, const std::string& extra) {
  const auto path = scratch(name);
  std::ofstream(path) << "[tables]\nprefix = \"" << kTables.string() << "\"\nrho = 1000.0\ng = 9.81\ndepth = 3.0\n"
                      << "[body]\nmass = 242.45\ncenter_of_gravity = [0.0, 0.0, -0.4]\n"
                      << "radii_of_gyration = [0.5, 0.5, 0.25]\nrestoring_vcg = 0.0\n"
                      << "[simulation]\nduration = 20.0\ntime_step = 0.01\noutput_every = 5\n"
                      << "[damping]\nlinear = [20, 20, 20, 5, 5, 5]\n"
                      << "[springs]\nstiffness = [60, 60, 0, 0, 0, 10]\n"
                      << waves << extra;
  return path;
}

const std::string kComponents =
    "[waves]\ntype = \"components\"\nramp = 3.0\n"
    "[[waves.component]]\namplitude = 0.04\nperiod = 2.2\nheading = 0.0\n"
    "[[waves.component]]\namplitude = 0.02\nperiod = 1.6\nheading = 0.0\nphase_deg = 45.0\n";

using test::input_error_of;

TEST(SimulationFileExternalForce, WavesPlusExternalForceIsTheSumOfTheTwoResponsesForTheLinearModel) {
  const auto force = write_force_csv("force.csv", 20.0);
  const std::string external = "[external_force]\nfile = \"" + force.filename().string() + "\"\n";
  const SimulationFile both = read_simulation_file(write_simulation("both.toml", kComponents, external));
  EXPECT_EQ(both.external_force_file, force);
  const SimulationRun sum = run_simulation(both);
  const SimulationRun waves = run_simulation(read_simulation_file(write_simulation("waves.toml", kComponents, "")));
  const SimulationRun forced = run_simulation(read_simulation_file(
      write_simulation("forced.toml", "[waves]\ntype = \"force\"\nfile = \"" + force.string() + "\"\n", "")));
  ASSERT_EQ(sum.result.time.size(), waves.result.time.size());
  ASSERT_EQ(sum.result.time.size(), forced.result.time.size());
  double largest = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < sum.result.time.size(); ++k) {
    for (const auto& [total, a, b] : {std::tuple{&sum.result.position, &waves.result.position, &forced.result.position},
                                      std::tuple{&sum.result.velocity, &waves.result.velocity, &forced.result.velocity}}) {
      largest = std::max(largest, (*total)[k].cwiseAbs().maxCoeff());
      worst = std::max(worst, ((*total)[k] - (*a)[k] - (*b)[k]).cwiseAbs().maxCoeff());
    }
  }
  // Superposition holds to round-off: the waves' and the file's forces are sampled at the very
  // times the stepper asks for them.
  constexpr double kSuperposition = 1e-9;  // relative to the largest motion or velocity
  EXPECT_GT(largest, 1e-3);
  EXPECT_LE(worst, kSuperposition * largest) << "largest " << largest;
  // Both inputs matter: the sum differs from each part by far more than round-off.
  double from_waves = 0.0;
  for (std::size_t k = 0; k < sum.result.time.size(); ++k)
    from_waves = std::max(from_waves, (sum.result.position[k] - waves.result.position[k]).cwiseAbs().maxCoeff());
  EXPECT_GT(from_waves, 1e-3 * largest);
}

TEST(SimulationFileExternalForce, AMissingForceFileIsAnErrorNamingTheKeyAndItsLine) {
  const auto path = write_simulation("missing.toml", kComponents, "[external_force]\nfile = \"nowhere.csv\"\n");
  const InputError e = input_error_of([&] { read_simulation_file(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.line(), 32);
  EXPECT_EQ(e.field(), "external_force.file");
  EXPECT_NE(e.message().find("nowhere.csv"), std::string::npos) << e.what();
}

TEST(SimulationFileExternalForce, AForceFileWithTextInANumberIsAnErrorNamingTheFileAndLine) {
  const auto csv = scratch("text.csv");
  std::ofstream(csv) << "t,F1,F2,F3,F4,F5,F6\n0,0,0,0,0,0,0\n0.05,0,0,heavy,0,0,0\n";
  const SimulationFile sim = read_simulation_file(
      write_simulation("text.toml", kComponents, "[external_force]\nfile = \"" + csv.string() + "\"\n"));
  const InputError e = input_error_of([&] { run_simulation(sim); });
  EXPECT_EQ(e.file(), csv.string());
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("heavy"), std::string::npos) << e.what();
}

TEST(SimulationFileExternalForce, AForceFileShorterThanTheRunIsAnErrorNamingIt) {
  const auto csv = write_force_csv("short.csv", 12.0);
  const SimulationFile sim = read_simulation_file(
      write_simulation("short.toml", "", "[external_force]\nfile = \"" + csv.string() + "\"\n"));
  const InputError e = input_error_of([&] { run_simulation(sim); });
  EXPECT_EQ(e.field(), "external_force.file");
  EXPECT_NE(e.message().find("short.csv covers 0..12 s but the simulation runs over 0..20 s"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace hydrobem::timedomain
