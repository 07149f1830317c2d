#include "diagnosis/cause_fit_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrobem::diagnosis {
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

// BoundedFraction keeps a channel fraction of the misalignment matrix within (-0.5, 0.5): value =
// F tanh(u / F), F = 0.5. A channel reading half of another is a wrongly wired or labelled
// channel, not a misaligned axis (sin 30 deg); unbounded, a fraction of -1.8 "explained" the
// surge of a moored ship by its sway.
constexpr double kFractionLimit = 0.5;

// The limit A of a bounded A tanh(u / A) transform.
double tanh_limit(Transform t) { return t == Transform::BoundedAngle ? kAngleLimit : kFractionLimit; }

}  // namespace

std::vector<Transform> transforms(Cause cause) {
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping: return {Transform::Square, Transform::Square};
    case Cause::HorizontalRestoring: return {Transform::Square, Transform::Square, Transform::Square};
    case Cause::PassingShipSuction: return {Transform::Square};
    case Cause::InertiaError: return {Transform::BoundedLog, Transform::BoundedLog};
    case Cause::WaveGaugeGain: return {Transform::BoundedLog};
    case Cause::FrequencyDependentHeading: return {Transform::Log};
    case Cause::SensorMisalignment:
      return {Transform::BoundedAngle, Transform::BoundedFraction, Transform::BoundedFraction, Transform::BoundedFraction,
              Transform::BoundedFraction};
    default: return std::vector<Transform>(cause_parameters(cause).size(), Transform::Linear);
  }
}

double to_value(Transform t, double u) {
  switch (t) {
    case Transform::Square: return u * u;
    case Transform::Log: return std::exp(u);
    case Transform::BoundedLog: return std::exp(kFactorBound * std::tanh(u / kFactorBound));
    case Transform::BoundedAngle:
    case Transform::BoundedFraction: return tanh_limit(t) * std::tanh(u / tanh_limit(t));
    default: return u;
  }
}

double to_fitted(Transform t, double value) {
  switch (t) {
    case Transform::Log: return std::log(std::max(value, 1e-300));
    case Transform::BoundedLog:
      return kFactorBound * std::atanh(std::clamp(std::log(std::max(value, 1e-300)) / kFactorBound, -0.999999, 0.999999));
    case Transform::BoundedAngle:
    case Transform::BoundedFraction: return tanh_limit(t) * std::atanh(std::clamp(value / tanh_limit(t), -0.999999, 0.999999));
    case Transform::Square: return std::sqrt(std::max(value, 0.0));
    default: return value;
  }
}

double slope(Transform t, double u) {
  if (t == Transform::Log) return std::exp(u);
  if (t == Transform::BoundedLog) {
    const double th = std::tanh(u / kFactorBound);
    return to_value(t, u) * (1.0 - th * th);
  }
  if (t == Transform::BoundedAngle || t == Transform::BoundedFraction) {
    const double th = std::tanh(u / tanh_limit(t));
    return 1.0 - th * th;
  }
  if (t == Transform::Square) return 2.0 * u;  // signed: the delta method takes its magnitude
  return 1.0;
}

