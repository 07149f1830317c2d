#pragma once
// Eigen vectors and matrices as fresh numpy arrays (row-major copies), shared by the bindings.
#include <pybind11/numpy.h>

#include <Eigen/Core>

namespace hydrobem::python {

inline pybind11::array_t<double> vector_array(const Eigen::VectorXd& v) {
  pybind11::array_t<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = v[i];
  return out;
}

inline pybind11::array_t<double> matrix_array(const Eigen::MatrixXd& m) {
  pybind11::array_t<double> out({m.rows(), m.cols()});
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.mutable_at(i, j) = m(i, j);
  }
  return out;
}

}  // namespace hydrobem::python
