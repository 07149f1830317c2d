// `hydrobem solve` end to end: a small hemisphere run whose WAMIT files read back equal to the
// database, the WAMIT input set route against the equivalent TOML run and against WAMIT's own
// tables, a run that fails leaving no file, an interrupted run leaving the previous files, and a
// run killed mid-sweep then resumed from its checkpoint writing the uninterrupted run's files.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run/run_file.hpp"
#include "run/run_pipeline.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "core/error.hpp"
#include "core/record_file.hpp"
#include "rao/wamit_reader.hpp"
#include "run/sweep_checkpoint.hpp"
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
  run::RunSpec spec = run::read_run_file(test_data("runs/hemisphere_small.toml"));
  spec.output_folder = scratch_folder() / "results";
  const run::RunResult result = run::run_case(spec);
  ASSERT_TRUE(result.failed.empty());
  ASSERT_EQ(result.database.frequency_count(), 3u);
  EXPECT_TRUE(result.raos.all_converged()) << result.raos.brief_report();
  const auto files = run::write_outputs(spec, result);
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
TEST(SolveRun, FailingRunLeavesNoOutputFile) {
  const auto folder = scratch_folder();
  // Lifted 5 m out of the water: the mesh check rejects it before anything is solved.
  const auto run = write_hemisphere_run(folder, "transform = {translate = [0, 0, 5]}", 64, 3);
  const CommandResult r = run_hydrobem("solve --quiet \"" + run.string() + "\"", folder);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_TRUE(files_under(folder / "results").empty());
}

// A hemisphere with a quarter of its panels below the waterline turned inside out (each third
// one, its corners reversed) passes the mesh checks with warnings, but its direct and Haskind
// excitations disagree at every frequency: the plausibility guard stops the run, nothing written.
TEST(SolveRun, InsideOutPanelsStopTheRunWithTheHaskindGuardsNumbers) {
  const auto folder = scratch_folder();
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 256;
  meshes::Mesh mesh = meshes::generate_hemisphere(hemisphere);
  std::size_t flipped = 0;
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    auto& v = mesh.panels[i].vertex;
    const bool below = std::all_of(v.begin(), v.end(), [&](int k) {
      return mesh.vertices[static_cast<std::size_t>(k)].z() < -1e-9;
    });
    if (below && i % 3 == 0 && !mesh.panels[i].is_triangle()) {
      std::reverse(v.begin(), v.end());
      ++flipped;
    }
  }
  ASSERT_GT(flipped, 40u);
  meshes::write_gdf(mesh, (folder / "flipped.gdf").string());
  const auto run = folder / "run.toml";
  std::ofstream(run) << "[mesh]\nfile = \"flipped.gdf\"\n[frequencies]\nunit = \"rad/s\"\n"
                     << "start = 1.0\nstop = 3.0\ncount = 3\n[headings]\nvalues = [0]\n"
                     << "[mass]\ncog = [0.0, 0.0, -0.2]\ngyration_radii = [0.5, 0.5, 0.5]\n"
                     << "[output]\nfolder = \"results\"\n";
  const CommandResult r = run_hydrobem("solve --quiet --json \"" + run.string() + "\"", folder);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("implausible excitation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the direct and Haskind excitations differ by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no file was written"), std::string::npos) << r.err;
  EXPECT_TRUE(files_under(folder / "results").empty());
}

// Whether process `pid` catches `signal_number` yet: its handler installed, as the kernel reports
// it in /proc/PID/status ("SigCgt", a hexadecimal mask with bit signal_number - 1).
bool catches(pid_t pid, int signal_number) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("SigCgt:", 0) != 0) continue;
    const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
    return (mask >> (signal_number - 1)) & 1u;
  }
  return false;
}

