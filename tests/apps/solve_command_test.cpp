// `hydrobem solve` end to end: a small hemisphere run whose WAMIT files read back equal to the
// database, the WAMIT input set route against the equivalent TOML run and against WAMIT's own
// tables, and runs that fail or are interrupted leaving no truncated file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/run_file.hpp"
#include "apps/run_pipeline.hpp"
#include "rao/wamit_reader.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

// WAMIT's files carry 7 significant digits (ES14.6); damping also goes through the period,
// written with 7 digits: a value read back is within 2e-6 of the one written, relatively.
constexpr double kWamitDigits = 2e-6;

// |b - a| <= tolerance |a| entry by entry.
template <class A, class B>
void expect_close(const A& a, const B& b, double tolerance, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      EXPECT_LE(std::abs(b(i, j) - a(i, j)), tolerance * std::abs(a(i, j)))
          << what << " (" << i + 1 << "," << j + 1 << "): " << a(i, j) << " vs " << b(i, j);
    }
  }
}

void expect_same_tables(const rao::HydroDatabase& a, const rao::HydroDatabase& b,
                        double tolerance) {
  ASSERT_EQ(a.frequency_count(), b.frequency_count());
  ASSERT_EQ(a.heading_deg, b.heading_deg);
  for (std::size_t f = 0; f < a.frequency_count(); ++f) {
    EXPECT_NEAR(b.omega[f], a.omega[f], tolerance * a.omega[f]);
    const std::string at = " at omega " + std::to_string(a.omega[f]);
    expect_close(a.added_mass[f], b.added_mass[f], tolerance, "A" + at);
    expect_close(a.damping[f], b.damping[f], tolerance, "B" + at);
    expect_close(a.excitation[f], b.excitation[f], tolerance, "X" + at);
    if (!a.rao.empty()) expect_close(a.rao[f], b.rao[f], tolerance, "RAO" + at);
  }
  ASSERT_TRUE(a.restoring && b.restoring);
  expect_close(*a.restoring, *b.restoring, tolerance, "C");
}

TEST(SolveRun, SmallHemisphereRunWritesWamitFilesThatReadBackEqualToTheDatabase) {
  app::RunSpec spec = app::read_run_file(test_data("runs/hemisphere_small.toml"));
  spec.output_folder = scratch_folder() / "results";
  const app::RunResult result = app::run_case(spec);
  ASSERT_TRUE(result.failed.empty());
  ASSERT_EQ(result.database.frequency_count(), 3u);
  EXPECT_TRUE(result.raos.all_converged()) << result.raos.brief_report();
  const auto files = app::write_outputs(spec, result);
  for (const auto& f : files) EXPECT_TRUE(std::filesystem::is_regular_file(f)) << f;

  const rao::HydroDatabase back =
      rao::read_wamit_tables(spec.output_folder / spec.output_prefix, {spec.rho, spec.g, 1.0});
  expect_same_tables(result.database, back, kWamitDigits);
  ASSERT_TRUE(back.added_mass_infinite && result.database.added_mass_infinite);
  expect_close(*result.database.added_mass_infinite, *back.added_mass_infinite, kWamitDigits,
               "A(inf)");
  ASSERT_TRUE(back.mass);
  expect_close(*result.database.mass, *back.mass, kWamitDigits, "M");

  const std::string svg = read_text(spec.output_folder / "hemisphere_small_rao_amplitude.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("beta = 45 deg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(spec.output_folder / "hemisphere_small_rao.csv"));
}

TEST(SolveRun, PotRouteReproducesTheEquivalentTomlRun) {
  const auto folder = scratch_folder();
  const CommandResult pot = run_hydrobem(
      "solve --quiet --json \"" + test_data("runs/sphere_two_frequencies.pot").string() +
          "\" -o \"" + (folder / "pot").string() + "\"",
      folder);
  ASSERT_EQ(pot.exit_code, 0) << pot.err;
  const CommandResult toml = run_hydrobem(
      "solve --quiet --json \"" + test_data("runs/sphere_two_frequencies.toml").string() +
          "\" -o \"" + (folder / "toml").string() + "\"",
      folder);
  ASSERT_EQ(toml.exit_code, 0) << toml.err;
  const auto summary = nlohmann::json::parse(pot.out);
  EXPECT_EQ(summary["solved"], 2);
  EXPECT_EQ(summary["body_panels"], 400);
  // Hulme's hemisphere, as WAMIT meshes it, passes every plausibility guard
  // (rao/plausibility.hpp); the run's other warnings are in the .out, one line each.
  ASSERT_TRUE(summary["plausibility"].is_array());
  EXPECT_TRUE(summary["plausibility"].empty()) << summary["plausibility"].dump();
  const std::string out_file = read_text(folder / "pot/sphere_two_frequencies.out");
  ASSERT_FALSE(summary["warnings"].empty());
  for (const auto& w : summary["warnings"]) {
    EXPECT_NE(out_file.find(" hydrobem warning: " + w.get<std::string>()), std::string::npos) << w;
  }

  const rao::WamitScaling scaling{1025.0, 9.80665, 1.0};
  const rao::HydroDatabase a = rao::read_wamit_tables(folder / "pot/sphere_two_frequencies", scaling);
  const rao::HydroDatabase b = rao::read_wamit_tables(folder / "toml/sphere", scaling);
  expect_same_tables(a, b, kWamitDigits);
}

