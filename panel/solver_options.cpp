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
}

}  // namespace hydrobem::panel
