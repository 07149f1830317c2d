// A sweep's checkpoint (run/sweep_checkpoint.hpp): a sweep cancelled part way and then resumed
// equals the uninterrupted sweep bit for bit (the direct method with its limits and the
// potentials; the iterative method, whose warm-start chains are the units); a resumed run (a run
// file, and a WAMIT input set) writes the uninterrupted run's files byte for byte; a torn last
// record is ignored (its unit solved again); a flipped byte in an earlier record, a changed run
// and a checkpoint found without resuming are refused, each naming the file and what is wrong.
#include "run/sweep_checkpoint.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/cancellation.hpp"
#include "core/error.hpp"
#include "core/record_file.hpp"
#include "meshes/generators.hpp"
#include "run/frequency_distribution.hpp"
#include "run/run_from_wamit.hpp"
#include "run/run_pipeline.hpp"
#include "tests/apps/cli_runner.hpp"
#include "tests/apps/identical_sweeps.hpp"

namespace hydrobem::run {
namespace {

using test::expect_identical;
using test::scratch_folder;

struct Sweep {
  panel::SolverOptions options;
  panel::BoundarySurface surface;
  panel::SweepRequest request;
  bool potentials = false;
};

// A hemisphere of `panels` panels (its lid included), limits on, two headings.
Sweep hemisphere_sweep(std::size_t panels, panel::SolveMethod method, std::vector<double> omega,
                       bool limits) {
  Sweep s;
  s.options.method = method;
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = panels;
  s.surface = panel::build_boundary_surface(meshes::generate_hemisphere(hemisphere), s.options);
  s.request.omega = std::move(omega);
  s.request.headings_deg = {0.0, 45.0};
  s.request.zero_frequency_limit = s.request.infinite_frequency_limit = limits;
  return s;
}

// The sweep through a new checkpoint at `path`, cancelled once `steps` steps are done (the steps
// under way are finished, each unit recorded whole; nothing more is started); returns the steps
// kept in the checkpoint.
std::size_t interrupted(const Sweep& s, const std::filesystem::path& path, std::size_t steps) {
  SweepCheckpoint checkpoint(path, false);
  Cancellation cancel;
  const auto progress = [&](std::size_t done, std::size_t) {
    if (done >= steps) cancel.request();
  };
  EXPECT_THROW(checkpointed_sweep(checkpoint, s.surface, s.request, s.options, s.potentials,
                                  progress, &cancel),
               Cancelled)
      << "the sweep finished before it was cancelled";
  return checkpoint.kept_steps();
}

panel::SweepResult resumed(const Sweep& s, const std::filesystem::path& path,
                           std::size_t* resumed_steps = nullptr) {
  SweepCheckpoint checkpoint(path, true);
  panel::SweepResult result =
      checkpointed_sweep(checkpoint, s.surface, s.request, s.options, s.potentials, {}, nullptr);
  if (resumed_steps) *resumed_steps = checkpoint.resumed_steps();
  EXPECT_TRUE(checkpoint.complete());
  return result;
}

// The direct method: every frequency a unit of its own, the two limits first; the potentials
// kept (a run with the mean drift or field points).
TEST(SweepCheckpoint, ResumedAfterACancellationEqualsTheUninterruptedSweepBitForBit) {
  const auto folder = scratch_folder();
  Sweep s = hemisphere_sweep(64, panel::SolveMethod::Direct, {0.4, 0.9, 1.3, 1.8, 2.2, 2.6}, true);
  s.potentials = true;
  const panel::SweepResult whole = panel::solve_sweep(s.surface, s.request, s.options);
  const auto path = folder / "run.checkpoint";
  const std::size_t kept = interrupted(s, path, 3);
  ASSERT_GE(kept, 3u);
  ASSERT_LT(kept, sweep_steps(s.request));
  std::size_t taken = 0;
  expect_identical(resumed(s, path, &taken), whole);
  EXPECT_EQ(taken, kept);
}

// The iterative method: chains of 4 frequencies (4, 4, 4, 1), each later frequency of a chain
// started from the one before, two chains at once on the two threads. Cancelled after 9 steps (so
// at least one chain is whole: two threads cannot do 9 steps of chains of 4 without finishing
// one), the chains under way are lost whole and solved again from their starts: the same GMRES
// iterations, the same bits.
TEST(SweepCheckpoint, IterativeChainsResumedEqualTheUninterruptedSweepBitForBit) {
  const auto folder = scratch_folder();
  std::vector<double> omega;
  for (int k = 0; k < 13; ++k) omega.push_back(0.4 + 0.15 * k);
  const Sweep s = hemisphere_sweep(200, panel::SolveMethod::Iterative, omega, false);
  ASSERT_EQ(panel::warm_start_chain(s.surface, s.options), panel::kWarmStartChain);
  const panel::SweepResult whole = panel::solve_sweep(s.surface, s.request, s.options);
  const auto path = folder / "run.checkpoint";
  const std::size_t kept = interrupted(s, path, 9);
  ASSERT_GE(kept, panel::kWarmStartChain);
  ASSERT_LT(kept, s.request.omega.size());
  std::size_t taken = 0;
  const panel::SweepResult again = resumed(s, path, &taken);
  EXPECT_EQ(taken, kept);
  expect_identical(again, whole, false);
  for (const panel::FrequencyResult& f : whole.solved) {
    EXPECT_GT(f.solver.iterations.front(), 0);
  }
}

// Six frequencies, each a unit of its own with the direct method.
std::vector<double> six() { return {0.5, 0.8, 1.1, 1.4, 1.7, 2.0}; }

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// A SIGKILL while the last unit was written: that record is ignored, its unit solved again.
TEST(SweepCheckpoint, ATornLastRecordIsIgnoredAndItsUnitSolvedAgain) {
  const auto folder = scratch_folder();
  const Sweep s = hemisphere_sweep(64, panel::SolveMethod::Direct, six(), false);
  const panel::SweepResult whole = panel::solve_sweep(s.surface, s.request, s.options);
  const auto path = folder / "run.checkpoint";
  const std::size_t kept = interrupted(s, path, 2);
  ASSERT_GE(kept, 2u);
  const RecordFile file = read_record_file(path, kCheckpointMagic);
  ASSERT_EQ(file.records.size(), kept + 1);  // the fingerprint and one record per frequency
  const std::string bytes = bytes_of(path);
  write_bytes(path, bytes.substr(0, bytes.size() - 7));
  std::size_t taken = 0;
  expect_identical(resumed(s, path, &taken), whole, false);
  EXPECT_EQ(taken, kept - 1);
}

TEST(SweepCheckpoint, AFlippedByteBeforeTheLastRecordIsAnErrorNamingTheFileAndOffset) {
  const auto folder = scratch_folder();
  const Sweep s = hemisphere_sweep(64, panel::SolveMethod::Direct, six(), false);
  const auto path = folder / "run.checkpoint";
  ASSERT_GE(interrupted(s, path, 2), 2u);
  const RecordFile file = read_record_file(path, kCheckpointMagic);
  std::string bytes = bytes_of(path);
  bytes[file.offsets[1] + 40] ^= 0x04;  // inside the first unit's record
  write_bytes(path, bytes);
  SweepCheckpoint checkpoint(path, true);
  try {
    checkpointed_sweep(checkpoint, s.surface, s.request, s.options, false, {}, nullptr);
    FAIL() << "a corrupt checkpoint was resumed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.message().find("corrupt record at byte offset " + std::to_string(file.offsets[1])),
              std::string::npos)
        << e.message();
  }
}

// Another frequency, another depth, a panel moved by a micrometre, the potentials wanted: each is
// refused, naming the field that changed with what it was and is; nothing is mixed.
TEST(SweepCheckpoint, AChangedRunIsRefusedNamingWhatChanged) {
  const auto folder = scratch_folder();
  const Sweep s = hemisphere_sweep(64, panel::SolveMethod::Direct, six(), false);
  const auto path = folder / "run.checkpoint";
  ASSERT_GE(interrupted(s, path, 1), 1u);
  const std::string before = bytes_of(path);
  const auto expect_refused = [&](const Sweep& changed, const std::string& field) {
    SweepCheckpoint checkpoint(path, true);
    try {
      checkpointed_sweep(checkpoint, changed.surface, changed.request, changed.options,
                         changed.potentials, {}, nullptr);
      ADD_FAILURE() << "resumed a checkpoint of another run (" << field << ")";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_NE(e.message().find("the run changed since this checkpoint was written"),
                std::string::npos)
          << e.message();
      EXPECT_NE(e.message().find("its " + field + " (then "), std::string::npos) << e.message();
    }
    EXPECT_EQ(bytes_of(path), before) << "the refused checkpoint was changed";
  };
  Sweep other = s;
  other.request.omega[3] = 2.05;
  expect_refused(other, "frequencies");
  other = s;
  other.options.depth = 3.0;
  expect_refused(other, "water");
  other = s;
  other.surface.body.corners[5][2].z() -= 1e-6;
  expect_refused(other, "panels");
  other = s;
  other.potentials = true;
  expect_refused(other, "potentials");
  other = s;
  other.options.iterative_tolerance = 1e-9;
  expect_refused(other, "solver options");
}

// Without --resume a checkpoint found there is refused (hours of work are not thrown away by a
// forgotten flag), and left as it was.
TEST(SweepCheckpoint, ACheckpointFoundWithoutResumingIsRefused) {
  const auto folder = scratch_folder();
  const Sweep s = hemisphere_sweep(64, panel::SolveMethod::Direct, six(), false);
  const auto path = folder / "run.checkpoint";
  ASSERT_GE(interrupted(s, path, 1), 1u);
  const std::string before = bytes_of(path);
  SweepCheckpoint checkpoint(path, false);
  try {
    checkpointed_sweep(checkpoint, s.surface, s.request, s.options, false, {}, nullptr);
    FAIL() << "a checkpoint was overwritten without --resume";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.message().find("--resume"), std::string::npos) << e.message();
  }
  EXPECT_EQ(bytes_of(path), before);
}