std::optional<double> bound_reached(Transform t, double value) {
  if (t == Transform::BoundedAngle || t == Transform::BoundedFraction) {
    if (std::abs(value) > tanh_limit(t) * (1.0 - kBoundMargin)) return std::copysign(tanh_limit(t), value);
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

// The grid of a fitted variable u from values of its parameter.
std::vector<double> fitted_grid(Transform t, const std::vector<double>& values) {
  std::vector<double> u;
  for (double v : values) u.push_back(to_fitted(t, v));
  return u;
}

// Natural-period ratios r = T / T_stated of the grids of the parameters that move a natural frequency.
const std::vector<double> kPeriodRatios = {0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.05, 1.1, 1.2, 1.35, 1.5, 1.75, 2.0};

// Inertia factors f with T(f) / T = r, T ~ sqrt(f I + A) (I the rigid inertia about the origin, A the
// added inertia A_inf of mode j), f = (r^2 (I + A) - A) / I, kept inside the factor's bounds.
std::vector<double> inertia_factor_grid(const ShipModel& ship, int j) {
  const double rigid = ship.mass_matrix()(j, j), added = ship.hydrodynamics->radiation.added_mass_infinite(j, j);
  std::vector<double> f;
  for (double r : kPeriodRatios) {
    const double value = (r * r * (rigid + added) - added) / rigid;
    if (value > 1.02 / kFactorLimit && value < 0.98 * kFactorLimit) f.push_back(value);
  }
  return f;
}

CauseFitSetup cause_fit_setup(Cause cause, const ForwardModel& model) {
  const ShipModel& ship = model.ship();
  CauseFitSetup setup;
  setup.cause = cause;
  const auto n = static_cast<Eigen::Index>(cause_parameters(cause).size());
  const std::vector<Transform> t = transforms(cause);
  setup.scale = Eigen::VectorXd::Ones(n);
  setup.grids.assign(static_cast<std::size_t>(n), {});
  setup.fitted.assign(static_cast<std::size_t>(n), true);
  switch (cause) {
    case Cause::ViscousRollDamping:
    case Cause::ViscousPitchDamping: {
      const int j = cause == Cause::ViscousRollDamping ? 3 : 4;
      const double i = inertia(ship, j), c = std::max(stiffness(ship, j), 1e-12 * i);
      const double critical = 2.0 * std::sqrt(i * c), natural = std::sqrt(c / i);
      const double sigma_v = std::max(measured_rms(model, mode_at(j)), 1e-4) * natural;
      const double linear = 0.05 * critical, quadratic = linear / (std::sqrt(8.0 / kPi) * sigma_v);
      setup.scale << std::sqrt(linear), std::sqrt(quadratic);
      std::vector<double> ratios = {0.0025, 0.005, 0.01, 0.02, 0.04, 0.08, 0.16};
      std::vector<double> b1, b2;
      for (double zeta : ratios) b1.push_back(zeta * critical), b2.push_back(zeta * critical / (std::sqrt(8.0 / kPi) * sigma_v));
      setup.grids[0] = fitted_grid(t[0], b1);
      // b_2 starts small beside the b_1 found (never at 0, where u^2 has no gradient), or over the grid.
      b2.insert(b2.begin(), 1e-3 * b2.front());
      setup.grids[1] = fitted_grid(t[1], b2);
      setup.first_stage = {true, false};  // b_1 alone first: b_1 and b_2 together only fix B_eq
      break;
    }
    case Cause::HorizontalRestoring: {
      const double w = 2.0 * kPi / 100.0, tp = model.peak_period();
      const int modes[3] = {0, 1, 5};
      for (int p = 0; p < 3; ++p) {
        const double m = inertia(ship, modes[p]);
        setup.scale[p] = std::sqrt(m * w * w);
        // No spring (a tiny one: u^2 needs u != 0), or natural periods 0.75-50 T_p.
        std::vector<double> c = {1e-6 * m * w * w};
        for (double factor : {0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 30.0, 50.0})
          c.push_back(m * std::pow(2.0 * kPi / (factor * tp), 2));
        setup.grids[static_cast<std::size_t>(p)] = fitted_grid(t[static_cast<std::size_t>(p)], c);
      }
      break;
    }
    case Cause::PassingShipSuction:
      setup.scale << std::sqrt(0.3);
      setup.grids[0] = fitted_grid(t[0], {0.1, 0.5, 1.0, 2.0});
      break;
    case Cause::InertiaError:
      setup.scale << 0.05, 0.05;
      setup.grids[0] = fitted_grid(t[0], inertia_factor_grid(ship, 3));
      setup.grids[1] = fitted_grid(t[1], inertia_factor_grid(ship, 4));
      break;
    case Cause::WaveGaugeGain: setup.scale << 0.05; break;
    case Cause::FrequencyDependentHeading: {
      setup.scale << 0.1;
      const double nominal = model.passing_speed() > 0.0 ? model.passing_speed() : 1.0;
      for (double f = 0.5; f <= 2.01; f += 0.1) setup.grids[0].push_back(std::log(nominal * f));
      break;
    }
    case Cause::HeadingOffset:
      setup.scale << 10.0;
      for (double d = -40.0; d <= 40.01; d += 5.0) setup.grids[0].push_back(d);
      break;
    case Cause::GaugeTimeOffset: {
      const double tp = model.peak_period();
      setup.scale << tp / 20.0;
      for (int k = -10; k <= 10; ++k) setup.grids[0].push_back(k * tp / 20.0);
      break;
    }
    case Cause::GmError: {
      // C44' = C44 + m g dGM with T'/T = r: dGM = C44 (1 / r^2 - 1) / (m g).
      const double mg = ship.mass.mass * ship.hydrodynamics->table.g;
      const double gm = stiffness(ship, 3) / mg;
      setup.scale << 0.05 * std::max(std::abs(gm), 0.01);
      if (gm > 0.0)
        for (double r : kPeriodRatios) setup.grids[0].push_back(gm * (1.0 / (r * r) - 1.0));
      break;
    }
    case Cause::SensorMisalignment: {
      // The angle held at 0 (the fractions carry the rotation); a fraction only where its channel is measured.
      setup.scale << 2.0, 0.02, 0.02, 0.02, 0.02;
      setup.fitted[0] = false;
      auto measured = [&](Mode m) { return std::find(model.modes().begin(), model.modes().end(), m) != model.modes().end(); };
      setup.fitted[1] = measured(Mode::Roll), setup.fitted[2] = measured(Mode::Pitch);
      setup.fitted[3] = measured(Mode::Surge), setup.fitted[4] = measured(Mode::Sway);
      break;
    }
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

}  // namespace hydrobem::diagnosis
