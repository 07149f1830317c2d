#pragma once
// A multi-hour sweep that survives being stopped. While `hydrobem solve` sweeps, every finished
// unit of the sweep (a limit, or a warm-start chain of frequencies: the units of
// run/frequency_distribution.hpp and panel/frequency_sweep.hpp) is appended to a checkpoint
// beside the outputs, <folder>/<prefix>.checkpoint; `hydrobem solve --resume` takes the finished
// units back and solves only the others. A unit is a whole warm-start chain, which starts from
// nothing, so a unit solved after a resume starts exactly as it would have, and the resumed run
// writes the uninterrupted run's files byte for byte.
//
// The file is a record file (core/record_file.hpp: length-prefixed records with CRC-32s, each on
// the disk before the next unit is solved; a record torn by SIGKILL or a power loss is ignored,
// a corrupt one refused with its byte offset):
//   record 0   'H', the format, the fingerprint: field by field (name, what a person reads, the
//              SHA-256 of the field's exact bytes)
//   record k   'U', the unit's index, its part of the sweep as a share message (encode_share:
//              every double's bits; the potentials on the body when the run needs them)
// The fingerprint holds everything the sweep's numbers depend on: the build of the program, the
// panels as solved (after placement, with the lid and the symmetry planes), the water, the
// frequencies, the headings, the limits, every solver option and the warm-start chain, whether
// the potentials are kept, and the thread counts where the numbers depend on them (large
// systems). What is computed from the sweep afterwards (RAOs from the mass and damping, the drift
// and field points from the potentials, the formats of the files) is not in it: a resumed run
// with another mass writes what an uninterrupted run with that mass writes.
//
// The policy (README, "solve"): --resume with a checkpoint whose fingerprint differs is refused,
// naming the file and every field that differs, then and now; without --resume an existing
// checkpoint is refused too (hours of work are never thrown away by a forgotten flag: resume it
// or delete it); --resume without a checkpoint solves the whole run (a batch job may always pass
// it). One process only: under mpirun no checkpoint is written (apps/ refuses --resume there).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cancellation.hpp"
#include "core/record_file.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_sweep.hpp"
#include "run/run_file.hpp"

namespace hydrobem::run {

inline constexpr std::string_view kCheckpointMagic = "hydrobem sweep checkpoint\n";
inline constexpr std::uint32_t kCheckpointFormat = 1;

// One field of a fingerprint: "frequencies", "33, 1.25664 to 31.4159 rad/s", SHA-256 (32 bytes).
struct FingerprintField {
  std::string name;
  std::string summary;
  std::string digest;
};
using SweepFingerprint = std::vector<FingerprintField>;

// The fingerprint of the sweep of `request` on `surface` with `options` (see above).
SweepFingerprint sweep_fingerprint(const panel::BoundarySurface& surface,
                                   const panel::SweepRequest& request,
                                   const panel::SolverOptions& options, bool with_potentials);

// What every solved frequency of that sweep holds: matrices of `modes` rows, `headings`
// columns, and with the potentials `body_panels` rows in each of `classes` symmetry classes.
struct SweepShape {
  int modes = 0;
  std::size_t headings = 0;
  std::size_t body_panels = 0;
  int classes = 1;
  bool with_potentials = false;
};
SweepShape sweep_shape(const panel::BoundarySurface& surface, const panel::SweepRequest& request,
                       bool with_potentials);

// <output folder>/<prefix>.checkpoint
std::filesystem::path checkpoint_path(const RunSpec& spec);

// The finished units of the checkpoint at `path`, by unit index (run::unit_of), each as the
// sweep of that unit alone; std::nullopt for a checkpoint torn before its fingerprint was on the
// disk (killed at once: nothing in it). Throws InputError naming the file: for a fingerprint other
// than `fingerprint` (every field that differs, then and now), a corrupt record (its byte
// offset), and a record that does not fit the sweep (a unit beyond it, twice, or of another shape).
// `end` is set to where the good records end.
std::optional<std::map<std::size_t, panel::SweepResult>> read_checkpoint(
    const std::filesystem::path& path, const SweepFingerprint& fingerprint,
    const panel::SweepRequest& request, std::size_t chain, const SweepShape& shape,
    std::uint64_t* end = nullptr);

// The checkpoint of one run, as `hydrobem solve` uses it: made before the run, given to
// run_case, which opens it once the surface is built and records each finished unit; asked
// afterwards what it kept, and removed once the files are written (or once the run is refused
// after its sweep, by the plausibility guards or for want of a solved frequency: solving it
// again would give the same).
class SweepCheckpoint {
 public:
  SweepCheckpoint(std::filesystem::path path, bool resume) : path_(std::move(path)), resume_(resume) {}

  // Starts the checkpoint of this sweep, or with `resume` takes back the finished units of the one
  // there (read_checkpoint), returned by unit index; InputError without `resume` when a
  // checkpoint is there (the policy above), or when the folder or the file cannot be written.
  std::map<std::size_t, panel::SweepResult> open(const SweepFingerprint& fingerprint,
                                                 const panel::SweepRequest& request,
                                                 std::size_t chain, const SweepShape& shape);
  // Appends finished unit `unit` (its index in the whole request) and flushes it to the disk.
  void record(std::size_t unit, const panel::SweepResult& part);

  const std::filesystem::path& path() const { return path_; }
  std::size_t resumed_steps() const { return resumed_steps_; }  // taken back by open()
  std::size_t resumed_frequencies() const { return resumed_frequencies_; }
  std::size_t kept_steps() const { return kept_steps_; }  // in the file now, resumed included
  std::size_t kept_frequencies() const { return kept_frequencies_; }
  // The limits among the kept steps.
  std::size_t kept_limits() const { return kept_steps_ - kept_frequencies_; }
  // Every step of the sweep kept: solving the run again would only repeat it.
  bool complete() const;

  // Removes the file (after the run's files are written); the reason when it cannot.
  std::optional<std::string> remove();

 private:
  std::filesystem::path path_;
  bool resume_ = false;
  panel::SweepRequest request_;
  std::size_t chain_ = 1;
  bool with_potentials_ = false;
  std::optional<RecordWriter> writer_;
  std::size_t resumed_steps_ = 0, resumed_frequencies_ = 0, kept_steps_ = 0, kept_frequencies_ = 0;
};

// The sweep of `request` on `surface` through `checkpoint`: its finished units taken back, the
// others solved (panel::solve_sweep, as one request of whole chains, so each starts as it would
// have) and recorded as they finish; the whole sweep returned in request order, as
// solve_sweep(request) would. `progress` counts the resumed steps as done; a cancellation throws
// Cancelled with the frequencies finished, resumed ones included.
panel::SweepResult checkpointed_sweep(SweepCheckpoint& checkpoint,
                                      const panel::BoundarySurface& surface,
                                      const panel::SweepRequest& request,
                                      const panel::SolverOptions& options, bool with_potentials,
                                      const panel::SweepProgress& progress,
                                      const Cancellation* cancel);

}  // namespace hydrobem::run
