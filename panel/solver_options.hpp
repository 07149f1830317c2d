#pragma once
// Options of the frequency-domain panel solver, with their defaults and one validate() that names
// the field, its value and the rule it breaks (EXAMPLES.md: Ceres' Solver::Options).
#include <limits>
#include <string>

namespace hydrobem::panel {

struct SolverOptions {
  double rho = 1025.0;  // fluid density (kg/m^3)
  double g = 9.80665;   // gravity (m/s^2)
  double depth = std::numeric_limits<double>::infinity();  // water depth h (m); inf = deep
  // Solve the 2 or 4 symmetric/antisymmetric sub-problems of a mesh with symmetry planes instead
  // of the whole body (same results to round-off, 4 or 16 times less LU work).
  bool use_symmetry = true;
  // Remove irregular frequencies with interior waterplane (lid) panels: the lid panels of the mesh
  // when it has them, else a lid generated from the waterline (extended boundary integral
  // equation, see panel/influence_matrices.hpp).
  bool remove_irregular_frequencies = true;
  // Size of generated lid panels (m); 0 = the median size of the body panels.
  double lid_panel_size = 0.0;
  // Target relative error of the quadrature of the wave part over one panel.
  double quadrature_tolerance = 1e-4;
  // Refuse a run whose matrices would need more memory than this (bytes); 0 = 80% of RAM.
  double memory_limit_bytes = 0.0;
  // Frequencies solved at once by solve_sweep, each on one thread, instead of one after another
  // with the threads inside each (panel/frequency_sweep.hpp); 0 = automatic: as many as there are
  // OpenMP threads when one frequency's systems are small and the memory allows, else 1.
  int concurrent_frequencies = 0;

  // Throws InputError("", 0, "<field>", "<value> ...: <rule>") for the first field out of range.
  void validate() const;
};

}  // namespace hydrobem::panel