TEST(SolveRun, PotRouteMatchesWamitsHemisphereTables) {
  const auto folder = scratch_folder();
  const CommandResult pot = run_hydrobem(
      "solve --quiet \"" + test_data("runs/sphere_two_frequencies.pot").string() + "\" -o \"" +
          folder.string() + "\"",
      folder);
  ASSERT_EQ(pot.exit_code, 0) << pot.err;
  const rao::WamitScaling scaling{1025.0, 9.80665, 1.0};
  const rao::HydroDatabase ours = rao::read_wamit_tables(folder / "sphere_two_frequencies", scaling);
  const rao::HydroDatabase wamit =
      rao::read_wamit_tables(test_data("wamit/01_hemisphere_R1_deep_quarter/sphere"), scaling);
  // Same mesh and method as WAMIT (low order, no lid): agreement to 1e-3 of each matrix's
  // largest entry (the solver itself is checked to 5 digits in tests/panel).
  constexpr double kWamitAgreement = 1e-3;
  for (std::size_t f = 0; f < ours.frequency_count(); ++f) {
    const double omega = ours.omega[f];
    const auto it = std::find_if(wamit.omega.begin(), wamit.omega.end(),
                                 [&](double w) { return std::abs(w - omega) < 1e-6 * omega; });
    ASSERT_NE(it, wamit.omega.end()) << "omega " << omega << " not in WAMIT's sphere.1";
    const std::size_t g = std::size_t(it - wamit.omega.begin());
    const double a_scale = wamit.added_mass[g].cwiseAbs().maxCoeff();
    const double b_scale = wamit.damping[g].cwiseAbs().maxCoeff();
    EXPECT_LE((ours.added_mass[f] - wamit.added_mass[g]).cwiseAbs().maxCoeff(),
              kWamitAgreement * a_scale) << "A at omega " << omega;
    EXPECT_LE((ours.damping[f] - wamit.damping[g]).cwiseAbs().maxCoeff(),
              kWamitAgreement * b_scale) << "B at omega " << omega;
    const double x_scale = wamit.excitation[g].cwiseAbs().maxCoeff();
    EXPECT_LE((ours.excitation[f].col(0) - wamit.excitation[g].col(0)).cwiseAbs().maxCoeff(),
              kWamitAgreement * x_scale) << "X (heading 0) at omega " << omega;
  }
}

// Writes a hemisphere run file whose outputs go to `folder`/results.
std::filesystem::path write_hemisphere_run(const std::filesystem::path& folder,
                                           const std::string& mesh_extra, int panels,
                                           int frequencies) {
  const auto path = folder / "run.toml";
  std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = " << panels << "\n"
                      << mesh_extra << "\n[frequencies]\nunit = \"rad/s\"\nstart = 0.5\n"
                      << "stop = 3.0\ncount = " << frequencies << "\n[headings]\nvalues = [0]\n";
  return path;
}

// Every file under `folder` (recursively); none when it does not exist.
std::vector<std::filesystem::path> files_under(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::exists(folder)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  return files;
}

TEST(SolveRun, FailingRunLeavesNoOutputFile) {
  const auto folder = scratch_folder();
  // Lifted 5 m out of the water: the mesh check rejects it before anything is solved.
  const auto run = write_hemisphere_run(folder, "transform = {translate = [0, 0, 5]}", 64, 3);
  const CommandResult r = run_hydrobem("solve --quiet \"" + run.string() + "\"", folder);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_TRUE(files_under(folder / "results").empty());
}

TEST(SolveRun, InterruptedRunLeavesNoOutputFile) {
  const auto folder = scratch_folder();
  const auto run = write_hemisphere_run(folder, "symmetry = false", 1600, 40);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string run_text = run.string();
    execl(HYDROBEM_BINARY, HYDROBEM_BINARY, "solve", "--quiet", run_text.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(kill(child, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be interrupted";
  EXPECT_TRUE(files_under(folder / "results").empty());
}

}  // namespace
}  // namespace hydrobem::test
