#pragma once
// Dense complex linear systems through LAPACK (OpenBLAS, multithreaded).
//
// DenseLU: the double-precision LU factorisation (zgetrf/zgetrs). One factorisation serves every
// right-hand side: the 6 radiation problems and all diffraction headings (DESIGN.md, "Where the
// speed comes from"). The factorisation rejects a matrix with a NaN (LAPACKE's check); the solves
// check only the right-hand sides (zgetrs_work: no second scan of the factors).
//
// solve_with_refinement: the same solution for about half the factorisation time, by mixed-
// precision iterative refinement (Buttari, Dongarra, Langou, Langou, Luszczek & Kurzak 2007,
// "Mixed precision iterative refinement techniques for the solution of dense linear systems",
// Int. J. High Perf. Comput. Appl. 21:457-466; LAPACK's zcgesv). The LU is computed in single
// precision (cgetrf: twice the flop rate of zgetrf, half the memory traffic), then
//     r_k = b - A x_k (double),  solve A_single d_k = r_k,  x_{k+1} = x_k + d_k,
// converges to the double-precision solution by a factor of about cond(A) * 6e-8 per step. Every
// column is refined until its last correction is below kRefinementTolerance of the column's
// largest entry, so the result agrees with DenseLU's to round-off (forward error of either ~
// cond(A) * 1e-16). Where it does not converge (cond(A) near 1e7 or beyond, e.g. at an
// irregular frequency without the lid) it falls back to DenseLU on the same matrix: never a
// less accurate answer, only a slower one.
#include <vector>

#include <Eigen/Core>

namespace hydrobem::panel {

class DenseLU {
 public:
  // Factorises `matrix` in place (it is moved in). Throws NumericalError naming the pivot when
  // the matrix is singular.
  explicit DenseLU(Eigen::MatrixXcd matrix);
  // Solves A X = B for all columns of B at once.
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& rhs) const;
  Eigen::Index size() const { return lu_.rows(); }

 private:
  Eigen::MatrixXcd lu_;
  std::vector<int> pivots_;
};

// A refinement step is the last once every column's correction is below this fraction of the
// column's largest entry (the error left after it is smaller still by the contraction factor).
inline constexpr double kRefinementTolerance = 1e-14;
// Steps before the refinement counts as failed (it then falls back to DenseLU); with the
// contraction factor below 1e-3 of a well-conditioned system it takes 3-5.
inline constexpr int kMaxRefinementSteps = 12;

struct RefinedSolution {
  Eigen::MatrixXcd solution;
  int steps = 0;              // refinement steps taken (0 when it fell back)
  bool fell_back = false;     // true: DenseLU solved it (refinement did not converge)
};

// Solves A X = B for all columns of B by the single-precision LU and refinement in double (see
// the header comment); `matrix` is moved in and consumed. Throws NumericalError when the matrix is
// singular (in double precision).
RefinedSolution solve_with_refinement(Eigen::MatrixXcd matrix, const Eigen::MatrixXcd& rhs);

}  // namespace hydrobem::panel
