#pragma once
// The fit of one or more causes (diagnosis/cause.hpp) to an experiment's measured motions with
// the forward model of diagnosis/model_extension.hpp: Levenberg-Marquardt
// (experiments/least_squares.hpp) over a chosen set of repeats, on the residuals of
// ForwardModel::residuals (each measured mode weighted equally), each parameter in the variable
// and with the scale of diagnosis/cause_fit_setup.hpp.
//
// Uncertainty: the Jacobian's covariance s^2 (J'J)^{-1} assumes independent residuals; a sampled
// motion is correlated over a few samples, so the covariance is multiplied by N / n_eff, n_eff =
// sum over runs and modes of 2 (sum_k P_k)^2 / sum_k P_k^2, P_k = |R_k|^2 the residual's
// periodogram: the effective number of degrees of freedom of a correlated Gaussian series
// (Bretherton et al. 1999, J. Climate 12, 1990-2009: N* = (sum lambda)^2 / sum lambda^2 for the
// eigenvalues lambda of the covariance, here the spectrum, two per complex bin). The standard
// errors are then propagated through the transforms (delta method).
#include <vector>

#include <Eigen/Core>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "diagnosis/cause_fit_setup.hpp"
#include "experiments/least_squares.hpp"
#include "diagnosis/model_extension.hpp"

namespace hydrobem::diagnosis {

struct EffectsFit {
  std::vector<Effect> effects;            // in the order of the causes fitted
  Eigen::VectorXd standard_errors;        // SI, every parameter of every effect in order, inflated
  double cost = 0.0;                      // sum of squared residuals (sum over runs and modes of NRMSE^2)
  double effective_samples = 0.0;         // n_eff above
  double residual_count = 0.0;            // N
  bool converged = true;
};

// What a fit computes besides the effects and its convergence: ParametersOnly (what a held-out
// fold or a null experiment needs) leaves standard_errors empty and effective_samples 0, which
// spares the Jacobian at the optimum and the periodograms of n_eff.
enum class FitOutput { WithUncertainty, ParametersOnly };

// Fits every effect of `start` jointly (their causes, from their values) on `runs`; with
// `grid_start`, the last effect's parameters first take the best values of their grids
// (cause_fit_setup.hpp), parameter by parameter.
EffectsFit fit_effects(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& start,
                       bool grid_start, FitOutput output = FitOutput::WithUncertainty);

// Sum of squared residuals of `effects` on `runs`.
double effects_cost(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects);

// The effective sample count above of `effects`' residuals on `runs`.
double effective_samples(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects);

}  // namespace hydrobem::diagnosis
