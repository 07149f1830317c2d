#include "timedomain/radiation_model_choice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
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
constexpr int kRaoFitIterations = 8;   // Gauss-Newton steps of rao_fitted_added_mass_infinite
constexpr double kRaoFitNorm = 8.0;   // p of the L_p norm its later steps minimise
constexpr int kRaoFitHalvings = 6;    // of a step that does not improve the criterion
constexpr double kRaoFitRidge = 1e-6;  // of the scaled normal matrix's unit diagonal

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

namespace {

// The criterion's comparison set (header): the table's frequencies, its responses xi = Z^-1 X and
// the (frequency, heading, mode) compared.
struct Comparison {
  int modes = 6;  // of the table
  std::vector<double> omega;
  std::vector<Eigen::MatrixXcd> excitation;  // X (6 x headings), or the unit forces
  std::vector<Eigen::MatrixXcd> table;       // the table's xi
  std::vector<Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>> compared;  // 6 x headings
};

Comparison comparison(const RetardationFunctions& memory, const FitBody& body) {
  Comparison c;
  for (double w : memory.omega)
    if (w >= memory.table_omega_min && w <= memory.table_omega_max) c.omega.push_back(w);
  const std::size_t n = c.omega.size();
  HYDROBEM_VERIFY(n == memory.table_damping.size(), n << " table frequencies vs " << memory.table_damping.size());
  const bool forced = body.excitation.size() == n;
  const int kModes = memory.modes;
  c.modes = kModes;
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(kModes);
  for (const Eigen::MatrixXd& b : memory.table_damping) beta = beta.cwiseMax(b.diagonal().cwiseAbs());
  const Eigen::VectorXd s = beta.unaryExpr([](double x) { return x > 0.0 ? 1.0 / std::sqrt(x) : 0.0; });
  std::vector<bool> physical(n, true);
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(kModes);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::MatrixXd b = s.asDiagonal() * (0.5 * (memory.table_damping[k] + memory.table_damping[k].transpose())) * s.asDiagonal();
    physical[k] = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b, Eigen::EigenvaluesOnly).eigenvalues()[0] >= -kUnphysicalTable;
    c.excitation.push_back(forced ? Eigen::MatrixXcd(body.excitation[k].topRows(kModes)) : Eigen::MatrixXcd::Identity(kModes, kModes));
    c.table.push_back(response(body, c.omega[k], memory.table_added_mass[k], memory.table_damping[k], c.excitation[k]));
    peak = peak.cwiseMax(c.table[k].cwiseAbs().rowwise().maxCoeff());
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::MatrixXd magnitude = c.table[k].cwiseAbs();
    c.compared.emplace_back(kModes, magnitude.cols());
    for (Eigen::Index h = 0; h < magnitude.cols(); ++h)
      for (int m = 0; m < kModes; ++m)
        c.compared[k](m, h) = physical[k] && magnitude(m, h) >= kResponseFraction * peak[m] && magnitude(m, h) > 0.0 &&
                              peak[m] >= kNoiseResponse * peak.maxCoeff();  // a mode of numerical noise is not compared
  }
  return c;
}

// The criterion over the comparison set for a model given by H(iw) at its frequencies.
PredictedRaoError rao_error(const Comparison& c, const FitBody& body, const std::vector<Eigen::MatrixXcd>& transfer,
                            const Eigen::MatrixXd& added_mass_infinite) {
  PredictedRaoError error;
  const int kModes = c.modes;
  error.modes = kModes;
  error.mode_names = body.mode_names;
  for (std::size_t k = 0; k < c.omega.size(); ++k) {
    const double w = c.omega[k];
    const Eigen::MatrixXcd& h = transfer[k];
    const Eigen::MatrixXcd model = response(body, w, added_mass_infinite + h.imag() / w, h.real(), c.excitation[k]);
    for (Eigen::Index head = 0; head < model.cols(); ++head)
      for (int m = 0; m < kModes; ++m) {
        if (!c.compared[k](m, head)) continue;
        const std::complex<double> ratio = model(m, head) / c.table[k](m, head);
        const double amplitude = std::abs(std::abs(ratio) - 1.0), phase = std::abs(std::arg(ratio)) * 180.0 / std::numbers::pi;
        if (error.amplitude_mode < 0 || amplitude > error.amplitude)
          error.amplitude = amplitude, error.amplitude_mode = m, error.amplitude_omega = w, error.amplitude_heading = static_cast<int>(head);
        if (error.phase_mode < 0 || phase > error.phase_deg)
          error.phase_deg = phase, error.phase_mode = m, error.phase_omega = w, error.phase_heading = static_cast<int>(head);
      }
  }
  return error;
}

std::vector<Eigen::MatrixXcd> transfers(const Comparison& c, const std::function<Eigen::MatrixXcd(double)>& transfer) {
  std::vector<Eigen::MatrixXcd> h;
  for (double w : c.omega) h.push_back(transfer(w));
  return h;
}

double score(const PredictedRaoError& e) { return std::max(e.amplitude / kRaoAmplitudeTolerance, e.phase_deg / kRaoPhaseToleranceDeg); }

}  // namespace

PredictedRaoError predicted_rao_error(const RetardationFunctions& memory, const FitBody& body,
                                      const std::function<Eigen::MatrixXcd(double)>& transfer,
                                      const Eigen::MatrixXd& added_mass_infinite) {
  const Comparison c = comparison(memory, body);
  return rao_error(c, body, transfers(c, transfer), added_mass_infinite);
}

