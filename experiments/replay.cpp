#include "experiments/replay.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "experiments/equivalent_linearisation.hpp"
#include "experiments/spectral.hpp"
#include "experiments/wave_band.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

void check_gauge(const GaugeRecord& gauge) {
  if (gauge.elevation.size() < 4 || !(gauge.step > 0.0))
    throw InputError("", 0, "gauge", "a gauge record needs at least 4 samples and a step > 0 s");
}

// k (x_g cos beta + y_g sin beta) / k: the gauge's distance ahead of the origin along the wave.
double gauge_distance(const GaugeRecord& gauge, double heading_deg) {
  const double beta = heading_deg * kPi / 180.0;
  return gauge.x * std::cos(beta) + gauge.y * std::sin(beta);
}

}  // namespace

Eigen::VectorXd elevation_at_origin(const GaugeRecord& gauge, double heading_deg, double g, double depth) {
  check_gauge(gauge);
  const Eigen::Index n = gauge.elevation.size(), length = padded_length(n);
  ComplexVector bins = real_fft(gauge.elevation.array() - gauge.elevation.mean(), length);
  const double distance = gauge_distance(gauge, heading_deg);
  for (Eigen::Index k = 1; k < static_cast<Eigen::Index>(bins.size()); ++k)
    bins[static_cast<std::size_t>(k)] *= std::polar(1.0, core::wave_number(bin_frequency(k, length, gauge.step), depth, g) * distance);
  return inverse_real_fft(bins, length).head(n);
}

void TimeDomainReplayOptions::validate() const {
  if (!(max_time_step >= 0.0)) throw InputError("", 0, "max_time_step", "must be >= 0 s (0 = automatic), is " + std::to_string(max_time_step));
  if (steps_per_period < 4) throw InputError("", 0, "steps_per_period", "must be >= 4, is " + std::to_string(steps_per_period));
}

void FrequencyDomainReplayOptions::validate() const {
  if (max_iterations < 1) throw InputError("", 0, "max_iterations", "must be >= 1, is " + std::to_string(max_iterations));
  if (!(tolerance > 0.0)) throw InputError("", 0, "tolerance", "must be > 0, is " + std::to_string(tolerance));
  if (!(wave_band_factor >= 0.0) || !std::isfinite(wave_band_factor))
    throw InputError("", 0, "wave_band_factor", "must be >= 0, is " + std::to_string(wave_band_factor));
}

ReplayResult replay_time_domain(const ShipModel& ship, const GaugeRecord& gauge, double heading_deg,
                                const TimeDomainReplayOptions& options) {
  options.validate();
  check_gauge(gauge);
  const timedomain::BodyModel body = ship.body();
  const timedomain::ExternalForces external = ship.external();
  const HydrodynamicModel& h = *ship.hydrodynamics;

  // The step: stable with the stepper's margin, and steps_per_period at the table's last frequency.
  timedomain::StepperOptions probe;
  probe.time_step = 1e-6;
  probe.duration = 1.0;
  const timedomain::StabilityCheck check = timedomain::check_step(body, external, probe);
  double target = std::min(0.8 * check.largest_stable_step, 2.0 * kPi / (h.excitation->omega_max() * options.steps_per_period));
  if (options.max_time_step > 0.0) target = std::min(target, options.max_time_step);
  const int substeps = std::max(1, static_cast<int>(std::ceil(gauge.step / target - 1e-9)));

  ReplayResult result;
  result.step = gauge.step;
  timedomain::WaveRecord record;
  record.step = gauge.step / (2.0 * substeps);
  const Eigen::VectorXd fine = upsample(gauge.elevation, 2 * substeps);
  record.elevation.assign(fine.data(), fine.data() + fine.size());
  record.gauge_x = gauge.x, record.gauge_y = gauge.y, record.heading_deg = heading_deg;
  const timedomain::ForceSeries force = timedomain::record_excitation(record, *h.excitation, result.warnings);

  timedomain::StepperOptions stepper;
  stepper.time_step = gauge.step / substeps;
  stepper.output_every = substeps;
  stepper.duration = gauge.step * static_cast<double>(gauge.elevation.size() - 1);
  const timedomain::SimulationResult run = timedomain::simulate(body, external, &force, stepper);
  result.warnings.insert(result.warnings.end(), run.warnings.begin(), run.warnings.end());
  const auto n = std::min<Eigen::Index>(gauge.elevation.size(), static_cast<Eigen::Index>(run.position.size()));
  result.motions = Eigen::MatrixXd::Zero(gauge.elevation.size(), 6);
  for (Eigen::Index k = 0; k < n; ++k) result.motions.row(k) = run.position[static_cast<std::size_t>(k)].transpose();
  return result;
}

