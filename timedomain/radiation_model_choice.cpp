#include "timedomain/radiation_model_choice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "timedomain/mode_names.hpp"

namespace hydrobem::timedomain {
namespace {

// A table frequency whose B is not positive semi-definite beyond this (smallest eigenvalue of
// diag(1/sqrt(max|B_ii|)) B diag(...), the fit's warn_damping_error) is not physical (an
// irregular frequency): no passive model follows it, and it is not compared.
constexpr double kUnphysicalTable = 0.02;

// xi = Z^-1 X, Z = C - w^2 (M + A) + i w (B + D) (e^{iwt}; rao/equations_of_motion.hpp).
Eigen::MatrixXcd response(const FitBody& body, double w, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXcd& x) {
  const Eigen::MatrixXcd z = (body.stiffness - w * w * (body.mass + a)).cast<std::complex<double>>() +
                             std::complex<double>(0.0, w) * (b + body.damping).cast<std::complex<double>>();
  return z.partialPivLu().solve(x);
}

}  // namespace

std::string to_string(RadiationModelKind kind) {
  switch (kind) {
    case RadiationModelKind::Automatic: return "automatic";
    case RadiationModelKind::StateSpace: return "state_space";
    case RadiationModelKind::Convolution: return "convolution";
  }
  return "";
}

RadiationModelKind radiation_model_kind_from_string(const std::string& text) {
  for (RadiationModelKind kind : {RadiationModelKind::Automatic, RadiationModelKind::StateSpace, RadiationModelKind::Convolution})
    if (text == to_string(kind)) return kind;
  throw InputError("", 0, "radiation.model", "'" + text + "' is not one of: automatic, state_space, convolution");
}

std::string PredictedRaoError::describe() const {
  std::ostringstream text;
  if (amplitude_mode < 0) return "no response to compare";
  const auto name = [&](int m) { return m < static_cast<int>(mode_names.size()) ? mode_names[static_cast<std::size_t>(m)] : mode_name(m, modes); };
  text << "RAO within " << 100.0 * amplitude << " % (" << name(amplitude_mode) << " at "
       << amplitude_omega << " rad/s) and " << phase_deg << " deg (" << name(phase_mode) << " at "
       << phase_omega << " rad/s) of the table's";
  return text.str();
}

PredictedRaoError predicted_rao_error(const RetardationFunctions& memory, const FitBody& body,
                                      const std::function<Eigen::MatrixXcd(double)>& transfer,
                                      const Eigen::MatrixXd& added_mass_infinite) {
  std::vector<double> omega;
  for (double w : memory.omega)
    if (w >= memory.table_omega_min && w <= memory.table_omega_max) omega.push_back(w);
  const std::size_t n = omega.size();
  HYDROBEM_VERIFY(n == memory.table_damping.size(), n << " table frequencies vs " << memory.table_damping.size());
  const bool forced = body.excitation.size() == n;
  const int kModes = memory.modes;
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(kModes);
  for (const Eigen::MatrixXd& b : memory.table_damping) beta = beta.cwiseMax(b.diagonal().cwiseAbs());
  const Eigen::VectorXd s = beta.unaryExpr([](double x) { return x > 0.0 ? 1.0 / std::sqrt(x) : 0.0; });
  std::vector<Eigen::MatrixXcd> table(n), model(n);
  std::vector<bool> physical(n, true);
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(kModes);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = omega[k];
    const Eigen::MatrixXd b = s.asDiagonal() * (0.5 * (memory.table_damping[k] + memory.table_damping[k].transpose())) * s.asDiagonal();
    physical[k] = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b, Eigen::EigenvaluesOnly).eigenvalues()[0] >= -kUnphysicalTable;
    const Eigen::MatrixXcd x = forced ? body.excitation[k] : Eigen::MatrixXcd(Eigen::MatrixXcd::Identity(kModes, kModes));
    table[k] = response(body, w, memory.table_added_mass[k], memory.table_damping[k], x);
    const Eigen::MatrixXcd h = transfer(w);
    model[k] = response(body, w, added_mass_infinite + h.imag() / w, h.real(), x);
    peak = peak.cwiseMax(table[k].cwiseAbs().rowwise().maxCoeff());
  }
  PredictedRaoError error;
  error.modes = kModes;
  error.mode_names = body.mode_names;
  for (std::size_t k = 0; k < n; ++k)
    for (Eigen::Index h = 0; physical[k] && h < table[k].cols(); ++h)
      for (int m = 0; m < kModes; ++m) {
        const std::complex<double> expected = table[k](m, h);
        if (!(std::abs(expected) >= kResponseFraction * peak[m]) || expected == 0.0 || peak[m] < kNoiseResponse * peak.maxCoeff()) continue;
        const std::complex<double> ratio = model[k](m, h) / expected;
        const double amplitude = std::abs(std::abs(ratio) - 1.0), phase = std::abs(std::arg(ratio)) * 180.0 / std::numbers::pi;
        if (error.amplitude_mode < 0 || amplitude > error.amplitude)
          error.amplitude = amplitude, error.amplitude_mode = m, error.amplitude_omega = omega[k], error.amplitude_heading = static_cast<int>(h);
        if (error.phase_mode < 0 || phase > error.phase_deg)
          error.phase_deg = phase, error.phase_mode = m, error.phase_omega = omega[k], error.phase_heading = static_cast<int>(h);
      }
  return error;
}

