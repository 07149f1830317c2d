#pragma once
// Dense complex LU factorisation through LAPACK (zgetrf/zgetrs of OpenBLAS, multithreaded).
// One factorisation per frequency serves every right-hand side: the 6 radiation problems and
// all diffraction headings (DESIGN.md, "Where the speed comes from"). The factorisation rejects a
// matrix with a NaN (LAPACKE's check); the solves check only the right-hand sides (zgetrs_work:
// no second scan of the factors).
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

}  // namespace hydrobem::panel
