#pragma once
// A run over many frequencies: the zero- and infinite-frequency limits, then the frequencies. A
// frequency that fails (singular matrix, no memory) is recorded with its reason and the sweep
// goes on; failures are reported together at the end (EXAMPLES.md: Capytaine's Failed*Result).
//
// Large systems are solved one frequency after another, each one's assembly and factorisation
// multithreaded (on compressed operators with OpenBLAS held to one thread for the step: their
// block products are spread over the OpenMP threads already). Small ones (at most kConcurrentSystemSize unknowns per symmetry class) are each
// solved on one thread, the limits and the frequencies several at once, one per OpenMP thread:
// the threads of one small LU wait on each other more than they work, whereas separate
// frequencies share nothing (SolverOptions::concurrent_frequencies; automatic by default, and
// only as many at once as the memory limit allows). Either way the results come in the order of
// the request and the progress counts up one step at a time.
//
// Warm-start chains (iterative method): the frequencies are cut into chains of kWarmStartChain
// consecutive ones of the request (the last one may be shorter). A chain starts from zero; each
// later frequency of it starts GMRES from the solution of the one before (panel/gmres.hpp: a
// guess is used only where it helps). The chains, not the frequencies, are what runs
// concurrently, each chain's frequencies one after another. So which frequency starts a
// frequency depends on the request alone, never on the threads or on how a run shares its
// frequencies among processes (run/frequency_distribution.hpp gives whole chains to each rank).
//
// The frequencies' dense matrices share their Rankine parts (1/r + 1/r', panel/influence_matrices.hpp
// RankineInfluences): a sweep of two or more frequencies solved by the dense LU computes them once,
// before the first frequency, when they fit in memory beside the frequencies' own matrices
// (keeps_rankine_parts); the matrices are the same bits either way.
//
// A small system's results therefore do not depend on the thread count, nor on the chains other
// than its own, so a run may spread its chains over processes and still write the bytes of one;
// a large one's do, at round-off, since OpenBLAS's threaded LU and products round differently
// with different thread counts (measured with OpenBLAS 0.3.21): the same bytes need the same
// OMP_NUM_THREADS in every process (README: Many machines).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/cancellation.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_solver.hpp"

namespace hydrobem::panel {

// The largest system (unknowns per symmetry class) whose frequencies run concurrently by default.
// Measured on the 2-core development machine (bench/RESULTS.md, issue 19): two at once took 8-14 %
// less CPU and wall time than one after another at 968, 1936, 2048 and 3872 unknowns; beyond,
// untried, the threaded LU of one large system is efficient and the memory would double.
inline constexpr long kConcurrentSystemSize = 4000;

// Frequencies per warm-start chain of the iterative method. Measured on the 2-core development
// machine (bench/RESULTS.md, issue 17, "warm-start chains"): starting every frequency from the
// one before saved 7.6 % of the GMRES steps on a 1200-panel hemisphere (16 frequencies) and
// 0.8-2.4 % on the 2000-panel Esso Osaka hull (8 frequencies 0.2 and 0.05 Hz apart); chains of
// 4 keep 5.9 % and 0.5-2.1 %, and still leave 11 units (the limits and 9 chains) of a 33-frequency
// run to share among the threads or the ranks (chains of 8: 7).
inline constexpr std::size_t kWarmStartChain = 4;

struct SweepRequest {
  std::vector<double> omega;         // rad/s, > 0
  std::vector<double> headings_deg;  // wave headings (deg)
  bool zero_frequency_limit = true;      // compute A(0) (deep water only, for now)
  bool infinite_frequency_limit = true;  // compute A(inf) (deep water only, for now)
};

struct FailedFrequency {
  double omega = 0.0;
  std::string reason;
};

struct SweepResult {
  std::vector<FrequencyResult> solved;  // in the order of the request, failed ones left out
  std::optional<Eigen::MatrixXd> added_mass_zero;      // modes x modes
  std::optional<Eigen::MatrixXd> added_mass_infinite;
  std::vector<FailedFrequency> failed;
};

// Called after each step with (steps done, steps in all); steps are the frequencies and limits.
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

// Called once a unit is finished (each limit, then each warm-start chain: `unit` counts them in
// that order, from 0) with what its steps gave: its limit, or its chain's solved and failed
// frequencies (as SweepResult holds them). A unit cut short by a cancellation or an error is not
// reported. For a caller that keeps the finished units as they come (run/sweep_checkpoint.hpp).
using SweepUnitDone = std::function<void(std::size_t unit, const SweepResult& part)>;

// With `cancel`, it is asked before each step (the limits, then each frequency: a frequency
// already started is finished); once requested, the sweep throws Cancelled with the number of
// frequencies of request.omega finished and their total. `progress` is called from one thread at
// a time, and so is `unit_done` (the two may run at once); what they throw stops the sweep (no
// further step is started) and is thrown by it.
SweepResult solve_sweep(const BoundarySurface& surface, const SweepRequest& request,
                        const SolverOptions& options, const SweepProgress& progress = {},
                        const Cancellation* cancel = nullptr, const SweepUnitDone& unit_done = {});

// The frequencies per warm-start chain for this surface and these options: kWarmStartChain
// when its frequencies' systems are solved iteratively, else 1 (the direct method has no start
// vector: every frequency is a chain of its own).
std::size_t warm_start_chain(const BoundarySurface& surface, const SolverOptions& options);

// The frequency (index into SweepRequest::omega) whose solution starts frequency `frequency`'s
// GMRES in chains of `chain` frequencies: the one before it, or none at the start of a chain.
std::optional<std::size_t> warm_start_source(std::size_t frequency, std::size_t chain);

// True when solve_sweep solves each system of this surface on one thread (OpenMP and OpenBLAS):
// small systems by default (kConcurrentSystemSize), or options.concurrent_frequencies > 1.
bool single_threaded_systems(const BoundarySurface& surface, const SolverOptions& options);

// The threads whose count a sweep's numbers depend on: one of each for small systems (each solved
// on one thread: single_threaded_systems), else the process's OpenMP threads and OpenBLAS's
// (OpenBLAS's threaded LU and products round differently by thread count).
struct SweepThreads {
  int openmp = 1;
  int blas = 1;
};
SweepThreads sweep_threads(const BoundarySurface& surface, const SolverOptions& options);

// How many units (limits and warm-start chains) solve_sweep solves at once for this surface,
// these options and `units` units.
int concurrent_frequencies(const BoundarySurface& surface, const SolverOptions& options,
                           std::size_t units);

// Whether solve_sweep keeps the Rankine parts of the dense matrices for its `frequencies`
// frequencies, `concurrent` of them at once: with two or more frequencies on the dense LU, when
// the kept parts and the concurrent frequencies' matrices fit in memory_limit_bytes(options).
bool keeps_rankine_parts(const BoundarySurface& surface, const SolverOptions& options,
                         std::size_t frequencies, int concurrent);

}  // namespace hydrobem::panel