// Runs `hydrobem solve --quiet RUN ARGS...`, sends `signal_number` once the program has installed
// its handler, `delay` more has passed (a fixed delay from the start failed under the sanitizers,
// whose start-up is slower: the default action killed the program) and `ready` holds, and returns
// its wait status; its stderr goes to `err`. Gives up after a minute without a handler or without
// `ready` (status -1).
int interrupted_solve(const std::filesystem::path& run, const std::vector<std::string>& args,
                      const std::filesystem::path& err, int signal_number,
                      std::chrono::milliseconds delay,
                      const std::function<bool()>& ready = [] { return true; }) {
  const pid_t child = fork();
  if (child < 0) return -1;
  if (child == 0) {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, STDERR_FILENO);
    std::vector<std::string> words = {HYDROBEM_BINARY, "solve", "--quiet", run.string()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(HYDROBEM_BINARY, argv.data());
    _exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!catches(child, signal_number) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  bool caught = catches(child, signal_number);
  if (caught) std::this_thread::sleep_for(delay);
  while (caught && !ready() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  caught = caught && ready();
  kill(child, caught ? signal_number : SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  return caught ? status : -1;
}

// A floating hemisphere (256 panels, with its inertia, so every RAO is solved) with `count`
// frequencies, its outputs in `folder`/results.
std::filesystem::path write_floating_hemisphere_run(const std::filesystem::path& folder,
                                                    int count) {
  const auto path = folder / "run.toml";
  std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = 256\n"
                      << "[frequencies]\nunit = \"rad/s\"\nstart = 0.5\nstop = 3.0\ncount = "
                      << count << "\n[headings]\nvalues = [0]\n"
                      << "[mass]\ncog = [0.0, 0.0, -0.2]\ngyration_radii = [0.5, 0.5, 0.5]\n"
                      << "[output]\nfolder = \"results\"\n";
  return path;
}

// The files under `folder` but the checkpoint, by path.
std::map<std::filesystem::path, std::string> outputs(const std::filesystem::path& folder) {
  std::map<std::filesystem::path, std::string> files = snapshot(folder);
  std::erase_if(files, [](const auto& f) { return f.first.extension() == ".checkpoint"; });
  return files;
}

// A run interrupted mid-sweep stops after the frequency under way, says how many it finished and
// how many it kept in its checkpoint and how to go on, exits with 128 + the signal as shells
// expect, and leaves the previous run's files byte for byte (no temporary file either). The
// second run goes on from the first one's checkpoint (--resume) and is stopped in turn.
TEST(SolveRun, InterruptedRunLeavesThePreviousFilesAndSaysWhatWasDone) {
  const auto folder = scratch_folder();
  const auto good = write_floating_hemisphere_run(folder, 2);
  ASSERT_EQ(run_hydrobem("solve --quiet \"" + good.string() + "\"", folder).exit_code, 0);
  const auto before = snapshot(folder / "results");
  ASSERT_GE(before.size(), 5u);

  // The same run with 3000 frequencies lasts far longer than the delay (each one takes a few
  // milliseconds or more); the signal comes 300 ms after the handler is in place, with the
  // sweep under way.
  const auto run = write_floating_hemisphere_run(folder, 3000);
  const auto checkpoint = folder / "results" / "run.checkpoint";
  for (const auto& [signal_number, code, name] :
       {std::tuple{SIGINT, 130, "SIGINT"}, std::tuple{SIGTERM, 143, "SIGTERM"}}) {
    const auto err = folder / "stderr.txt";
    const int status = interrupted_solve(run, {"--resume"}, err, signal_number,
                                         std::chrono::milliseconds(300));
    ASSERT_NE(status, -1) << name << ": the program installed no handler within a minute";
    const std::string message = read_text(err);
    ASSERT_TRUE(WIFEXITED(status)) << name << " killed the run instead of stopping it";
    EXPECT_EQ(WEXITSTATUS(status), code) << message;
    EXPECT_NE(message.find(std::string("interrupted by ") + name + " after "), std::string::npos)
        << message;
    EXPECT_NE(message.find(" of 3000 frequencies; nothing was written"), std::string::npos)
        << message;
    // (How many limits are done by then depends on the machine's speed: the sanitizers are slow.)
    EXPECT_NE(message.find(" of the 3000 frequencies and "), std::string::npos) << message;
    EXPECT_NE(message.find(" limits are kept in " + checkpoint.string()), std::string::npos)
        << message;
    EXPECT_NE(message.find(" --resume` goes on from there"), std::string::npos) << message;
    EXPECT_EQ(outputs(folder / "results"), before) << "after " << name;
    EXPECT_TRUE(std::filesystem::exists(checkpoint));
  }
}

// Whether the checkpoint at `path` holds a finished frequency yet: three units after its
// fingerprint, of which at most two are the limits.
bool holds_a_frequency(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return false;
  try {
    return read_record_file(path, run::kCheckpointMagic).records.size() >= 4;
  } catch (const InputError&) {
    return false;  // not all of its magic there yet
  }
}

// Killed by SIGTERM mid-sweep (once its checkpoint holds a frequency), the run keeps what it finished;
// the next run without --resume is refused, so is a changed run file with it; `--resume` solves
// the rest, its JSON counting the resumed frequencies, writes the files of the uninterrupted run
// byte for byte and removes the checkpoint.
TEST(SolveRun, KilledBySigtermThenResumedWritesTheUninterruptedRunsFilesByteForByte) {
  const auto folder = scratch_folder();
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);  // the dates in the .out and .nc
  const std::size_t count = 100;
  const auto run = write_floating_hemisphere_run(folder, count);
  const auto quoted = "\"" + run.string() + "\"";
  const auto one = folder / "one", two = folder / "two";
  ASSERT_EQ(run_hydrobem("solve --quiet " + quoted + " -o \"" + one.string() + "\"", folder).exit_code, 0);

  const auto checkpoint = two / "run.checkpoint";
  const auto err = folder / "stderr.txt";
  const int status = interrupted_solve(run, {"-o", two.string()}, err, SIGTERM,
                                       std::chrono::milliseconds(0),
                                       [&] { return holds_a_frequency(checkpoint); });
  ASSERT_NE(status, -1) << "no handler or no frequency kept within a minute";
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143)
      << "the run was not stopped mid-sweep: " << read_text(err);
  EXPECT_NE(read_text(err).find("are kept in " + checkpoint.string()), std::string::npos)
      << read_text(err);
  EXPECT_TRUE(outputs(two).empty());

  const CommandResult again = run_hydrobem("solve --quiet " + quoted + " -o \"" + two.string() + "\"", folder);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find(checkpoint.string() + ": an interrupted run left this checkpoint"),
            std::string::npos)
      << again.err;
  std::filesystem::create_directories(folder / "changed");
  const auto changed = folder / "changed" / "run.toml";
  std::string text = read_text(run);
  text.replace(text.find("values = [0]"), 12, "values = [0, 90]");
  std::ofstream(changed) << text;
  const CommandResult other = run_hydrobem(
      "solve --quiet --resume \"" + changed.string() + "\" -o \"" + two.string() + "\"", folder);
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("the run changed since this checkpoint was written"), std::string::npos)
      << other.err;
  EXPECT_NE(other.err.find("its headings (then 1, 0 deg; now 2, 0 to 90 deg)"), std::string::npos)
      << other.err;

  const CommandResult resumed = run_hydrobem(
      "solve --quiet --json --resume " + quoted + " -o \"" + two.string() + "\"", folder);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto summary = nlohmann::json::parse(resumed.out);
  EXPECT_GT(summary["resumed_frequencies"].get<std::size_t>(), 0u);
  EXPECT_LT(summary["resumed_frequencies"].get<std::size_t>(), count);
  EXPECT_EQ(summary["solved"].get<std::size_t>(), count);
  EXPECT_FALSE(std::filesystem::exists(checkpoint));
  const auto a = snapshot(one), b = snapshot(two);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) {
    const auto there = two / path.filename();
    ASSERT_TRUE(b.count(there)) << there;
    EXPECT_TRUE(b.at(there) == bytes) << path.filename() << " differs";
  }
}

}  // namespace
}  // namespace hydrobem::test
