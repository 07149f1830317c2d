#include "experiments/calibration.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "core/error.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::MatrixXd submatrix(const Matrix6d& m, const std::vector<int>& modes) {
  const auto n = static_cast<Eigen::Index>(modes.size());
  Eigen::MatrixXd r(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) r(i, j) = m(modes[static_cast<std::size_t>(i)], modes[static_cast<std::size_t>(j)]);
  return r;
}

Eigen::Index position_of(const std::vector<int>& modes, int mode) {
  for (std::size_t i = 0; i < modes.size(); ++i)
    if (modes[i] == mode) return static_cast<Eigen::Index>(i);
  return -1;
}

void require_roll_or_pitch(Mode mode) {
  if (mode != Mode::Roll && mode != Mode::Pitch)
    throw InputError("", 0, "mode", "the inertia is calibrated on roll or pitch decays, not " + to_string(mode));
}

// The eigenvalue of C_S v = lambda (M_S + A_S(w)) v whose eigenvector lies most in `mode`.
double mode_eigenvalue(const ShipModel& ship, Mode mode, double omega) {
  const std::vector<int> modes = coupled_modes(mode);
  const Eigen::MatrixXd stiffness = submatrix(ship.restoring() + ship.springs, modes);
  const Eigen::MatrixXd inertia = submatrix(ship.mass_matrix() + ship.hydrodynamics->added_mass(omega), modes);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (stiffness + stiffness.transpose()),
                                                                         0.5 * (inertia + inertia.transpose()));
  if (solver.info() != Eigen::Success) throw NumericalError("the coupled eigenproblem of " + to_string(mode) + " failed");
  const Eigen::Index j = position_of(modes, index(mode));
  Eigen::Index best = 0;
  double share = -1.0;
  for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k) {
    const Eigen::VectorXd v = solver.eigenvectors().col(k);  // normalised v' M v = 1
    const double s = v[j] * v[j] * inertia(j, j);
    if (s > share) share = s, best = k;
  }
  return solver.eigenvalues()[best];
}

// det(C_S - w^2 (M_S + A_S(w))) with the origin inertia of `mode` set to `inertia`.
double coupled_determinant(const ShipModel& ship, Mode mode, double omega, double inertia) {
  const std::vector<int> modes = coupled_modes(mode);
  Matrix6d m = ship.mass_matrix();
  m(index(mode), index(mode)) = inertia;
  const Eigen::MatrixXd k = submatrix(ship.restoring() + ship.springs - omega * omega * (m + ship.hydrodynamics->added_mass(omega)), modes);
  return k.determinant();
}

double radius_for_period(const ShipModel& ship, Mode mode, double period) {
  const double omega = 2.0 * kPi / period;
  const int j = index(mode);
  const double x0 = ship.mass_matrix()(j, j), x1 = 1.5 * x0;
  const double d0 = coupled_determinant(ship, mode, omega, x0), d1 = coupled_determinant(ship, mode, omega, x1);
  if (d1 == d0) throw NumericalError("the coupled determinant of " + to_string(mode) + " does not depend on its inertia");
  const double inertia = x0 - d0 * (x1 - x0) / (d1 - d0);  // exact: the determinant is affine in the inertia
  return gyration_radius_from_origin_inertia(ship.mass, j - 3, inertia);
}

}  // namespace

std::vector<int> coupled_modes(Mode mode) {
  require_roll_or_pitch(mode);
  return mode == Mode::Roll ? std::vector<int>{1, 3} : std::vector<int>{0, 2, 4};
}

double model_natural_period(const ShipModel& ship, Mode mode) {
  require_roll_or_pitch(mode);
  const int j = index(mode);
  const double inertia = ship.mass_matrix()(j, j) + ship.hydrodynamics->radiation.added_mass_infinite(j, j);
  const double c = (ship.restoring() + ship.springs)(j, j);
  if (!(c > 0.0)) throw NumericalError(to_string(mode) + " has no positive restoring (C = " + std::to_string(c) + "): no natural period");
  double omega = std::sqrt(c / inertia);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double lambda = mode_eigenvalue(ship, mode, omega);
    if (!(lambda > 0.0)) throw NumericalError("the coupled " + to_string(mode) + " eigenvalue is not positive");
    const double next = 0.5 * (omega + std::sqrt(lambda));  // relaxed: A(w) may vary fast near w
    if (std::abs(next - omega) < 1e-12 * omega) return 2.0 * kPi / next;
    omega = next;
  }
  throw NumericalError("the natural period of " + to_string(mode) + " did not converge in 200 iterations");
}

