#pragma once
// Least-squares fits with standard errors, for every estimate of the experiments library.
//
// Linear:    minimise |A p - b|^2;  p = (A'A)^{-1} A'b (solved by a column-pivoted QR).
// Nonlinear: minimise |r(p)|^2 by Levenberg-Marquardt (Marquardt 1963, SIAM J. Appl. Math. 11,
//            431-441) with a forward-difference Jacobian and Marquardt's diagonal scaling.
// Both report the covariance  s^2 (J'J)^{-1},  s^2 = |r|^2 / (m - n)  (m residuals, n
// parameters; Bates & Watts 1988, "Nonlinear Regression Analysis", sec. 2.3), and standard
// errors as the square roots of its diagonal. With correlated residuals (a sampled record) these
// are lower bounds; the callers say so where it matters.
#include <functional>

#include <Eigen/Core>

namespace hydrobem::experiments {

struct LeastSquaresFit {
  Eigen::VectorXd parameters;
  Eigen::VectorXd standard_errors;
  Eigen::MatrixXd covariance;
  double rms_residual = 0.0;  // sqrt(|r|^2 / m)
  double cost = 0.0;          // |r|^2 at `parameters`
  int iterations = 0;
  bool converged = true;
};

// Throws InputError when there are fewer rows than columns.
LeastSquaresFit fit_linear_least_squares(const Eigen::MatrixXd& design, const Eigen::VectorXd& observations);

struct NonlinearFitOptions {
  int max_iterations = 100;
  double tolerance = 1e-9;        // converged when the relative drop of |r|^2 and every step / scale fall below this
  double difference_step = 1e-6;  // forward difference: p_i + difference_step * scale_i
  // false: the parameters only (covariance and standard_errors left empty), sparing the
  // Jacobian at the optimum, (parameters) residual evaluations.
  bool covariance = true;
  void validate() const;          // throws InputError naming the field, its value and the rule
};

using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd& parameters)>;

// `scale` gives each parameter's typical size (finite differences and the convergence test).
LeastSquaresFit fit_nonlinear_least_squares(const ResidualFunction& residuals, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& scale, const NonlinearFitOptions& options = {});

}  // namespace hydrobem::experiments
