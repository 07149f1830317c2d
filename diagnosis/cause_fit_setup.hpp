#pragma once
// How each cause's parameters are fitted (diagnosis/fit.hpp runs the fit): the variable
// u each parameter is fitted in, its scale, and the starting grid of the multi-modal ones.
//
// Each parameter is fitted in a variable u that keeps it physical, with a scale from the model:
//   damping b_1 (N m s/rad):     b = u^2, scale of b 5 % of the critical damping
//                                2 sqrt((I + A_inf) C) of the mode (roll or pitch)
//   damping b_2 (N m s^2/rad^2): b = u^2, scale of b that b_1 scale over sqrt(8/pi) sigma_v, sigma_v
//                                the measured angle's rms times the natural frequency (so both
//                                scales move the equivalent damping alike)
//   springs (N/m, N m/rad):      c = u^2, scale of c (M + A_inf) (2 pi / 100 s)^2 of the mode
//   suction_gain (-):            u^2, scale of the gain 0.3
//   factors and gains (-):       exp(u), scale 0.05 (5 %)
//   speed_m_s:                   U = exp(u), scale 0.1 (10 %)
//   heading_offset_deg:          u, scale 10 deg
//   time_offset_s:               u, scale T_p / 20 (T_p the gauge spectrum's peak period)
//   gm_change_m:                 u, scale 5 % of the stated transverse GM = C44 / (m g)
//   misalignment_deg:            45 tanh(u / 45) (within +-45 deg: beyond, a channel is swapped,
//                                not misaligned), scale 2 deg; held at 0 by the diagnosis, whose
//                                four channel fractions hold the rotation (cause.hpp)
//   channel fractions (-):       0.5 tanh(u / 0.5) (within +-0.5: beyond, a channel is wired to the
//                                wrong signal, not misaligned), scale 0.02; at its bound within
//                                1 % of 0.5; each fitted only when the channel that reads it is
//                                measured (the other channel is the model's, measured or not)
// (u^2, Transform::Square: smooth through 0, so a damping, spring or gain that the data ask for is
// never held at zero by a clamp, as max(u, 0) held it: its gradient vanishes for u < 0; the scale
// of u is the square root of the value's.)
//
// Starting grids, tried parameter by parameter (each at the best value of those before it), so
// that a fit starts in the basin of the right minimum:
//   - every parameter that moves a natural frequency starts from a grid over the natural period it
//     implies, 0.5-2 times the stated one (inertia factors: T ~ sqrt(f I + A), GM: T ~ 1 / sqrt(C)),
//     or for springs, which the stated model lacks, over natural periods 0.75-50 T_p and none;
//   - damping over 0.25-16 % of critical (b_2 through the same equivalent damping);
//   - heading and time offsets, misalignment and the Kelvin speed over their ranges (their costs
//     have several minima); the suction gain over 0.1-2.
// A grid's values never include u = 0 for a u^2 parameter (its gradient vanishes there).
// A fit at a bound: the factors' BoundedLog range (1/4, 4) and the misalignment's BoundedAngle
// range (-45, 45) deg are the only bounds a fit can end at without that being the answer "no
// effect". A misalignment is at its bound when |p| > 45 (1 - kBoundMargin) deg (the transform's
// slope there is 2 % of its value at 0). A factor is at its bound B when |ln(p / B)| <
// kBoundMargin = 0.01 (within 1 %): there the transform's slope d ln p / du = 1 - tanh^2(u / L)
// has fallen below 1.5 % of its value at p = 1, so what holds the parameter is the transform, not
// the data (and the delta-method standard error shrinks by the same factor); the largest factors
// the detection tests recover (1.15) lie far inside (ln(4 / 1.15) = 1.25). Square, Log and Linear
// are unbounded.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "diagnosis/model_extension.hpp"

namespace hydrobem::diagnosis {

// value = to_value(transform, u): Linear u; Square u^2; Log exp(u); BoundedLog exp(L tanh(u / L)),
// L = ln 4 (a factor within (1/4, 4)); BoundedAngle 45 tanh(u / 45) (deg); BoundedFraction
// 0.5 tanh(u / 0.5) (a channel fraction within (-0.5, 0.5)).
enum class Transform { Linear, Square, Log, BoundedLog, BoundedAngle, BoundedFraction };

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
  Eigen::VectorXd scale;                  // of the fitted variables u
  std::vector<bool> fitted;               // per parameter: false holds it at its start value
  std::vector<bool> first_stage;          // per parameter, or empty: fitted alone first (diagnosis/fit.hpp)
  std::vector<std::vector<double>> grids; // per parameter, starting values of u to try (empty: its start only)
};

// The scales and starting grid above for `cause` on `model`.
CauseFitSetup cause_fit_setup(Cause cause, const ForwardModel& model);

// u -> the Effect, and the Effect -> u (factors <= 0 map to the edge, negative squares to 0).
Effect effect_from_fitted(Cause cause, const Eigen::VectorXd& u);
Eigen::VectorXd fitted_from_effect(const Effect& effect);

}  // namespace hydrobem::diagnosis
