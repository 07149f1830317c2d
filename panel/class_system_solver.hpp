#pragma once
// The linear systems of one frequency (or limit), one per symmetry class, and how they are
// solved (SolverOptions::method): by the dense LU with single-precision factorisation and
// refinement (panel/dense_lu.hpp), or by GMRES (panel/gmres.hpp) on the class operators
// (panel/class_operators.hpp) preconditioned by the LU of their near field
// (panel/near_field_preconditioner.hpp). What was done is kept in a SolverReport. Under
// SolveMethod::Auto a class whose GMRES does not converge is solved by the dense LU instead, and
// so are the classes after it (the dense matrices are assembled for all of them at once), when
// they fit in memory: near a frequency beyond the mesh's resolution the class system can be too
// ill-conditioned for the near-field preconditioner (bench/RESULTS.md, issue 17), while the LU
// answers whatever the conditioning.
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "panel/boundary_surface.hpp"
#include "panel/class_operator.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/solver_options.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {

// How the systems of one frequency were solved.
struct SolverReport {
  SolveMethod method = SolveMethod::Direct;  // as used: Direct or Iterative
  // Auto only: GMRES did not converge on a class (its steps and residual are in `iterations` and
  // `max_residual`) and that class and the later ones were solved by the dense LU.
  bool direct_fallback = false;
  // Iterative: per symmetry class, the most GMRES steps any of its right-hand sides took.
  std::vector<int> iterations;
  // Iterative: the largest final ||b - A x|| / ||b|| over the classes' right-hand sides; NaN for
  // the direct method (solved to round-off).
  double max_residual = std::numeric_limits<double>::quiet_NaN();
  // Of the class operators: stored entries over unknowns^2 (the largest over the classes; 1 for
  // the dense matrices) and the bytes of all of them.
  double compression_ratio = 1.0;
  double operator_memory_bytes = 0.0;
};

class ClassSystemSolver {
 public:
  // Assembles (direct) or builds the operators of (iterative) every class's system;
  // source_multipliers[c] as for assemble_influence_matrices. `rankine`, when given (Kind::Wave,
  // built for this surface and group), holds the dense matrices' Rankine parts.
  ClassSystemSolver(const BoundarySurface& surface, const SymmetryGroup& group,
                    const GreenFunctionChoice& green,
                    const std::vector<Eigen::MatrixXd>& source_multipliers,
                    const SolverOptions& options, const RankineInfluences* rankine = nullptr);

  // S times class c's source multipliers: (Nb + Nl) x m_c.
  const Eigen::MatrixXcd& source_product(int cls) const;
  // Solves class c's system for the columns of rhs; `initial_guess` (same shape, may be null)
  // starts GMRES (the direct method ignores it). Each class is solved once: its matrix or
  // operator is released afterwards. Throws NumericalError for a singular matrix or, iterative,
  // when a right-hand side does not reach the tolerance in options.iterative_max_iterations
  // (under SolveMethod::Auto only when the dense matrices do not fit in memory either).
  Eigen::MatrixXcd solve(int cls, const Eigen::MatrixXcd& rhs,
                         const Eigen::MatrixXcd* initial_guess = nullptr);
  const SolverReport& report() const { return report_; }

 private:
  // The dense matrices of every class, for the direct method or Auto's fallback.
  void assemble_dense();
  // The dense matrices with these multipliers, with the kept Rankine parts when given.
  std::vector<ClassSystem> assemble(const std::vector<Eigen::MatrixXd>& source_multipliers) const;

  const BoundarySurface& surface_;
  const SymmetryGroup& group_;
  GreenFunctionChoice green_;
  std::vector<Eigen::MatrixXd> source_multipliers_;  // kept for Auto's fallback only
  const RankineInfluences* rankine_;
  SolverOptions options_;
  std::vector<ClassSystem> systems_;      // direct
  std::vector<ClassOperator> operators_;  // iterative
  SolverReport report_;
};

}  // namespace hydrobem::panel