ReplayResult replay_frequency_domain(const ShipModel& ship, const GaugeRecord& gauge, double heading_deg,
                                     const FrequencyDomainReplayOptions& options) {
  options.validate();
  check_gauge(gauge);
  const HydrodynamicModel& h = *ship.hydrodynamics;
  const Eigen::Index n = gauge.elevation.size(), length = padded_length(n);
  const ComplexVector eta = real_fft(gauge.elevation.array() - gauge.elevation.mean(), length);
  const double distance = gauge_distance(gauge, heading_deg);
  const auto bins = static_cast<Eigen::Index>(eta.size());
  WaveBand band;
  band.first = 1, band.last = eta.size() - 1;
  if (options.wave_band_factor > 0.0)
    band = wave_band(eta, static_cast<double>(length) / static_cast<double>(n), options.wave_band_factor);

  // Per bin of the band: the wave at the origin times the excitation, and the impedance without B_eq.
  std::vector<Vector6cd> force(static_cast<std::size_t>(bins), Vector6cd::Zero());
  std::vector<Matrix6cd> impedance(static_cast<std::size_t>(bins), Matrix6cd::Identity());
  std::vector<double> omega(static_cast<std::size_t>(bins), 0.0);
  for (Eigen::Index k = 1; k < bins; ++k) {
    const double w = bin_frequency(k, length, gauge.step);
    omega[static_cast<std::size_t>(k)] = w;
    const double weight = band_weight(static_cast<std::size_t>(k), band);
    if (w > h.excitation->omega_max() || weight == 0.0) continue;
    const double wavenumber = core::wave_number(w, h.table.depth, h.table.g);
    force[static_cast<std::size_t>(k)] = weight * h.excitation->at(w, heading_deg) * std::polar(1.0, wavenumber * distance) * eta[static_cast<std::size_t>(k)];
    impedance[static_cast<std::size_t>(k)] = ship.impedance(w, options.radiation);
  }

  std::vector<Vector6cd> response(static_cast<std::size_t>(bins), Vector6cd::Zero());
  Vector6d equivalent = Vector6d::Zero();
  EquivalentDampingIteration iteration_step;  // experiments/equivalent_linearisation.hpp
  const bool quadratic = options.linearise_quadratic && ship.damping.quadratic.cwiseAbs().maxCoeff() > 0.0;
  ReplayResult result;
  result.step = gauge.step;
  for (int iteration = 0; iteration < (quadratic ? options.max_iterations : 1); ++iteration) {
    Vector6d velocity_square_sum = Vector6d::Zero();
    for (Eigen::Index k = 1; k < bins; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (force[kk].isZero(0.0)) continue;
      Matrix6cd z = impedance[kk];
      z.diagonal() += std::complex<double>(0.0, omega[kk]) * equivalent.cast<std::complex<double>>();
      response[kk] = z.partialPivLu().solve(force[kk]);
      // Parseval over the padded record: sum_t v^2 = (1/L) sum over all bins |V_k|^2, each
      // positive bin standing for itself and its negative twin.
      velocity_square_sum += 2.0 * (omega[kk] * response[kk].cwiseAbs()).cwiseAbs2() / static_cast<double>(length);
    }
    if (!quadratic) break;
    const Vector6d sigma = (velocity_square_sum / static_cast<double>(n)).cwiseSqrt();
    const Vector6d next = std::sqrt(8.0 / kPi) * sigma.cwiseProduct(ship.damping.quadratic);
    const double change = (next - equivalent).cwiseAbs().maxCoeff() / std::max(next.cwiseAbs().maxCoeff(), 1e-300);
    equivalent = iteration_step.next(equivalent, next);
    if (change < options.tolerance) break;
    if (iteration + 1 == options.max_iterations)
      result.warnings.push_back("the equivalent linearisation of the quadratic damping did not converge in " +
                                std::to_string(options.max_iterations) + " iterations (last relative change " + std::to_string(change) + ")");
  }

  result.motions.resize(n, 6);
  for (int mode = 0; mode < 6; ++mode) {
    ComplexVector spectrum(static_cast<std::size_t>(bins), 0.0);
    for (Eigen::Index k = 1; k < bins; ++k) spectrum[static_cast<std::size_t>(k)] = response[static_cast<std::size_t>(k)][mode];
    result.motions.col(mode) = inverse_real_fft(spectrum, length).head(n);
  }
  return result;
}

}  // namespace hydrobem::experiments
