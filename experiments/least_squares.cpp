#include "experiments/least_squares.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/error.hpp"

namespace hydrobem::experiments {
namespace {

// Covariance s^2 (J'J)^{-1} and the standard errors, written into `fit`.
void set_covariance(const Eigen::MatrixXd& jacobian, double squared_norm, LeastSquaresFit& fit) {
  const auto m = jacobian.rows(), n = jacobian.cols();
  const double s2 = m > n ? squared_norm / static_cast<double>(m - n) : 0.0;
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
  fit.covariance = s2 * normal.completeOrthogonalDecomposition().pseudoInverse();
  fit.standard_errors = fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  fit.rms_residual = std::sqrt(squared_norm / static_cast<double>(std::max<Eigen::Index>(m, 1)));
}

}  // namespace

void NonlinearFitOptions::validate() const {
  if (max_iterations < 1) throw InputError("", 0, "max_iterations", "must be >= 1, is " + std::to_string(max_iterations));
  if (!(tolerance > 0.0)) throw InputError("", 0, "tolerance", "must be > 0, is " + std::to_string(tolerance));
  if (!(difference_step > 0.0 && difference_step < 0.1))
    throw InputError("", 0, "difference_step", "must be in (0, 0.1), is " + std::to_string(difference_step));
}

LeastSquaresFit fit_linear_least_squares(const Eigen::MatrixXd& design, const Eigen::VectorXd& observations) {
  if (design.rows() < design.cols())
    throw InputError("", 0, "observations",
                     std::to_string(design.rows()) + " observations for " + std::to_string(design.cols()) + " parameters");
  LeastSquaresFit fit;
  fit.parameters = design.colPivHouseholderQr().solve(observations);
  fit.cost = (design * fit.parameters - observations).squaredNorm();
  set_covariance(design, fit.cost, fit);
  return fit;
}

LeastSquaresFit fit_nonlinear_least_squares(const ResidualFunction& residuals, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& scale, const NonlinearFitOptions& options) {
  options.validate();
  const Eigen::Index n = start.size();
  Eigen::VectorXd p = start;
  Eigen::VectorXd r = residuals(p);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  Eigen::MatrixXd jacobian(r.size(), n);
  LeastSquaresFit fit;
  fit.converged = false;
  auto jacobian_at = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& r_at) {
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::VectorXd q = at;
      const double h = options.difference_step * std::max(std::abs(scale[j]), 1e-300);
      q[j] += h;
      jacobian.col(j) = (residuals(q) - r_at) / h;
    }
  };
  jacobian_at(p, r);
  for (fit.iterations = 1; fit.iterations <= options.max_iterations; ++fit.iterations) {
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * r;
    bool improved = false;
    Eigen::VectorXd step;
    // Marquardt's damping lambda diag(J'J), each diagonal entry floored at 1e-10 of the largest: a
    // parameter the residuals hardly feel (a u^2 variable near u = 0) would otherwise be left
    // undamped, its step gradient / diag(J'J) huge whatever lambda, and every trial refused.
    const double floor = 1e-10 * std::max(normal.diagonal().maxCoeff(), 1e-300);
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::MatrixXd damped = normal;
      // (A parameter the residuals do not feel at all, a zero column, keeps its zero entry.)
      damped.diagonal() += lambda * normal.diagonal().unaryExpr([&](double d) { return d > 0.0 ? std::max(d, floor) : 1e-300; });
      step = -damped.ldlt().solve(gradient);
      const Eigen::VectorXd trial = p + step;
      const Eigen::VectorXd r_trial = residuals(trial);
      const double trial_cost = r_trial.squaredNorm();
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        const double drop = (cost - trial_cost) / std::max(cost, 1e-300);
        p = trial, r = r_trial, cost = trial_cost;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        const bool small_step = (step.array().abs() / scale.array().abs().max(1e-300)).maxCoeff() < options.tolerance;
        if (drop < options.tolerance || small_step) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) {  // no downhill step left: at the minimum to working precision
      fit.converged = true;
      break;
    }
    if (fit.converged && !options.covariance) break;
    jacobian_at(p, r);
    if (fit.converged) break;
  }
  fit.parameters = p;
  fit.cost = cost;
  if (options.covariance) {
    set_covariance(jacobian, cost, fit);
  } else {
    fit.rms_residual = std::sqrt(cost / static_cast<double>(std::max<Eigen::Index>(r.size(), 1)));
  }
  return fit;
}

}  // namespace hydrobem::experiments
