#pragma once
// Which radiation model the stepper uses, and why (docs/timedomain.md, "The direct-convolution
// fallback").
//
// Criterion: the steady state a model gives in regular waves is the RAO of its own impedance,
//   xi_model(w) = Z_model(w)^-1 X(w),   Z_model = C - w^2 (M + A_inf + Im H(iw) / w) + i w (Re H(iw) + D),
// with H the model's transfer function (radiation_state_space.hpp, radiation_convolution.hpp), against
// the table's xi(w) = Z(w)^-1 X(w) for the same body (M, C + springs and mooring stiffness at rest, D
// the linear damping: FitBody), at every table frequency and heading, in every mode whose response
// there is at least kResponseFraction of that mode's largest over the table (the fit's weighting
// criterion), leaving out the table frequencies where the table's B is not positive semi-definite
// (irregular frequencies: no passive model follows the table there). A model is accurate when max |xi_model / xi - 1| <= kRaoAmplitudeTolerance and
// max |arg(xi_model / xi)| <= kRaoPhaseToleranceDeg (the 1 % and 2 deg). Without an
// excitation table the body's response to a unit force in each mode is compared instead.
//
// Choice (RadiationModelKind::Automatic): the candidates below, cheapest first, and the first that
// is accurate is used:
//   1. the state-space model (passive by construction, its A_inf fitted with the same weights;
//      the cheapest per step);
//   2. the direct convolution of the table's K(t) with the retardation functions' A_inf (the
//      table's w = inf row, or Ogilvie's estimate: RetardationOptions::infinite_added_mass);
//   3. the direct convolution with A_inf fitted to the table's A(w) at the body's natural
//      frequencies (fitted_added_mass_infinite, radiation_convolution.hpp): where the table's
//      w = inf row is not the A_inf its own A(w) and B(w) imply (our tanker: docs/timedomain.md);
//   4. where 3 is not accurate but the closest so far, the same convolution with its A_inf refined
//      on the criterion itself (rao_fitted_added_mass_infinite): A_inf is the one constant
//      Ogilvie's relation leaves free, and a table truncated at w_N fixes it only up to the damping
//      it does not hold. It is not tried where another model is closer: an error the constant was
//      fitted to is no fair ground to prefer it over a model whose error was not.
// When none is accurate, the one closest to the criterion (the larger of amplitude / 1 % and
// phase / 2 deg; the earlier on a tie) is used, with a warning. The convolutions are tried only
// where the time step allows them (dt <= pi / w_N). `model = "state_space"` or "convolution"
// forces the kind (the convolution then with the retardation functions' A_inf, as asked).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timedomain/radiation_convolution.hpp"
#include "timedomain/radiation_state_space.hpp"
#include "timedomain/retardation.hpp"

namespace hydrobem::timedomain {

inline constexpr double kRaoAmplitudeTolerance = 0.01;
inline constexpr double kRaoPhaseToleranceDeg = 2.0;
inline constexpr double kResponseFraction = 0.05;

enum class RadiationModelKind { Automatic, StateSpace, Convolution };
std::string to_string(RadiationModelKind kind);  // "automatic", "state_space", "convolution"
RadiationModelKind radiation_model_kind_from_string(const std::string& text);  // throws InputError

struct PredictedRaoError {
  double amplitude = 0.0;  // max |xi_model / xi - 1|
  double phase_deg = 0.0;  // max |arg(xi_model / xi)|
  // Where each maximum is reached (mode 0..modes-1, rad/s, heading index; -1 when nothing was compared).
  int amplitude_mode = -1, phase_mode = -1;
  double amplitude_omega = 0.0, phase_omega = 0.0;
  int amplitude_heading = -1, phase_heading = -1;
  int modes = 6;                        // of the table, and their names (FitBody::mode_names;
  std::vector<std::string> mode_names;  // empty: timedomain/mode_names.hpp's) in describe()
  bool accurate() const { return amplitude <= kRaoAmplitudeTolerance && phase_deg <= kRaoPhaseToleranceDeg; }
  std::string describe() const;  // "RAO within 0.4 % (heave at 0.5 rad/s) and 0.3 deg (roll at 0.6 rad/s)"
};

// The criterion above for a model given by its H(iw) (modes x modes) and A_inf.
PredictedRaoError predicted_rao_error(const RetardationFunctions& memory, const FitBody& body,
                                      const std::function<Eigen::MatrixXcd(double)>& transfer,
                                      const Eigen::MatrixXd& added_mass_infinite);

// The A_inf (symmetric, the coupled pairs' entries; the others as in `start`) that minimises the
// sum over the criterion's comparison set of |xi_model / xi - 1|^2 for the model H(iw): Gauss-Newton
// from `start`, d xi_model / d A_inf = Z_model^-1 w^2 xi_model, with a small Levenberg-Marquardt
// ridge so that entries the response does not see stay where they were.
Eigen::MatrixXd rao_fitted_added_mass_infinite(const RetardationFunctions& memory, const FitBody& body,
                                               const std::function<Eigen::MatrixXcd(double)>& transfer,
                                               const Eigen::MatrixXd& start);

// One model the choice considered.
struct RadiationCandidate {
  RadiationModelKind kind = RadiationModelKind::StateSpace;  // StateSpace or Convolution
  std::string added_mass_infinite;  // where its A_inf comes from, in words
  PredictedRaoError error;
  double score() const;  // max(amplitude / 1 %, phase / 2 deg): <= 1 when accurate
};

struct RadiationChoice {
  RadiationModelKind used = RadiationModelKind::StateSpace;  // StateSpace or Convolution
  RadiationModelKind asked = RadiationModelKind::Automatic;
  PredictedRaoError state_space;
  bool convolution_evaluated = false;
  PredictedRaoError convolution;  // the best convolution candidate's (the one used, when used)
  std::vector<RadiationCandidate> candidates;  // in the order tried
  std::size_t chosen = 0;                      // index into candidates
  std::string reason;  // one sentence: which model and why
};

// The models a choice builds: the state-space fit (empty when not asked for) and the chosen or
// best direct convolution (empty when none was built).
struct RadiationModels {
  RadiationStateSpace state_space;
  RadiationConvolution convolution;
};

// Fits and builds the candidates above for `body` (its mass, stiffness at rest, damping and the
// table's excitation) and chooses; `time_step` is the stepper's. Throws InputError (field
// "simulation.time_step", no file) when a convolution is asked for with a step it cannot take.
RadiationChoice choose_radiation_model(const RetardationFunctions& memory, const FitBody& body, RadiationModelKind asked,
                                       const StateSpaceOptions& fit_options, double time_step, RadiationModels& models);

}  // namespace hydrobem::timedomain
