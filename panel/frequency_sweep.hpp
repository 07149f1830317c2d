#pragma once
// A run over many frequencies: the zero- and infinite-frequency limits, then every frequency in
// turn (each one's assembly and factorisation are multithreaded). A frequency that fails
// (singular matrix, no memory) is recorded with its reason and the sweep goes on; failures are
// reported together at the end (EXAMPLES.md: Capytaine's Failed*Result).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/cancellation.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_solver.hpp"

namespace hydrobem::panel {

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

// With `cancel`, it is asked before each step (the limits, then each frequency: a frequency
// already started is finished); once requested, the sweep throws Cancelled with the number of
// frequencies of request.omega finished and their total.
SweepResult solve_sweep(const BoundarySurface& surface, const SweepRequest& request,
                        const SolverOptions& options, const SweepProgress& progress = {},
                        const Cancellation* cancel = nullptr);

}  // namespace hydrobem::panel
