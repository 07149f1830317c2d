#pragma once
// Options of the frequency-domain panel solver, with their defaults and one validate() that names
// the field, its value and the rule it breaks (EXAMPLES.md: Ceres' Solver::Options).
#include <limits>
#include <string>
#include <string_view>

namespace hydrobem::panel {

// How the linear system of each symmetry class is solved: the dense LU (panel/dense_lu.hpp), or
// GMRES on the class operator preconditioned by the LU of its near field (panel/gmres.hpp,
// panel/near_field_preconditioner.hpp), or the one of the two that is faster for the system's
// size and the water depth (kIterativeSystemSizeDeep, kIterativeSystemSizeFiniteDepth); Auto
// falls back to the dense LU for a frequency whose GMRES does not converge, where the dense
// matrices fit in memory (panel/class_system_solver.hpp).
enum class SolveMethod { Direct, Iterative, Auto };
std::string_view to_string(SolveMethod method);  // "direct" | "iterative" | "auto"
// InputError (field "method") for any other word.
SolveMethod solve_method_from_string(std::string_view text);

// SolveMethod::Auto solves systems of more unknowns per symmetry class than these iteratively, on
// compressed operators, and the rest by the dense LU. Measured on the 2-core development machine
// (bench/RESULTS.md, "the automatic choice measured with the compressed operator", issue 17; one
// frequency, 19 headings, one thread, the Esso Osaka hull and the peers' hemispheres): in deep
// water the dense LU is faster up to about 3000 unknowns (Esso Osaka 2255: 3.2 s against 4.3 s;
// 3037: 6.0 against 6.2; hemisphere 2268, 10 frequencies: 4.8 against 7.6) and GMRES faster above
// (3766: 9.4 against 7.5; hemisphere 3872: 18.6 against 9.9); in finite depth, where every
// influence entry carries the sea-bed images and costs several times a deep-water one, GMRES on
// the compressed operators samples fewer of them and is faster from a few hundred unknowns (the
// tank's 0.82 m: 593 unknowns 1.9 s against 1.5 s, 2255: 10.8 against 8.6, 3766: 28.8 against
// 12.4). The finite-depth bound is kept above the seed's 1000-panel tables (593 unknowns), whose
// frequencies beyond the mesh's resolution are ill-conditioned (there GMRES's answer leaves the
// LU's by up to 1.5 % of the largest excitation while both are under-resolved; within the
// resolution they agree to 7e-7 of it).
inline constexpr long kIterativeSystemSizeDeep = 3500;
inline constexpr long kIterativeSystemSizeFiniteDepth = 2000;

// The iterative method's class operators are compressed (hierarchical matrices,
// panel/hierarchical_matrix.hpp) for systems of more unknowns than this, dense below: GMRES on the
// compressed operators was faster than on the dense matrices from 1159 unknowns up in both depths
// (1.5 Hz, 19 headings: deep 2.0 s against 2.4, the tank 4.2 against 5.6) and at 593 in the tank
// (1.5 against 2.1), and stores 3-4 times less (bench/RESULTS.md, issue 17).
inline constexpr long kCompressedSystemSize = 1000;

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
  // Size of generated lid panels (m); 0 = twice the median size of the body panels
  // (panel/boundary_surface.cpp, kLidSizeFactor).
  double lid_panel_size = 0.0;
  // Target relative error of the quadrature of the wave part over one panel.
  double quadrature_tolerance = 1e-4;
  // Refuse a run whose matrices would need more memory than this (bytes); 0 = 80% of RAM.
  double memory_limit_bytes = 0.0;
  // Frequencies (iterative method: warm-start chains) solved at once by solve_sweep, each on one
  // thread, instead of one after another with the threads inside (panel/frequency_sweep.hpp);
  // 0 = automatic: as many as the OpenMP threads for small systems if memory allows, else 1.
  int concurrent_frequencies = 0;

  // The linear solver of every class system (SolveMethod above), and Auto's sizes (unknowns per
  // symmetry class) above which it solves iteratively, in deep and in finite depth.
  SolveMethod method = SolveMethod::Auto;
  long iterative_above_deep = kIterativeSystemSizeDeep;
  long iterative_above_finite_depth = kIterativeSystemSizeFiniteDepth;
  // Iterative method: GMRES stops for a right-hand side b once ||b - A x|| <= tolerance ||b||
  // (2-norm; docs/theory.md, "Iterative solver", for how this bounds the error of A, B and X);
  // a frequency whose systems do not get there in max_iterations is a failed frequency.
  double iterative_tolerance = 1e-8;
  int iterative_max_iterations = 300;
  int iterative_restart = 50;  // Krylov vectors kept per right-hand side before a restart
  // Panels i, j are near (their entry goes into the preconditioner's sparse matrix) when their
  // centroids are closer than near_field_factor * (size_i + size_j) (panel/near_field_pattern.hpp).
  double near_field_factor = 0.75;
  // Iterative method: compressed class operators above this many unknowns per class
  // (kCompressedSystemSize), each far block within compression_tolerance of its Frobenius norm
  // (adaptive cross approximation, docs/theory.md, "Compressed far field").
  long compressed_above = kCompressedSystemSize;
  double compression_tolerance = 1e-6;

  // Throws InputError("", 0, "<field>", "<value> ...: <rule>") for the first field out of range.
  void validate() const;
};

// Whether the class systems of `unknowns` unknowns are solved iteratively under `options`.
bool solves_iteratively(const SolverOptions& options, long unknowns);
// Whether they are solved iteratively on compressed operators (above options.compressed_above).
bool uses_compressed_operators(const SolverOptions& options, long unknowns);

}  // namespace hydrobem::panel