InertiaCalibration calibrate_inertia(const ShipModel& ship, Mode mode, const Estimate& natural_period) {
  require_roll_or_pitch(mode);
  if (!(natural_period.value > 0.0)) throw InputError("", 0, "natural_period", "must be > 0 s");
  InertiaCalibration c;
  c.mode = mode;
  c.measured_period = natural_period;
  const int axis = index(mode) - 3;
  c.gyration_radius_before = ship.mass.gyration_radii[axis];
  c.model_period_before = model_natural_period(ship, mode);
  c.gyration_radius.value = radius_for_period(ship, mode, natural_period.value);
  if (natural_period.standard_error > 0.0) {
    const double h = natural_period.standard_error;
    c.gyration_radius.standard_error =
        0.5 * std::abs(radius_for_period(ship, mode, natural_period.value + h) - radius_for_period(ship, mode, natural_period.value - h));
  }
  const ShipModel calibrated = with_inertia(ship, c);
  c.inertia_about_origin = calibrated.mass_matrix()(index(mode), index(mode));
  c.model_period_after = model_natural_period(calibrated, mode);
  return c;
}

ShipModel with_inertia(const ShipModel& ship, const InertiaCalibration& calibration) {
  ShipModel out = ship;
  out.mass.gyration_radii[index(calibration.mode) - 3] = calibration.gyration_radius.value;
  return out;
}

void DampingCalibrationOptions::validate() const {
  if (!(max_time_step >= 0.0)) throw InputError("", 0, "max_time_step", "must be >= 0 s (0 = automatic)");
  if (steps_per_period < 4) throw InputError("", 0, "steps_per_period", "must be >= 4, is " + std::to_string(steps_per_period));
  fit.validate();
}

DecaySimulation simulate_decay(const ShipModel& ship, Mode mode, double amplitude, double step, Eigen::Index samples,
                               double max_time_step, int steps_per_period) {
  const timedomain::BodyModel body = ship.body();
  const timedomain::ExternalForces external = ship.external();
  timedomain::StepperOptions probe;
  probe.time_step = 1e-6;
  probe.duration = 1.0;
  const timedomain::StabilityCheck check = timedomain::check_step(body, external, probe);
  double target = std::min(0.8 * check.largest_stable_step, 2.0 * kPi / (ship.hydrodynamics->excitation->omega_max() * steps_per_period));
  if (max_time_step > 0.0) target = std::min(target, max_time_step);
  const int substeps = std::max(1, static_cast<int>(std::ceil(step / target - 1e-9)));
  timedomain::StepperOptions options;
  options.time_step = step / substeps;
  options.output_every = substeps;
  options.duration = step * static_cast<double>(samples - 1);
  options.initial_position[index(mode)] = amplitude;
  const timedomain::SimulationResult run = timedomain::simulate(body, external, nullptr, options);
  DecaySimulation out;
  for (std::size_t k = 0; k < run.time.size() && out.time.size() < static_cast<std::size_t>(samples); ++k) {
    out.time.push_back(run.time[k]);
    out.values.push_back(run.position[k][index(mode)]);
  }
  return out;
}

