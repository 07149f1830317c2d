#include "panel/frequency_sweep.hpp"

#include <cmath>
#include <new>

#include "core/error.hpp"

namespace hydrobem::panel {

SweepResult solve_sweep(const BoundarySurface& surface, const SweepRequest& request,
                        const SolverOptions& options, const SweepProgress& progress,
                        const Cancellation* cancel) {
  options.validate();
  check_memory(surface, options);
  // In finite depth the limits use the sea-bed image series (A(0) renormalised:
  // green/finite_depth_limits.hpp).
  const bool zero_limit = request.zero_frequency_limit;
  const bool infinite_limit = request.infinite_frequency_limit;
  const std::size_t total =
      request.omega.size() + (zero_limit ? 1 : 0) + (infinite_limit ? 1 : 0);
  std::size_t done = 0;
  auto step_done = [&] {
    ++done;
    if (progress) progress(done, total);
  };
  SweepResult result;
  auto stop_if_cancelled = [&] {
    if (cancel && cancel->requested()) {
      throw Cancelled(result.solved.size() + result.failed.size(), request.omega.size(),
                      "frequencies");
    }
  };
  stop_if_cancelled();
  if (zero_limit) {
    result.added_mass_zero =
        limit_added_mass(surface, GreenFunctionChoice::Kind::ZeroFrequency, options);
    step_done();
  }
  stop_if_cancelled();
  if (infinite_limit) {
    result.added_mass_infinite =
        limit_added_mass(surface, GreenFunctionChoice::Kind::InfiniteFrequency, options);
    step_done();
  }
  for (double omega : request.omega) {
    stop_if_cancelled();
    try {
      result.solved.push_back(solve_frequency(surface, omega, request.headings_deg, options));
    } catch (const NumericalError& e) {
      result.failed.push_back({omega, e.what()});
    } catch (const std::bad_alloc&) {
      result.failed.push_back({omega, "out of memory"});
    }
    step_done();
  }
  return result;
}

}  // namespace hydrobem::panel
