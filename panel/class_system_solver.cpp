#include "panel/class_system_solver.hpp"

#include <algorithm>
#include <sstream>

#include "core/error.hpp"
#include "panel/class_operators.hpp"
#include "panel/dense_lu.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/gmres.hpp"
#include "panel/near_field_preconditioner.hpp"

namespace hydrobem::panel {

ClassSystemSolver::ClassSystemSolver(const BoundarySurface& surface, const SymmetryGroup& group,
                                     const GreenFunctionChoice& green,
                                     const std::vector<Eigen::MatrixXd>& source_multipliers,
                                     const SolverOptions& options,
                                     const RankineInfluences* rankine)
    : surface_(surface), group_(group), green_(green), rankine_(rankine), options_(options) {
  const long unknowns = system_unknowns(surface, green);
  if (solves_iteratively(options, unknowns)) {
    if (options.method == SolveMethod::Auto) source_multipliers_ = source_multipliers;
    operators_ = make_class_operators(surface, group, green, source_multipliers, options);
    report_.method = SolveMethod::Iterative;
    report_.compression_ratio = 0.0;
    for (const ClassOperator& op : operators_) {
      report_.compression_ratio = std::max(report_.compression_ratio, op.compression_ratio);
      report_.operator_memory_bytes += op.memory_bytes;
    }
    report_.max_residual = 0.0;
  } else {
    systems_ = assemble(source_multipliers);
    report_.method = SolveMethod::Direct;
    const auto n = static_cast<double>(unknowns);
    report_.operator_memory_bytes =
        static_cast<double>(systems_.size()) * n * n * sizeof(std::complex<double>);
  }
}

void ClassSystemSolver::assemble_dense() {
  operators_.clear();  // the later classes' right-hand sides come from the dense assembly
  systems_ = assemble(source_multipliers_);
  source_multipliers_.clear();
  const auto n = static_cast<double>(system_unknowns(surface_, green_));
  report_.operator_memory_bytes +=
      static_cast<double>(systems_.size()) * n * n * sizeof(std::complex<double>);
}

std::vector<ClassSystem> ClassSystemSolver::assemble(
    const std::vector<Eigen::MatrixXd>& source_multipliers) const {
  return rankine_ ? assemble_influence_matrices(surface_, group_, green_, source_multipliers, *rankine_)
                  : assemble_influence_matrices(surface_, group_, green_, source_multipliers);
}

const Eigen::MatrixXcd& ClassSystemSolver::source_product(int cls) const {
  const auto c = static_cast<std::size_t>(cls);
  return operators_.empty() ? systems_.at(c).source_product : operators_.at(c).source_product;
}

Eigen::MatrixXcd ClassSystemSolver::solve(int cls, const Eigen::MatrixXcd& rhs,
                                          const Eigen::MatrixXcd* initial_guess) {
  const auto c = static_cast<std::size_t>(cls);
  if (report_.method == SolveMethod::Direct) {
    // Single-precision LU and refinement in double: the matrix is moved in and consumed.
    return solve_with_refinement(std::move(systems_.at(c).system), rhs).solution;
  }
  ClassOperator& op = operators_.at(c);
  HYDROBEM_VERIFY(op.apply, "class " << cls << " solved twice");
  const NearFieldPreconditioner preconditioner(op.near_field);
  GmresOptions gmres;
  gmres.tolerance = options_.iterative_tolerance;
  gmres.restart = options_.iterative_restart;
  gmres.max_iterations = options_.iterative_max_iterations;
  GmresResult solved = solve_gmres(
      op.apply,
      [&preconditioner](const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y) { preconditioner.apply(x, y); },
      rhs, gmres, initial_guess);
  op = ClassOperator{};  // the matrix's memory back before the next class
  report_.iterations.push_back(
      solved.iterations.empty() ? 0 : *std::max_element(solved.iterations.begin(), solved.iterations.end()));
  report_.max_residual = std::max(report_.max_residual, solved.max_residual());
  if (!solved.all_converged()) {
    if (options_.method == SolveMethod::Auto &&
        influence_memory_bytes(surface_, group_) <= memory_limit_bytes(options_)) {
      report_.direct_fallback = true;
      report_.method = SolveMethod::Direct;
      assemble_dense();
      return solve_with_refinement(std::move(systems_.at(c).system), rhs).solution;
    }
    std::size_t failed = 0;
    for (bool ok : solved.converged) failed += ok ? 0 : 1;
    std::ostringstream message;
    message.precision(3);
    message << "the iterative solver did not converge: " << failed << " of " << rhs.cols()
            << " right-hand sides of symmetry class " << cls << " kept a relative residual up to "
            << solved.max_residual() << " (tolerance " << gmres.tolerance << ") after "
            << gmres.max_iterations << " GMRES iterations";
    throw NumericalError(message.str());
  }
  return std::move(solved.solution);
}

}  // namespace hydrobem::panel