// A run through run_case and write_outputs (`spec_for` gives it with an output folder):
// interrupted after `steps` steps (at least `kept` of them then kept in whole units), resumed,
// written; against the same run uninterrupted, every file the same byte for byte, and the
// checkpoint removed after the files are written.
void expect_resumed_run_writes_the_same_files(
    const std::function<RunSpec(const std::filesystem::path& output)>& spec_for,
    const std::filesystem::path& folder, std::size_t steps, std::size_t kept) {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);  // the dates in the .out and .nc
  RunSpec spec = spec_for(folder / "uninterrupted");
  const std::vector<std::filesystem::path> files = write_outputs(spec, run_case(spec));
  ASSERT_GE(files.size(), 8u);

  spec = spec_for(folder / "resumed");
  {
    SweepCheckpoint checkpoint(checkpoint_path(spec), false);
    Cancellation cancel;
    const auto progress = [&](std::size_t done, std::size_t) {
      if (done >= steps) cancel.request();
    };
    EXPECT_THROW(run_case(spec, progress, &cancel, &checkpoint), Cancelled);
    ASSERT_GE(checkpoint.kept_steps(), kept);
    ASSERT_LT(checkpoint.kept_frequencies(), spec.omega.size());
  }
  SweepCheckpoint checkpoint(checkpoint_path(spec), true);
  const RunResult result = run_case(spec, {}, nullptr, &checkpoint);
  EXPECT_GE(checkpoint.resumed_steps(), kept);
  write_outputs(spec, result);
  EXPECT_FALSE(checkpoint.remove());
  EXPECT_FALSE(std::filesystem::exists(checkpoint_path(spec)));
  const auto one = test::snapshot(folder / "uninterrupted");
  const auto two = test::snapshot(spec.output_folder);
  ASSERT_EQ(one.size(), two.size());
  for (const auto& [path, bytes] : one) {
    const auto other = spec.output_folder / path.filename();
    ASSERT_TRUE(two.count(other)) << other;
    EXPECT_TRUE(two.at(other) == bytes) << path.filename() << " differs";
  }
}