double RadiationCandidate::score() const {
  return std::max(error.amplitude / kRaoAmplitudeTolerance, error.phase_deg / kRaoPhaseToleranceDeg);
}

RadiationChoice choose_radiation_model(const RetardationFunctions& memory, const FitBody& body, RadiationModelKind asked,
                                       const StateSpaceOptions& fit_options, double time_step, RadiationModels& models) {
  RadiationChoice choice;
  choice.asked = asked;
  models = RadiationModels{};
  if (asked != RadiationModelKind::Convolution) {
    models.state_space = fit_radiation_state_space(memory, fit_options, body);
    choice.state_space =
        predicted_rao_error(memory, body, [&](double w) { return models.state_space.transfer(w); }, models.state_space.added_mass_infinite);
    choice.candidates.push_back({RadiationModelKind::StateSpace, "fitted with it", choice.state_space});
  }
  const bool step_allows = time_step <= largest_convolution_step(memory) * (1.0 + 1e-12);
  const bool automatic = asked == RadiationModelKind::Automatic;
  std::vector<RadiationConvolution> convolutions;
  if (asked == RadiationModelKind::Convolution || (automatic && !choice.state_space.accurate() && step_allows)) {
    RadiationConvolution convolution = radiation_convolution(memory, time_step);
    const std::string source = memory.added_mass_infinite_source == InfiniteAddedMass::Table ? "the table's w = inf row" : "Ogilvie's estimate";
    const auto add = [&](RadiationConvolution model, const std::string& words) {
      const PredictedRaoError error =
          predicted_rao_error(memory, body, [&](double w) { return model.transfer(w); }, model.added_mass_infinite);
      choice.candidates.push_back({RadiationModelKind::Convolution, words, error});
      convolutions.push_back(std::move(model));
    };
    add(convolution, source);
    if (automatic && !choice.candidates.back().error.accurate()) {
      convolution.added_mass_infinite = fitted_added_mass_infinite(convolution, memory, fit_weights(memory, body));
      add(std::move(convolution), "fitted to the table's A(w) at the natural frequencies");
    }
  }
  // The first accurate candidate, else the closest (the earlier on a tie).
  std::size_t chosen = 0;
  while (chosen < choice.candidates.size() && !choice.candidates[chosen].error.accurate()) ++chosen;
  if (chosen == choice.candidates.size()) {
    chosen = 0;
    for (std::size_t c = 1; c < choice.candidates.size(); ++c)
      if (choice.candidates[c].score() < choice.candidates[chosen].score()) chosen = c;
  }
  choice.chosen = chosen;
  const RadiationCandidate& used = choice.candidates[chosen];
  choice.used = used.kind;
  // The best convolution candidate (the one used, when one is); they follow the state space's.
  std::optional<std::size_t> best;
  if (used.kind == RadiationModelKind::Convolution) {
    best = chosen;
  } else {
    for (std::size_t c = 0; c < choice.candidates.size(); ++c)
      if (choice.candidates[c].kind == RadiationModelKind::Convolution && (!best || choice.candidates[c].score() < choice.candidates[*best].score()))
        best = c;
  }
  if (best) {
    choice.convolution_evaluated = true;
    choice.convolution = choice.candidates[*best].error;
    models.convolution = std::move(convolutions[*best - (choice.candidates.size() - convolutions.size())]);
  }

  const auto name = [](const RadiationCandidate& c) {
    return (c.kind == RadiationModelKind::StateSpace ? std::string("state space") : std::string("direct convolution of the table's K(t)")) +
           " (A_inf " + c.added_mass_infinite + ")";
  };
  std::ostringstream reason;
  const std::string tolerance = "1 % / 2 deg";
  if (!automatic) {
    reason << name(used) << ", as asked (radiation.model = " << to_string(asked) << "): its " << used.error.describe();
  } else {
    reason << name(used) << ": its " << used.error.describe();
    if (used.error.accurate()) reason << " (tolerance " << tolerance << ")";
    else reason << ", beyond " << tolerance << ", the closest of the candidates";
    for (std::size_t c = 0; c < choice.candidates.size(); ++c)
      if (c != chosen)
        reason << "; " << (c < chosen ? "tried before it, " : "also tried, ") << name(choice.candidates[c]) << ": "
               << choice.candidates[c].error.describe() << (choice.candidates[c].error.accurate() ? ", within " : ", beyond ") << tolerance;
    if (!step_allows && !choice.state_space.accurate())
      reason << "; the direct convolution was not considered: it needs time_step <= pi / w_N = " << largest_convolution_step(memory) << " s";
  }
  choice.reason = reason.str();
  return choice;
}

}  // namespace hydrobem::timedomain
