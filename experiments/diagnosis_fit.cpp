#include "experiments/diagnosis_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

enum class Transform { Linear, NonNegative, Log, BoundedLog };

// BoundedLog keeps a factor within (1/4, 4): value = exp(L tanh(u / L)), L = ln 4. Without the
// bound, a gauge gain or an inertia factor can "explain" motions far smaller than predicted by
// switching the response off (gain -> infinity), a degenerate fit rather than a cause.
const double kFactorBound = std::log(4.0);

std::vector<Transform> transforms(Cause cause) {
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping: return {Transform::NonNegative, Transform::NonNegative};
    case Cause::HorizontalRestoring: return {Transform::NonNegative, Transform::NonNegative, Transform::NonNegative};
    case Cause::PassingShipSuction: return {Transform::NonNegative};
    case Cause::InertiaError: return {Transform::BoundedLog, Transform::BoundedLog};
    case Cause::WaveGaugeGain: return {Transform::BoundedLog};
    case Cause::FrequencyDependentHeading: return {Transform::Log};
    default: return std::vector<Transform>(cause_parameters(cause).size(), Transform::Linear);
  }
}

double to_value(Transform t, double u) {
  switch (t) {
    case Transform::NonNegative: return std::max(u, 0.0);
    case Transform::Log: return std::exp(u);
    case Transform::BoundedLog: return std::exp(kFactorBound * std::tanh(u / kFactorBound));
    default: return u;
  }
}

double to_fitted(Transform t, double value) {
  switch (t) {
    case Transform::Log: return std::log(std::max(value, 1e-300));
    case Transform::BoundedLog:
      return kFactorBound * std::atanh(std::clamp(std::log(std::max(value, 1e-300)) / kFactorBound, -0.999999, 0.999999));
    case Transform::NonNegative: return std::max(value, 0.0);
    default: return value;
  }
}

// d value / d u, for the delta method.
double slope(Transform t, double u) {
  if (t == Transform::Log) return std::exp(u);
  if (t == Transform::BoundedLog) {
    const double th = std::tanh(u / kFactorBound);
    return to_value(t, u) * (1.0 - th * th);
  }
  return 1.0;
}

// (M + A_inf) and C of mode j: the inertia and stiffness the scales are built from.
double inertia(const ShipModel& ship, int j) {
  return ship.mass_matrix()(j, j) + ship.hydrodynamics->memory.added_mass_infinite(j, j);
}
double stiffness(const ShipModel& ship, int j) { return (ship.restoring() + ship.springs)(j, j); }

double measured_rms(const ForwardModel& model, Mode mode) {
  double sum = 0.0;
  for (int r = 0; r < model.runs(); ++r) sum += model.measured(r).col(index(mode)).squaredNorm() / model.samples_used(r);
  return std::sqrt(sum / model.runs());
}

struct Layout {
  std::vector<Cause> causes;
  std::vector<Eigen::Index> offsets;
  Eigen::Index size = 0;
};

Layout layout_of(const std::vector<Effect>& effects) {
  Layout l;
  for (const Effect& e : effects) {
    l.causes.push_back(e.cause);
    l.offsets.push_back(l.size);
    l.size += static_cast<Eigen::Index>(cause_parameters(e.cause).size());
  }
  return l;
}

std::vector<Effect> effects_of(const Layout& l, const Eigen::VectorXd& u) {
  std::vector<Effect> effects;
  for (std::size_t i = 0; i < l.causes.size(); ++i) {
    const auto count = static_cast<Eigen::Index>(cause_parameters(l.causes[i]).size());
    effects.push_back(effect_from_fitted(l.causes[i], u.segment(l.offsets[i], count)));
  }
  return effects;
}

Eigen::VectorXd all_residuals(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  Eigen::Index total = 0;
  for (int r : runs) total += model.residual_count(r);
  Eigen::VectorXd out(total);
  Eigen::Index offset = 0;
  for (int r : runs) {
    model.residuals(r, effects, out, offset);
    offset += model.residual_count(r);
  }
  return out;
}

}  // namespace