// The same for a run file's text.
void expect_resumed_run_writes_the_same_files(const std::string& run_text, std::size_t steps,
                                              std::size_t kept) {
  const auto folder = scratch_folder();
  const auto run = folder / "run.toml";
  std::ofstream(run) << run_text;
  expect_resumed_run_writes_the_same_files(
      [&](const std::filesystem::path& output) {
        RunSpec spec = read_run_file(run);
        spec.output_folder = output;
        return spec;
      },
      folder, steps, kept);
}

// The direct method with the limits, the mean drift and a field point (the potentials kept).
TEST(ResumedRun, WritesTheUninterruptedRunsFilesByteForByte) {
  expect_resumed_run_writes_the_same_files(
      "[mesh]\ngenerator = \"hemisphere\"\npanels = 128\n"
      "[frequencies]\nunit = \"rad/s\"\nstart = 0.5\nstop = 2.0\ncount = 6\n"
      "[headings]\nvalues = [0.0, 45.0]\n"
      "[mass]\ncog = [0.0, 0.0, -0.2]\ngyration_radii = [0.5, 0.5, 0.5]\n"
      "[solver]\ndrift = true\n[field_points]\npoints = [[2.0, 0.5, -0.3]]\n"
      "[output]\nfolder = \"results\"\n",
      4, 4);
}

