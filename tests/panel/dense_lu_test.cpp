#include "panel/dense_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>

#include "core/error.hpp"

namespace hydrobem::panel {
namespace {

// Largest entry of |a - b| over the largest of |b|.
double max_relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// U diag(singular values) V^H with U, V random unitary matrices.
Eigen::MatrixXcd with_singular_values(const Eigen::VectorXd& singular_values) {
  const Eigen::Index n = singular_values.size();
  const Eigen::MatrixXcd u = Eigen::HouseholderQR<Eigen::MatrixXcd>(Eigen::MatrixXcd::Random(n, n)).householderQ();
  const Eigen::MatrixXcd v = Eigen::HouseholderQR<Eigen::MatrixXcd>(Eigen::MatrixXcd::Random(n, n)).householderQ();
  return u * singular_values.cast<std::complex<double>>().asDiagonal() * v.adjoint();
}

}  // namespace

TEST(DenseLU, SolvesSeveralRightHandSidesToRoundOff) {
  const int n = 200;
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Random(n, n);
  a.diagonal().array() += std::complex<double>(2.0 * n, 0.0);
  const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(n, 7);
  const Eigen::MatrixXcd b = a * x;
  const DenseLU lu(a);
  constexpr double kTolerance = 1e-12;  // well-conditioned matrix: round-off only
  EXPECT_LT((lu.solve(b) - x).norm() / x.norm(), kTolerance);
}

TEST(DenseLU, SingularMatrixIsANumericalError) {
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(3, 3);
  a(0, 0) = 1.0;
  EXPECT_THROW(DenseLU{a}, NumericalError);
}

TEST(RefinedSolve, MatchesTheDoublePrecisionLuToRoundOffAtConditionNumberTenThousand) {
  const int n = 300;
  const Eigen::VectorXd singular_values = (Eigen::VectorXd::LinSpaced(n, 0.0, -4.0) * std::log(10.0)).array().exp().matrix();
  const Eigen::MatrixXcd a = with_singular_values(singular_values);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(n, 11);
  const Eigen::MatrixXcd reference = DenseLU(a).solve(b);
  const RefinedSolution refined = solve_with_refinement(a, b);
  EXPECT_FALSE(refined.fell_back);
  EXPECT_GE(refined.steps, 1);
  // Both are within cond(A) * sqrt(n) * 1e-16 ~ 2e-11 of the exact solution; in practice closer.
  constexpr double kTolerance = 1e-11;
  EXPECT_LT(max_relative_difference(refined.solution, reference), kTolerance);
}

TEST(RefinedSolve, FallsBackToTheDoublePrecisionLuWhenSinglePrecisionCannotConverge) {
  const int n = 120;
  // cond(A) = 1e10: single-precision refinement cannot contract (cond * 6e-8 >> 1).
  const Eigen::VectorXd singular_values = (Eigen::VectorXd::LinSpaced(n, 0.0, -10.0) * std::log(10.0)).array().exp().matrix();
  const Eigen::MatrixXcd a = with_singular_values(singular_values);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(n, 3);
  const RefinedSolution refined = solve_with_refinement(a, b);
  EXPECT_TRUE(refined.fell_back);
  constexpr double kTolerance = 1e-14;  // the same computation as DenseLU: identical but for threads
  EXPECT_LT(max_relative_difference(refined.solution, DenseLU(a).solve(b)), kTolerance);
}

TEST(RefinedSolve, SingularMatrixIsANumericalError) {
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(3, 3);
  a(0, 0) = 1.0;
  EXPECT_THROW(solve_with_refinement(a, Eigen::MatrixXcd::Ones(3, 1)), NumericalError);
}

}  // namespace hydrobem::panel