DampingCalibration calibrate_damping(const ShipModel& ship, Mode mode, const Record& record, const DecayAnalysis& analysis,
                                     const DampingCalibrationOptions& options) {
  options.validate();
  const Eigen::VectorXd& x = record.motion(mode);
  const auto window = static_cast<Eigen::Index>(std::llround((analysis.fit_start_time - record.start) / record.step));
  Eigen::Index begin = window;
  if (options.from_release)
    for (Eigen::Index k = 0; k < window && k < x.size(); ++k)
      if (std::abs(x[k] - analysis.equilibrium_fit.value) > std::abs(x[begin] - analysis.equilibrium_fit.value)) begin = k;
  const auto count = static_cast<Eigen::Index>(analysis.fit_time.size()) + (window - begin);
  if (begin < 0 || begin + count > x.size() || count < 8) throw InputError(record.file.string(), 0, to_string(mode), "no decay window to fit");
  const Eigen::VectorXd measured = x.segment(begin, count);
  const int j = index(mode);

  // Scales: the critical damping 2 w_n (M + A(w_n)) and its quadratic counterpart per amplitude.
  const double omega = 2.0 * kPi / analysis.natural_period_fit.value;
  const double inertia = ship.mass_matrix()(j, j) + ship.hydrodynamics->added_mass(omega)(j, j);
  const double critical = 2.0 * omega * inertia;
  const double amplitude = std::abs(measured[0] - analysis.equilibrium_fit.value);

  // Start: the measured total damping minus the model's own (its decay without viscous damping).
  ShipModel bare = ship;
  bare.damping.linear[j] = bare.damping.quadratic[j] = 0.0;
  const DecaySimulation own = simulate_decay(bare, mode, measured[0] - analysis.equilibrium_fit.value, record.step, count,
                                             options.max_time_step, options.steps_per_period);
  double own_zeta = 0.0;
  try {
    DecayOptions decay;
    decay.quadratic = false;
    own_zeta = analyse_decay(Eigen::Map<const Eigen::VectorXd>(own.values.data(), static_cast<Eigen::Index>(own.values.size())), record.step,
                             0.0, decay)
                   .damping_ratio_fit.value;
  } catch (const InputError&) {
    own_zeta = 0.0;  // the bare model barely decays in the window: take its damping as none
  }
  const double b1_start = std::max(0.0, (analysis.damping_ratio_fit.value - own_zeta) * critical);
  const double b2_start = options.quadratic ? std::max(0.0, analysis.quadratic_fit.value * inertia) : 0.0;

  // Parameters: B_1, x(t_0), x_0 [, B_2] [, radius / nominal radius].
  const bool refine = options.refine_inertia && is_rotation(mode) && mode != Mode::Yaw;
  const int radius_index = options.quadratic ? 4 : 3;
  const int parameters = radius_index + (refine ? 1 : 0);
  const double radius = refine ? ship.mass.gyration_radii[j - 3] : 0.0;
  auto model_of = [&](const Eigen::VectorXd& p) {
    ShipModel trial = ship;
    trial.damping.linear[j] = std::abs(p[0]);  // |.| keeps the stepper's B >= 0; the fit lands on B >= 0
    trial.damping.quadratic[j] = options.quadratic ? std::abs(p[3]) : 0.0;
    if (refine) trial.mass.gyration_radii[j - 3] = radius * p[radius_index];
    return trial;
  };
  auto curve = [&](const Eigen::VectorXd& p) {
    const DecaySimulation s = simulate_decay(model_of(p), mode, p[1], record.step, count, options.max_time_step, options.steps_per_period);
    Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(s.values.data(), static_cast<Eigen::Index>(s.values.size()));
    return Eigen::VectorXd(v.array() + p[2]);
  };
  Eigen::VectorXd p0(parameters), scale(parameters);
  p0.head(3) << b1_start, measured[0] - analysis.equilibrium_fit.value, analysis.equilibrium_fit.value;
  scale.head(3) << std::max(b1_start, 0.01 * critical), amplitude, amplitude;
  if (options.quadratic) p0[3] = b2_start, scale[3] = std::max(b2_start, 0.01 * critical / (omega * amplitude));
  if (refine) p0[radius_index] = 1.0, scale[radius_index] = 0.01;
  const LeastSquaresFit fit = fit_nonlinear_least_squares(
      [&](const Eigen::VectorXd& p) { return Eigen::VectorXd(curve(p) - measured); }, p0, scale, options.fit);

  DampingCalibration c;
  c.mode = mode;
  c.linear = {std::abs(fit.parameters[0]), fit.standard_errors[0]};
  c.quadratic = options.quadratic ? Estimate{std::abs(fit.parameters[3]), fit.standard_errors[3]} : Estimate{0.0, 0.0};
  if (refine) c.gyration_radius = {radius * fit.parameters[radius_index], radius * fit.standard_errors[radius_index]};
  c.critical_damping = critical;
  c.rms_residual = fit.rms_residual;
  c.converged = fit.converged;
  const Eigen::VectorXd simulated = curve(fit.parameters);
  for (Eigen::Index k = 0; k < count; ++k) {
    const double t = record.start + record.step * static_cast<double>(begin + k);
    c.measured.time.push_back(t);
    c.measured.values.push_back(measured[k] - fit.parameters[2]);
    c.simulated.time.push_back(t);
    c.simulated.values.push_back(simulated[k] - fit.parameters[2]);
  }
  return c;
}

ShipModel with_damping(const ShipModel& ship, const DampingCalibration& calibration) {
  ShipModel out = ship;
  out.damping.linear[index(calibration.mode)] = calibration.linear.value;
  out.damping.quadratic[index(calibration.mode)] = calibration.quadratic.value;
  if (std::isfinite(calibration.gyration_radius.value)) out.mass.gyration_radii[index(calibration.mode) - 3] = calibration.gyration_radius.value;
  return out;
}

}  // namespace hydrobem::experiments
