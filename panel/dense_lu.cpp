#include "panel/dense_lu.hpp"

#include <complex>
#include <string>

#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include "core/error.hpp"

namespace hydrobem::panel {

DenseLU::DenseLU(Eigen::MatrixXcd matrix) : lu_(std::move(matrix)) {
  HYDROBEM_VERIFY(lu_.rows() == lu_.cols(), "matrix is " << lu_.rows() << "x" << lu_.cols());
  const lapack_int n = static_cast<lapack_int>(lu_.rows());
  pivots_.resize(static_cast<std::size_t>(n));
  const lapack_int info =
      LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, lu_.data(), n, pivots_.data());
  if (info > 0) {
    throw NumericalError("influence matrix is singular: zero pivot at row " +
                         std::to_string(info) + " of " + std::to_string(n));
  }
  HYDROBEM_VERIFY(info == 0, "zgetrf argument " << -info << " invalid");
}

Eigen::MatrixXcd DenseLU::solve(const Eigen::MatrixXcd& rhs) const {
  HYDROBEM_VERIFY(rhs.rows() == lu_.rows(), "rhs has " << rhs.rows() << " rows");
  HYDROBEM_VERIFY(rhs.allFinite(), "right-hand side has a non-finite entry");
  Eigen::MatrixXcd x = rhs;
  const lapack_int n = static_cast<lapack_int>(lu_.rows());
  const lapack_int info =
      LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(x.cols()), lu_.data(),
                          n, pivots_.data(), x.data(), n);
  HYDROBEM_VERIFY(info == 0, "zgetrs argument " << -info << " invalid");
  return x;
}

}  // namespace hydrobem::panel
