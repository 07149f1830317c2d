#include "experiments/cause_fit_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

// (M + A_inf) and C of mode j: the inertia and stiffness the scales are built from.
double inertia(const ShipModel& ship, int j) {
  return ship.mass_matrix()(j, j) + ship.hydrodynamics->radiation.added_mass_infinite(j, j);
}
double stiffness(const ShipModel& ship, int j) { return (ship.restoring() + ship.springs)(j, j); }

double measured_rms(const ForwardModel& model, Mode mode) {
  double sum = 0.0;
  for (int r = 0; r < model.runs(); ++r) sum += model.measured(r).col(index(mode)).squaredNorm() / model.samples_used(r);
  return std::sqrt(sum / model.runs());
}

// BoundedLog keeps a factor within (1/4, 4): value = exp(L tanh(u / L)), L = ln 4. Without the
// bound, a gauge gain or an inertia factor can "explain" motions far smaller than predicted by
// switching the response off (gain -> infinity), a degenerate fit rather than a cause.
constexpr double kFactorLimit = 4.0;
const double kFactorBound = std::log(kFactorLimit);

// BoundedAngle keeps a sensor's misalignment within (-45, 45) deg: value = A tanh(u / A), A = 45.
// Turned further, a roll sensor reads more pitch than roll: that is a swapped channel, not a
// misalignment, and an unbounded fit used it to trade roll for pitch (-89.5 deg on the seed-like
// passing-ship experiment of docs/passing-ship.md).
constexpr double kAngleLimit = 45.0;

}  // namespace

std::vector<Transform> transforms(Cause cause) {
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping: return {Transform::NonNegative, Transform::NonNegative};
    case Cause::HorizontalRestoring: return {Transform::NonNegative, Transform::NonNegative, Transform::NonNegative};
    case Cause::PassingShipSuction: return {Transform::NonNegative};
    case Cause::InertiaError: return {Transform::BoundedLog, Transform::BoundedLog};
    case Cause::WaveGaugeGain: return {Transform::BoundedLog};
    case Cause::FrequencyDependentHeading: return {Transform::Log};
    case Cause::SensorMisalignment: return {Transform::BoundedAngle};
    default: return std::vector<Transform>(cause_parameters(cause).size(), Transform::Linear);
  }
}

double to_value(Transform t, double u) {
  switch (t) {
    case Transform::NonNegative: return std::max(u, 0.0);
    case Transform::Log: return std::exp(u);
    case Transform::BoundedLog: return std::exp(kFactorBound * std::tanh(u / kFactorBound));
    case Transform::BoundedAngle: return kAngleLimit * std::tanh(u / kAngleLimit);
    default: return u;
  }
}

double to_fitted(Transform t, double value) {
  switch (t) {
    case Transform::Log: return std::log(std::max(value, 1e-300));
    case Transform::BoundedLog:
      return kFactorBound * std::atanh(std::clamp(std::log(std::max(value, 1e-300)) / kFactorBound, -0.999999, 0.999999));
    case Transform::BoundedAngle: return kAngleLimit * std::atanh(std::clamp(value / kAngleLimit, -0.999999, 0.999999));
    case Transform::NonNegative: return std::max(value, 0.0);
    default: return value;
  }
}

double slope(Transform t, double u) {
  if (t == Transform::Log) return std::exp(u);
  if (t == Transform::BoundedLog) {
    const double th = std::tanh(u / kFactorBound);
    return to_value(t, u) * (1.0 - th * th);
  }
  if (t == Transform::BoundedAngle) {
    const double th = std::tanh(u / kAngleLimit);
    return 1.0 - th * th;
  }
  return 1.0;
}

std::optional<double> bound_reached(Transform t, double value) {
  if (t == Transform::BoundedAngle) {
    if (std::abs(value) > kAngleLimit * (1.0 - kBoundMargin)) return std::copysign(kAngleLimit, value);
    return std::nullopt;
  }
  if (t != Transform::BoundedLog || !(value > 0.0)) return std::nullopt;
  const double log_value = std::log(value);
  if (log_value > kFactorBound - kBoundMargin) return kFactorLimit;
  if (log_value < -(kFactorBound - kBoundMargin)) return 1.0 / kFactorLimit;
  return std::nullopt;
}

std::vector<ParameterAtBound> parameters_at_bound(const std::vector<Effect>& effects) {
  std::vector<ParameterAtBound> out;
  for (const Effect& e : effects) {
    const std::vector<CauseParameter>& list = cause_parameters(e.cause);
    const std::vector<Transform> t = transforms(e.cause);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const double value = e.parameter(list[i].name);
      if (const std::optional<double> bound = bound_reached(t[i], value)) out.push_back({list[i].name, value, *bound});
    }
  }
  return out;
}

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

}  // namespace hydrobem::experiments