Eigen::MatrixXd rao_fitted_added_mass_infinite(const RetardationFunctions& memory, const FitBody& body,
                                               const std::function<Eigen::MatrixXcd(double)>& transfer, const Eigen::MatrixXd& start) {
  const Comparison c = comparison(memory, body);
  const int kModes = c.modes;
  // The unknowns: A_inf,ij = A_inf,ji of the coupled pairs, i <= j.
  std::vector<ModePair> unknowns;
  for (const ModePair& p : memory.pairs)
    if (p.row <= p.col) unknowns.push_back(p);
  const auto u = static_cast<Eigen::Index>(unknowns.size());
  const std::vector<Eigen::MatrixXcd> h = transfers(c, transfer);
  std::vector<Eigen::MatrixXd> real_h(c.omega.size()), added(c.omega.size());
  for (std::size_t k = 0; k < c.omega.size(); ++k) real_h[k] = h[k].real(), added[k] = h[k].imag() / c.omega[k];
  Eigen::MatrixXd fitted = start;
  double best = score(rao_error(c, body, h, fitted));
  for (int iteration = 0; iteration < kRaoFitIterations; ++iteration) {
    // Gauss-Newton on r = xi_model / xi - 1 (real and imaginary parts) over the compared set:
    // d xi_model / d A_inf,ij = Z^-1 (w^2 E_ij) xi_model, E_ij the symmetric unit matrix.
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<double> residuals;
    for (std::size_t k = 0; k < c.omega.size(); ++k) {
      const double w = c.omega[k];
      const Eigen::MatrixXcd z = (body.stiffness - w * w * (body.mass + fitted + added[k])).cast<std::complex<double>>() +
                                 std::complex<double>(0.0, w) * (real_h[k] + body.damping).cast<std::complex<double>>();
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu = z.partialPivLu();
      const Eigen::MatrixXcd model = lu.solve(c.excitation[k]);
      std::vector<Eigen::MatrixXcd> derivative(unknowns.size());
      for (std::size_t q = 0; q < unknowns.size(); ++q) {
        const auto [i, j] = unknowns[q];
        Eigen::MatrixXcd e = Eigen::MatrixXcd::Zero(kModes, model.cols());
        e.row(i) += w * w * model.row(j);
        if (i != j) e.row(j) += w * w * model.row(i);
        derivative[q] = lu.solve(e);
      }
      for (Eigen::Index head = 0; head < model.cols(); ++head)
        for (int m = 0; m < kModes; ++m) {
          if (!c.compared[k](m, head)) continue;
          const std::complex<double> expected = c.table[k](m, head), r = model(m, head) / expected - 1.0;
          Eigen::RowVectorXd re(u), im(u);
          for (std::size_t q = 0; q < unknowns.size(); ++q) {
            const std::complex<double> d = derivative[q](m, head) / expected;
            re[static_cast<Eigen::Index>(q)] = d.real(), im[static_cast<Eigen::Index>(q)] = d.imag();
          }
          // Iteratively reweighted (IRLS) towards the criterion's largest error: the L_p norm of
          // |r|, weight |r|^((p - 2) / 2) on each row, after the first (least-squares) step.
          const double weight = iteration == 0 ? 1.0 : std::pow(std::abs(r), 0.5 * (kRaoFitNorm - 2.0));
          rows.push_back(weight * re), residuals.push_back(weight * r.real());
          rows.push_back(weight * im), residuals.push_back(weight * r.imag());
        }
    }
    if (rows.empty()) return fitted;
    Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(rows.size()), u);
    for (std::size_t r = 0; r < rows.size(); ++r) jacobian.row(static_cast<Eigen::Index>(r)) = rows[r];
    const Eigen::Map<const Eigen::VectorXd> r(residuals.data(), static_cast<Eigen::Index>(residuals.size()));
    // Columns scaled to unit norm; a ridge of kRaoFitRidge keeps the entries the response does not
    // see where they were (Levenberg-Marquardt).
    const Eigen::VectorXd norms = jacobian.colwise().norm().transpose().unaryExpr([](double x) { return x > 0.0 ? x : 1.0; });
    const Eigen::MatrixXd scaled = jacobian * norms.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd normal = scaled.transpose() * scaled + kRaoFitRidge * Eigen::MatrixXd::Identity(u, u);
    const Eigen::VectorXd step = norms.cwiseInverse().asDiagonal() * normal.ldlt().solve(-scaled.transpose() * r);
    // The step, halved until the criterion improves; none that does ends the fit.
    bool improved = false;
    for (int halving = 0; halving < kRaoFitHalvings && !improved; ++halving) {
      Eigen::MatrixXd trial = fitted;
      for (std::size_t q = 0; q < unknowns.size(); ++q) {
        const auto [i, j] = unknowns[q];
        trial(i, j) += std::ldexp(step[static_cast<Eigen::Index>(q)], -halving);
        trial(j, i) = trial(i, j);
      }
      const double trial_score = score(rao_error(c, body, h, trial));
      if (trial_score < best) best = trial_score, fitted = trial, improved = true;
    }
    if (!improved) break;
  }
  return fitted;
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
      convolution.added_mass_infinite = fitted_added_mass_infinite(convolution, memory, fit_weights(memory, body, std::numeric_limits<double>::infinity()));
      add(convolution, "fitted to the table's A(w) at the natural frequencies");
      // Refined on the RAO only where this convolution is the closest so far (header).
      const auto closest = std::min_element(choice.candidates.begin(), choice.candidates.end(),
                                            [](const RadiationCandidate& a, const RadiationCandidate& b) { return a.score() < b.score(); });
      if (!choice.candidates.back().error.accurate() && closest == choice.candidates.end() - 1) {
        convolution.added_mass_infinite = rao_fitted_added_mass_infinite(
            memory, body, [&](double w) { return convolution.transfer(w); }, convolution.added_mass_infinite);
        add(std::move(convolution), "fitted to the table's RAO");
      }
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
