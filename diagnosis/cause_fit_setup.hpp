#pragma once
// How each cause's parameters are fitted (diagnosis/fit.hpp runs the fit): the variable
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
//   misalignment_deg:            45 tanh(u / 45) (within +-45 deg: beyond, a channel is swapped,
//                                not misaligned), scale 2 deg
// Parameters whose cost has several minima (heading and time offsets, misalignment, the Kelvin
// speed) start from the best point of a coarse grid of the first parameter; the others from the
// neutral value.
//
// A fit at a bound: the factors' BoundedLog range (1/4, 4) and the misalignment's BoundedAngle
// range (-45, 45) deg are the only bounds a fit can end at without that being the answer "no
// effect". A misalignment is at its bound when |p| > 45 (1 - kBoundMargin) deg (the transform's
// slope there is 2 % of its value at 0). A factor is at its bound B when |ln(p / B)| <
// kBoundMargin = 0.01 (within 1 %): there the transform's slope d ln p / du = 1 - tanh^2(u / L)
// has fallen below 1.5 % of its value at p = 1, so what holds the parameter is the transform, not
// the data (and the delta-method standard error shrinks by the same factor); the largest factors
// the detection tests recover (1.15) lie far inside (ln(4 / 1.15) = 1.25). NonNegative's 0 is the
// neutral value of its parameter (no damping, spring or suction added): a parameter clamped there
// adds nothing to the prediction, so it is not a bound in this sense. Log and Linear are unbounded.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "diagnosis/model_extension.hpp"

namespace hydrobem::diagnosis {

// value = to_value(transform, u): Linear u; NonNegative max(u, 0); Log exp(u); BoundedLog
// exp(L tanh(u / L)), L = ln 4 (a factor within (1/4, 4)); BoundedAngle 45 tanh(u / 45) (deg).
enum class Transform { Linear, NonNegative, Log, BoundedLog, BoundedAngle };

// The transform of each of `cause`'s parameters, in cause_parameters(cause)'s order.
std::vector<Transform> transforms(Cause cause);
double to_value(Transform t, double u);
double to_fitted(Transform t, double value);
// d value / d u, for the delta method.
double slope(Transform t, double u);

// |ln(p / B)| below which a BoundedLog factor p is at its bound B (see above).
inline constexpr double kBoundMargin = 0.01;

// The bound B (1/4 or 4; -45 or 45 deg) that `value` lies at under transform `t`, or nothing (see above).
std::optional<double> bound_reached(Transform t, double value);

// A fitted parameter at a bound of its range: the fit explained the data only by leaving the
// cause's physical range.
struct ParameterAtBound {
  std::string name;    // as in cause_parameters()
  double value = 0.0;  // fitted
  double bound = 0.0;  // B
};

// The parameters of `effects` at a bound, in the effects' and their parameters' order.
std::vector<ParameterAtBound> parameters_at_bound(const std::vector<Effect>& effects);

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

}  // namespace hydrobem::diagnosis