CauseFitSetup cause_fit_setup(Cause cause, const ForwardModel& model) {
  const ShipModel& ship = model.ship();
  CauseFitSetup setup;
  setup.cause = cause;
  const auto n = static_cast<Eigen::Index>(cause_parameters(cause).size());
  setup.scale = Eigen::VectorXd::Ones(n);
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping: {
      const int j = cause == Cause::ViscousRollDamping ? 3 : 4;
      const double i = inertia(ship, j), c = std::max(stiffness(ship, j), 1e-12 * i);
      const double critical = 2.0 * std::sqrt(i * c), natural = std::sqrt(c / i);
      const double sigma_v = std::max(measured_rms(model, mode_at(j)), 1e-4) * natural;
      setup.scale << 0.05 * critical, 0.05 * critical / (std::sqrt(8.0 / kPi) * sigma_v);
      break;
    }
    case Cause::HorizontalRestoring: {
      const double w = 2.0 * kPi / 100.0;
      setup.scale << inertia(ship, 0) * w * w, inertia(ship, 1) * w * w, inertia(ship, 5) * w * w;
      break;
    }
    case Cause::PassingShipSuction:
      setup.scale << 0.3;
      setup.grid = {0.0, 0.5, 1.0, 2.0};
      break;
    case Cause::InertiaError: setup.scale << 0.05, 0.05; break;
    case Cause::WaveGaugeGain: setup.scale << 0.05; break;
    case Cause::FrequencyDependentHeading: {
      setup.scale << 0.1;
      const double nominal = model.passing_speed() > 0.0 ? model.passing_speed() : 1.0;
      for (double f = 0.5; f <= 2.01; f += 0.1) setup.grid.push_back(std::log(nominal * f));
      break;
    }
    case Cause::HeadingOffset:
      setup.scale << 10.0;
      for (double d = -40.0; d <= 40.01; d += 5.0) setup.grid.push_back(d);
      break;
    case Cause::GaugeTimeOffset: {
      const double tp = model.peak_period();
      setup.scale << tp / 20.0;
      for (int k = -10; k <= 10; ++k) setup.grid.push_back(k * tp / 20.0);
      break;
    }
    case Cause::GmError: {
      const double gm = stiffness(ship, 3) / (ship.mass.mass * ship.hydrodynamics->table.g);
      setup.scale << 0.05 * std::max(std::abs(gm), 0.01);
      break;
    }
    case Cause::SensorMisalignment:
      setup.scale << 2.0;
      for (double d = -10.0; d <= 10.01; d += 2.0) setup.grid.push_back(d);
      break;
    default: break;
  }
  return setup;
}

Effect effect_from_fitted(Cause cause, const Eigen::VectorXd& u) {
  const std::vector<Transform> t = transforms(cause);
  Eigen::VectorXd values(u.size());
  for (Eigen::Index i = 0; i < u.size(); ++i) values[i] = to_value(t[static_cast<std::size_t>(i)], u[i]);
  return Effect::from_values(cause, values);
}

Eigen::VectorXd fitted_from_effect(const Effect& effect) {
  const std::vector<Transform> t = transforms(effect.cause);
  Eigen::VectorXd u = effect.values();
  for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = to_fitted(t[static_cast<std::size_t>(i)], u[i]);
  return u;
}

double effects_cost(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  return all_residuals(model, runs, effects).squaredNorm();
}

double effective_samples(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  double total = 0.0;
  for (int r : runs) {
    Eigen::VectorXd residual(model.residual_count(r));
    model.residuals(r, effects, residual, 0);
    const auto n = static_cast<Eigen::Index>(model.samples_used(r));
    for (std::size_t j = 0; j < model.modes().size(); ++j) {
      const ComplexVector bins = real_fft(residual.segment(static_cast<Eigen::Index>(j) * n, n), n);
      double sum = 0.0, sum_square = 0.0;
      for (std::size_t k = 1; k < bins.size(); ++k) {
        const double p = std::norm(bins[k]);
        sum += p, sum_square += p * p;
      }
      total += sum_square > 0.0 ? std::min(2.0 * sum * sum / sum_square, static_cast<double>(n)) : static_cast<double>(n);
    }
  }
  return total;
}

EffectsFit fit_effects(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& start, bool grid_start) {
  HYDROBEM_VERIFY(!start.empty(), "no effect to fit");
  const Layout layout = layout_of(start);
  Eigen::VectorXd u(layout.size), scale(layout.size);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const Eigen::VectorXd ui = fitted_from_effect(start[i]);
    u.segment(layout.offsets[i], ui.size()) = ui;
    scale.segment(layout.offsets[i], ui.size()) = cause_fit_setup(start[i].cause, model).scale;
  }
  const ResidualFunction residuals = [&](const Eigen::VectorXd& p) { return all_residuals(model, runs, effects_of(layout, p)); };
  if (grid_start) {
    const CauseFitSetup setup = cause_fit_setup(start.back().cause, model);
    const Eigen::Index first = layout.offsets.back();
    double best = residuals(u).squaredNorm();
    Eigen::VectorXd trial = u;
    for (double g : setup.grid) {
      trial[first] = g;
      const double cost = residuals(trial).squaredNorm();
      if (cost < best) best = cost, u[first] = g;
    }
  }
  NonlinearFitOptions options;
  options.max_iterations = 40;
  options.tolerance = 1e-7;
  options.difference_step = 1e-4;
  const LeastSquaresFit fit = fit_nonlinear_least_squares(residuals, u, scale, options);

  EffectsFit out;
  out.effects = effects_of(layout, fit.parameters);
  out.converged = fit.converged;
  out.cost = residuals(fit.parameters).squaredNorm();
  out.effective_samples = effective_samples(model, runs, out.effects);
  for (int r : runs) out.residual_count += static_cast<double>(model.residual_count(r));
  const double inflation = std::sqrt(out.residual_count / std::max(out.effective_samples, 1.0));
  out.standard_errors.resize(layout.size);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const std::vector<Transform> t = transforms(layout.causes[i]);
    for (std::size_t j = 0; j < t.size(); ++j) {
      const Eigen::Index at = layout.offsets[i] + static_cast<Eigen::Index>(j);
      out.standard_errors[at] = inflation * fit.standard_errors[at] * slope(t[j], fit.parameters[at]);
    }
  }
  return out;
}

}  // namespace hydrobem::experiments
