#include "panel/frequency_sweep.hpp"

#include <cblas.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "panel/class_operators.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

// OpenBLAS's own thread count (global to the process) set to one for a scope when `one`, and
// restored after it: concurrent frequencies each factorise on their own thread.
class OneBlasThread {
 public:
  explicit OneBlasThread(bool one) : one_(one), previous_(openblas_get_num_threads()) {
    if (one_) openblas_set_num_threads(1);
  }
  ~OneBlasThread() {
    if (one_) openblas_set_num_threads(previous_);
  }
  OneBlasThread(const OneBlasThread&) = delete;
  OneBlasThread& operator=(const OneBlasThread&) = delete;

 private:
  bool one_;
  int previous_;
};

// One step's outcome (a limit's added mass or a frequency's), kept until all are done so that
// they are stored in request order.
struct Outcome {
  bool started = false;
  std::optional<Eigen::MatrixXd> limit;
  std::optional<FrequencyResult> solved;
  std::optional<FailedFrequency> failed;
  std::exception_ptr error;  // anything but the recorded failures: rethrown after the sweep
};

}  // namespace

std::size_t warm_start_chain(const BoundarySurface& surface, const SolverOptions& options) {
  GreenFunctionChoice wave;  // every frequency's: the lid counted (system_unknowns)
  wave.kind = GreenFunctionChoice::Kind::Wave;
  return solves_iteratively(options, system_unknowns(surface, wave)) ? kWarmStartChain : 1;
}

std::optional<std::size_t> warm_start_source(std::size_t frequency, std::size_t chain) {
  HYDROBEM_VERIFY(chain > 0, "warm-start chains of 0 frequencies");
  if (frequency % chain == 0) return std::nullopt;
  return frequency - 1;
}

bool single_threaded_systems(const BoundarySurface& surface, const SolverOptions& options) {
  if (options.concurrent_frequencies > 0) return options.concurrent_frequencies > 1;
  return static_cast<long>(surface.unknowns()) <= kConcurrentSystemSize;
}

SweepThreads sweep_threads(const BoundarySurface& surface, const SolverOptions& options) {
  if (single_threaded_systems(surface, options)) return {};
  return {omp_get_max_threads(), openblas_get_num_threads()};
}

int concurrent_frequencies(const BoundarySurface& surface, const SolverOptions& options,
                           std::size_t units) {
  if (!single_threaded_systems(surface, options)) return 1;
  const int threads = omp_get_max_threads();
  const int wanted = options.concurrent_frequencies > 0 ? options.concurrent_frequencies : threads;
  // Never more than the units, the threads, or what the memory holds.
  const SymmetryGroup group(surface.symmetry);
  const double per_frequency = influence_memory_bytes(surface, group);
  const int fit = static_cast<int>(std::min(1e6, memory_limit_bytes(options) / per_frequency));
  return std::max(1, std::min({wanted, threads, fit, static_cast<int>(units)}));
}

bool keeps_rankine_parts(const BoundarySurface& surface, const SolverOptions& options,
                         std::size_t frequencies, int concurrent) {
  GreenFunctionChoice wave;
  wave.kind = GreenFunctionChoice::Kind::Wave;
  if (frequencies < 2 || solves_iteratively(options, system_unknowns(surface, wave))) return false;
  const SymmetryGroup group(surface.symmetry);
  return RankineInfluences::memory_bytes(surface, group) +
             concurrent * influence_memory_bytes(surface, group) <=
         memory_limit_bytes(options);
}

