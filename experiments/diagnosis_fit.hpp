#pragma once
// The fit of one or more causes (experiments/cause.hpp) to an experiment's measured motions with
// the forward model of experiments/model_extension.hpp: Levenberg-Marquardt
// (experiments/least_squares.hpp) over a chosen set of repeats, on the residuals of
// ForwardModel::residuals (each measured mode weighted equally).
//
// Each parameter is fitted in a variable u that keeps it physical, with a scale from the model:
//   damping b_1 (N m s/rad):     b = max(u, 0), scale 5 % of the critical damping
//                                2 sqrt((I + A_inf) C) of the mode (roll or pitch)
//   damping b_2 (N m s^2/rad^2): b = max(u, 0), scale that b_1 scale over sqrt(8/pi) sigma_v, sigma_v
//                                the measured angle's rms times the natural frequency (so both
//                                scales move the equivalent damping alike)
//   springs (N/m, N m/rad):      c = max(u, 0), scale (M + A_inf) (2 pi / 100 s)^2 of the mode
//   suction_gain (-):            max(u, 0), scale 0.3
//   factors and gains (-):       exp(u), scale 0.05 (5 %)
//   speed_m_s:                   U = exp(u), scale 0.1 (10 %)
//   heading_offset_deg:          u, scale 10 deg
//   time_offset_s:               u, scale T_p / 20 (T_p the gauge spectrum's peak period)
//   gm_change_m:                 u, scale 5 % of the stated transverse GM = C44 / (m g)
//   misalignment_deg:            u, scale 2 deg
// Parameters whose cost has several minima (heading and time offsets, misalignment, the Kelvin
// speed) start from the best point of a coarse grid of the first parameter; the others from the
// neutral value.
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

#include "experiments/cause.hpp"
#include "experiments/least_squares.hpp"
#include "experiments/model_extension.hpp"

namespace hydrobem::experiments {

struct CauseFitSetup {
  Cause cause = Cause::None;
  Eigen::VectorXd scale;                // of the fitted variables u
  std::vector<double> grid;             // starting values of u's first entry to try (empty: neutral only)
};

// The scales and starting grid above for `cause` on `model`.
CauseFitSetup cause_fit_setup(Cause cause, const ForwardModel& model);

// u -> the Effect, and the Effect -> u (factors <= 0 and negative clamped values map to the edge).
Effect effect_from_fitted(Cause cause, const Eigen::VectorXd& u);
Eigen::VectorXd fitted_from_effect(const Effect& effect);

struct EffectsFit {
  std::vector<Effect> effects;            // in the order of the causes fitted
  Eigen::VectorXd standard_errors;        // SI, every parameter of every effect in order, inflated
  double cost = 0.0;                      // sum of squared residuals (sum over runs and modes of NRMSE^2)
  double effective_samples = 0.0;         // n_eff above
  double residual_count = 0.0;            // N
  bool converged = true;
};

// Fits every effect of `start` jointly (their causes, from their values) on `runs`; with
// `grid_start`, the last effect's first parameter first takes the best value of its grid.
EffectsFit fit_effects(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& start,
                       bool grid_start);

// Sum of squared residuals of `effects` on `runs`.
double effects_cost(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects);

// The effective sample count above of `effects`' residuals on `runs`.
double effective_samples(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects);

}  // namespace hydrobem::experiments