// The iterative method: 13 frequencies in chains of 4 (4, 4, 4, 1), no limits; stopped after 9
// steps, so at least one chain is kept whole (two threads, chains of 4) and one is cut short.
TEST(ResumedRun, IterativeRunWritesTheUninterruptedRunsFilesByteForByte) {
  expect_resumed_run_writes_the_same_files(
      "[mesh]\ngenerator = \"hemisphere\"\npanels = 200\n"
      "[frequencies]\nunit = \"rad/s\"\nstart = 0.4\nstop = 2.2\ncount = 13\n"
      "[headings]\nvalues = [0.0, 45.0]\n"
      "[mass]\ncog = [0.0, 0.0, -0.2]\ngyration_radii = [0.5, 0.5, 0.5]\n"
      "[solver]\nmethod = \"iterative\"\nlimits = false\n"
      "[output]\nfolder = \"results\"\n",
      9, panel::kWarmStartChain);
}

// The WAMIT route, the same pipeline: WAMIT's hemisphere input set (tests/data/runs, ISOLVE = 0:
// the iterative method) at 13 frequencies, stopped after 9 steps.
TEST(ResumedRun, WamitInputSetWritesTheUninterruptedRunsFilesByteForByte) {
  const auto folder = scratch_folder();
  for (const char* file : {"sphere_two_frequencies.cfg", "sphere_two_frequencies.frc", "sphere.gdf"}) {
    std::filesystem::copy_file(test::test_data(std::string("runs/") + file), folder / file);
  }
  std::string pot = test::read_text(test::test_data("runs/sphere_two_frequencies.pot"));
  const std::string two = "  2                             NPER\n  1.0 2.0";
  ASSERT_NE(pot.find(two), std::string::npos);
  pot.replace(pot.find(two), two.size(), "  -13                           NPER\n  0.4 0.15");
  const auto path = folder / "sphere_two_frequencies.pot";
  std::ofstream(path) << pot;
  expect_resumed_run_writes_the_same_files(
      [&](const std::filesystem::path& output) { return run_spec_from_wamit(path, output); },
      folder, 9, panel::kWarmStartChain);
}

}  // namespace
}  // namespace hydrobem::run
