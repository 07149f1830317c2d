// The simulation file: a complete run from TOML, and bad input rejected with file, line and key
// before any step is taken.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/input_error_of.hpp"
#include "timedomain/simulation_file.hpp"
#include "timedomain/simulation_run.hpp"
#include "timedomain/time_series_plots.hpp"

namespace hydrobem::timedomain {
namespace {

const std::filesystem::path kFiles = std::filesystem::path(HYDROBEM_TEST_DATA) / "timedomain";

using test::input_error_of;

TEST(SimulationFile, RunsAMooredCylinderInARegularWaveAndWritesTheTimeSeries) {
  SimulationFile sim = read_simulation_file(kFiles / "cylinder_regular.toml");
  EXPECT_EQ(sim.external.lines.size(), 4u);
  EXPECT_NEAR(sim.mass(0, 0), 242.45, 1e-12);
  EXPECT_NEAR(sim.mass(0, 4), 242.45 * -0.4, 1e-12);  // m z_g
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hydrobem_stepper_cylinder_regular.csv";
  sim.output = out;
  const SimulationRun run = run_simulation(sim);
  write_time_series_csv(out, run.result);
  ASSERT_EQ(run.result.steps, 4000u);
  // Heave in a 5 cm wave of 2 s, close to heave resonance (T_n = 2 pi sqrt((m + A33) / C33)
  // ~ 1.85 s): between 1 and 4 times the wave amplitude.
  double heave = 0.0;
  for (std::size_t k = 0; k < run.result.time.size(); ++k)
    if (run.result.time[k] > 20.0) heave = std::max(heave, std::abs(run.result.position[k][2]));
  EXPECT_GT(heave, 0.05);
  EXPECT_LT(heave, 0.2);
  // The lines stay taut around their pretension.
  for (Eigen::Index k = 0; k < run.result.channels.rows(); ++k)
    for (Eigen::Index c = 0; c < 4; ++c) EXPECT_GT(run.result.channels(k, c), 0.0);
  std::ifstream csv(out);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x1,x2,x3,x4,x5,x6,v1,v2,v3,v4,v5,v6,bow_tension,stern_tension,port_tension,starboard_tension");
  std::filesystem::remove(out);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

TEST(SimulationFile, DriftPushesAMooredHemisphereToTheStaticOffsetAndThePlotsAreWritten) {
  SimulationFile sim = read_simulation_file(kFiles / "hemisphere_drift.toml");
  ASSERT_TRUE(sim.drift.has_value());
  EXPECT_EQ(sim.drift->slow_drift, SlowDrift::GeometricMean);
  sim.plots = std::filesystem::temp_directory_path() / "hydrobem_stepper_hemisphere_drift";
  const SimulationRun run = run_simulation(sim);
  // sphere.9 at PER = 2.51328 s (w = 2.5 rad/s): surge Fbar = 8.927315e-3, F = Fbar rho g a^2
  // (WAMIT's scaling with ULEN = 1): one component, so the drift is constant after the ramp.
  const double force = 8.927315e-3 * 1025.0 * 9.80665 * 0.3 * 0.3;
  constexpr double kInterpolation = 1e-5;  // the table's w = 2 pi / 2.51328 differs from 2.5 by 2e-7
  ASSERT_EQ(run.drift.values.cols(), static_cast<Eigen::Index>(2 * run.result.steps + 1));
  EXPECT_NEAR(run.drift.values(0, run.drift.values.cols() - 1), force, kInterpolation * force);
  // Mean surge over the last 100 s (39.8 wave periods: the first-order motion averages out to
  // ~1e-4 m; the 20 s surge transient has decayed by e^-18).
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < run.result.time.size(); ++k)
    if (run.result.time[k] >= 200.0) sum += run.result.position[k][0], ++count;
  const double offset = force / 300.0;  // 0.0271 m
  constexpr double kTolerance = 0.03;   // relative to the offset
  EXPECT_NEAR(sum / count, offset, kTolerance * offset);

  const auto files = write_simulation_plots(run.result, &run.drift, sim.plots);
  ASSERT_EQ(files.size(), 2u);  // motions and drift; no lines or fenders here
  for (const auto& file : files) {
    const std::string svg = read_text(file);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << file;
    EXPECT_EQ(occurrences(svg, "<svg"), 1u);
    EXPECT_EQ(occurrences(svg, "</svg>"), 1u);
    EXPECT_EQ(occurrences(svg, "<text"), occurrences(svg, "</text>"));
    EXPECT_EQ(occurrences(svg, "<polyline"), 6u) << file;  // one curve per mode
    std::filesystem::remove(file);
  }
}

TEST(SimulationFile, RejectsDriftWithoutWavesNamingTheKey) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hydrobem_stepper_drift_no_waves.toml";
  std::string text = read_text(kFiles / "hemisphere_drift.toml");
  text.replace(text.find("type = \"regular\""), 16, "type = \"none\"   ");
  text.erase(text.find("amplitude"), text.find("[drift]") - text.find("amplitude"));
  std::ofstream(file) << text;
  const InputError e = input_error_of([&] { read_simulation_file(file); });
  EXPECT_EQ(e.field(), "drift");
  EXPECT_NE(e.message().find("needs [waves]"), std::string::npos) << e.what();
  std::filesystem::remove(file);
}

TEST(SimulationFile, RejectsAnUnknownKeyNamingItsLine) {
  const InputError e = input_error_of([] { read_simulation_file(kFiles / "unknown_key.toml"); });
  EXPECT_EQ(e.field(), "simulation.time_stpe");
  EXPECT_EQ(e.line(), 11);
}

TEST(SimulationFile, RejectsAWrongTypeNamingItsLine) {
  const InputError e = input_error_of([] { read_simulation_file(kFiles / "wrong_type.toml"); });
  EXPECT_EQ(e.field(), "body.mass");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(e.message().find("must be a number, not a string"), std::string::npos);
}

TEST(SimulationFile, RejectsAMissingTableBeforeAnyStep) {
  const SimulationFile sim = read_simulation_file(kFiles / "missing_table.toml");
  const InputError e = input_error_of([&] { run_simulation(sim); });
  EXPECT_EQ(e.field(), "tables.prefix");
  EXPECT_NE(e.message().find("none.1"), std::string::npos) << e.what();
}

TEST(SimulationFile, RejectsATimeStepTooLargeForStabilityBeforeAnyStep) {
  const SimulationFile sim = read_simulation_file(kFiles / "cylinder_decay_bad_step.toml");
  const InputError e = input_error_of([&] { run_simulation(sim); });
  EXPECT_EQ(e.field(), "simulation.time_step");
  EXPECT_NE(e.message().find("stable"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace hydrobem::timedomain
