#pragma once
// How each cause's parameters are fitted (experiments/diagnosis_fit.hpp runs the fit): the variable
// u each parameter is fitted in, its scale, and the starting grid of the multi-modal ones.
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
#include <vector>

#include <Eigen/Core>

#include "experiments/cause.hpp"
#include "experiments/model_extension.hpp"

namespace hydrobem::experiments {

// value = to_value(transform, u): Linear u; NonNegative max(u, 0); Log exp(u); BoundedLog
// exp(L tanh(u / L)), L = ln 4 (a factor within (1/4, 4)).
enum class Transform { Linear, NonNegative, Log, BoundedLog };

// The transform of each of `cause`'s parameters, in cause_parameters(cause)'s order.
std::vector<Transform> transforms(Cause cause);
double to_value(Transform t, double u);
double to_fitted(Transform t, double value);
// d value / d u, for the delta method.
double slope(Transform t, double u);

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

}  // namespace hydrobem::experiments
