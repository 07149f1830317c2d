#include "panel/solver_options.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace hydrobem::panel {
namespace {
[[noreturn]] void reject(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << value << " is invalid: " << rule;
  throw InputError("", 0, field, message.str());
}
}  // namespace

void SolverOptions::validate() const {
  if (!(rho > 0.0) || !std::isfinite(rho)) reject("rho", rho, "must be a positive density (kg/m^3)");
  if (!(g > 0.0) || !std::isfinite(g)) reject("g", g, "must be positive (m/s^2)");
  if (!(depth > 0.0)) reject("depth", depth, "must be positive (m), or infinite for deep water");
  if (!(lid_panel_size >= 0.0)) reject("lid_panel_size", lid_panel_size, "must be >= 0 (0 = automatic)");
  if (!(quadrature_tolerance > 0.0 && quadrature_tolerance < 0.1)) {
    reject("quadrature_tolerance", quadrature_tolerance, "must lie in (0, 0.1)");
  }
  if (!(memory_limit_bytes >= 0.0)) reject("memory_limit_bytes", memory_limit_bytes, "must be >= 0");
  if (concurrent_frequencies < 0) {
    reject("concurrent_frequencies", concurrent_frequencies, "must be >= 0 (0 = automatic)");
  }
  if (!(iterative_tolerance >= 1e-14 && iterative_tolerance <= 1e-3)) {
    reject("iterative_tolerance", iterative_tolerance,
           "must lie in [1e-14, 1e-3] (a relative residual)");
  }
  if (iterative_max_iterations < 1) {
    reject("iterative_max_iterations", iterative_max_iterations, "must be >= 1");
  }
  if (iterative_restart < 1) reject("iterative_restart", iterative_restart, "must be >= 1");
  if (!(near_field_factor >= 0.0 && near_field_factor <= 10.0)) {
    reject("near_field_factor", near_field_factor, "must lie in [0, 10] (0: the diagonal only)");
  }
  if (iterative_above_deep < 0) reject("iterative_above_deep", iterative_above_deep, "must be >= 0");
  if (iterative_above_finite_depth < 0) {
    reject("iterative_above_finite_depth", iterative_above_finite_depth, "must be >= 0");
  }
  if (compressed_above < 0) reject("compressed_above", compressed_above, "must be >= 0");
  if (!(compression_tolerance >= 1e-12 && compression_tolerance <= 1e-3)) {
    reject("compression_tolerance", compression_tolerance,
           "must lie in [1e-12, 1e-3] (a relative error per block)");
  }
}

std::string_view to_string(SolveMethod method) {
  switch (method) {
    case SolveMethod::Direct: return "direct";
    case SolveMethod::Iterative: return "iterative";
    case SolveMethod::Auto: return "auto";
  }
  return "auto";
}

SolveMethod solve_method_from_string(std::string_view text) {
  for (SolveMethod m : {SolveMethod::Direct, SolveMethod::Iterative, SolveMethod::Auto}) {
    if (text == to_string(m)) return m;
  }
  throw InputError("", 0, "method",
                   "'" + std::string(text) + "' is not one of: direct, iterative, auto");
}

bool solves_iteratively(const SolverOptions& options, long unknowns) {
  switch (options.method) {
    case SolveMethod::Direct: return false;
    case SolveMethod::Iterative: return true;
    case SolveMethod::Auto:
      return unknowns > (std::isfinite(options.depth) ? options.iterative_above_finite_depth
                                                      : options.iterative_above_deep);
  }
  return false;
}

bool uses_compressed_operators(const SolverOptions& options, long unknowns) {
  return solves_iteratively(options, unknowns) && unknowns > options.compressed_above;
}

}  // namespace hydrobem::panel