SweepResult solve_sweep(const BoundarySurface& surface, const SweepRequest& request,
                        const SolverOptions& options, const SweepProgress& progress,
                        const Cancellation* cancel, const SweepUnitDone& unit_done) {
  options.validate();
  check_memory(surface, options);
  // The steps: A(0) and A(inf) when asked for, then the frequencies. In finite depth the limits
  // use the sea-bed image series (A(0) renormalised: green/finite_depth_limits.hpp).
  std::vector<GreenFunctionChoice::Kind> limits;
  if (request.zero_frequency_limit) limits.push_back(GreenFunctionChoice::Kind::ZeroFrequency);
  if (request.infinite_frequency_limit) {
    limits.push_back(GreenFunctionChoice::Kind::InfiniteFrequency);
  }
  const std::size_t frequencies = request.omega.size();
  const std::size_t total = limits.size() + frequencies;
  std::size_t done = 0;
  auto step_done = [&] {
    ++done;
    if (progress) progress(done, total);
  };
  if (cancel && cancel->requested()) throw Cancelled(0, frequencies, "frequencies");

  // The units handed to the threads: each limit, then each warm-start chain.
  const std::size_t chain = warm_start_chain(surface, options);
  const std::size_t chains = (frequencies + chain - 1) / chain;
  const long limit_count = static_cast<long>(limits.size());
  const long unit_count = limit_count + static_cast<long>(chains);
  const bool one_thread_each = single_threaded_systems(surface, options);
  const int concurrent = concurrent_frequencies(surface, options, static_cast<std::size_t>(unit_count));
  const OneBlasThread blas_threads(one_thread_each);
  // Built on all the threads before the first step (the limits do not use it); without the
  // memory for it the frequencies compute their Rankine parts themselves.
  std::unique_ptr<const RankineInfluences> rankine;
  if (keeps_rankine_parts(surface, options, frequencies, concurrent)) {
    try {
      rankine = std::make_unique<const RankineInfluences>(surface, SymmetryGroup(surface.symmetry));
    } catch (const std::bad_alloc&) {  // rankine stays empty
    }
  }
  std::vector<Outcome> outcomes(total);
  std::atomic<bool> stop{false};  // an error that ends the sweep: start no further step
  // schedule(dynamic, 1) hands the units out in request order, so those started when a
  // cancellation arrives are the first ones (within a chain, its first frequencies).
#pragma omp parallel for schedule(dynamic, 1) num_threads(concurrent) if (concurrent > 1)
  for (long unit = 0; unit < unit_count; ++unit) {
    // This unit's own parallel regions (the ICV is this task's: nothing leaks out of the loop).
    if (one_thread_each) omp_set_num_threads(1);
    const auto first = static_cast<std::size_t>(
        unit < limit_count ? unit : limit_count + (unit - limit_count) * static_cast<long>(chain));
    const std::size_t end = unit < limit_count ? first + 1 : std::min(first + chain, total);
    std::size_t step = first;
    for (; step < end; ++step) {
      Outcome& outcome = outcomes[step];
      if (stop || (cancel && cancel->requested())) break;
      outcome.started = true;
      // The compressed operators' products spread their blocks over the OpenMP threads, each
      // block's zgemm on the thread that calls it (panel/hierarchical_matrix.cpp): OpenBLAS's own
      // threads would only spin beside them (bench/RESULTS.md, issue 17). Without one_thread_each
      // the steps run one at a time, so the process-wide setting is this step's.
      GreenFunctionChoice step_green;
      step_green.kind = step < limits.size() ? limits[step] : GreenFunctionChoice::Kind::Wave;
      const OneBlasThread compressed_blas(
          !one_thread_each && uses_compressed_operators(options, system_unknowns(surface, step_green)));
      if (step < limits.size()) {
        try {
          outcome.limit = limit_added_mass(surface, limits[step], options);
        } catch (...) {
          outcome.error = std::current_exception();
          stop = true;
        }
      } else {
        const std::size_t f = step - limits.size();
        const double omega = request.omega[f];
        try {
          // The frequency before in this chain starts the iterative solver, when it was solved.
          const std::optional<std::size_t> source = warm_start_source(f, chain);
          const FrequencyResult* before = nullptr;
          if (source && outcomes[limits.size() + *source].solved) {
            before = &*outcomes[limits.size() + *source].solved;
          }
          outcome.solved =
              solve_frequency(surface, omega, request.headings_deg, options, before, rankine.get());
        } catch (const NumericalError& e) {
          outcome.failed = FailedFrequency{omega, e.what()};
        } catch (const std::bad_alloc&) {
          outcome.failed = FailedFrequency{omega, "out of memory"};
        } catch (...) {
          outcome.error = std::current_exception();
          stop = true;
        }
      }
#pragma omp critical(hydrobem_sweep_progress)
      try {  // nothing may leave a parallel region by an exception
        step_done();
      } catch (...) {
        if (!outcome.error) outcome.error = std::current_exception();
        stop = true;
      }
    }
    const bool whole = step == end && std::none_of(outcomes.begin() + static_cast<long>(first),
                                                   outcomes.begin() + static_cast<long>(end),
                                                   [](const Outcome& o) { return bool(o.error); });
    if (unit_done && whole) {
      SweepResult part;
      for (std::size_t s = first; s < end; ++s) {
        const Outcome& o = outcomes[s];
        if (o.limit) {
          (limits[s] == GreenFunctionChoice::Kind::ZeroFrequency ? part.added_mass_zero
                                                                 : part.added_mass_infinite) = *o.limit;
        }
        if (o.solved) part.solved.push_back(*o.solved);
        if (o.failed) part.failed.push_back(*o.failed);
      }
      // A section of its own: a caller's slow write (a checkpoint flushed to the disk) does not
      // hold up the other threads' progress.
#pragma omp critical(hydrobem_sweep_unit_done)
      try {
        unit_done(static_cast<std::size_t>(unit), part);
      } catch (...) {
        Outcome& last = outcomes[end - 1];
        if (!last.error) last.error = std::current_exception();
        stop = true;
      }
    }
  }
  for (const Outcome& outcome : outcomes) {
    if (outcome.error) std::rethrow_exception(outcome.error);
  }
  const std::size_t finished = static_cast<std::size_t>(std::count_if(
      outcomes.begin() + limit_count, outcomes.end(), [](const Outcome& o) { return o.started; }));
  if (finished < frequencies ||
      std::any_of(outcomes.begin(), outcomes.begin() + limit_count,
                  [](const Outcome& o) { return !o.started; })) {
    throw Cancelled(finished, frequencies, "frequencies");
  }
  SweepResult result;
  for (std::size_t step = 0; step < total; ++step) {
    Outcome& outcome = outcomes[step];
    if (outcome.limit) {
      (limits[step] == GreenFunctionChoice::Kind::ZeroFrequency ? result.added_mass_zero
                                                                : result.added_mass_infinite) =
          std::move(*outcome.limit);
    }
    if (outcome.solved) result.solved.push_back(std::move(*outcome.solved));
    if (outcome.failed) result.failed.push_back(std::move(*outcome.failed));
  }
  return result;
}

}  // namespace hydrobem::panel
