#include "diagnosis/model_extension.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "diagnosis/hull_estimate.hpp"
#include "experiments/equivalent_linearisation.hpp"
#include "experiments/replay_workflow.hpp"
#include "experiments/wave_band.hpp"
#include "wake/passing_track.hpp"
#include "wake/suction_force.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kPassingBlockCoefficient = 4.0 / 9.0;  // the Wigley form, as synthesize.hpp assumes

using Complex = std::complex<double>;

// What a set of effects does, gathered once per prediction.
struct EffectSummary {
  double heading_offset_deg = 0.0;
  std::optional<double> kelvin_speed;
  double gauge_gain = 1.0;
  double time_offset = 0.0;
  double suction_gain = 0.0;
  bool changes_model = false;
  bool changes_waves = false;  // heading: the force must be recomputed
};

EffectSummary summarise(const std::vector<Effect>& effects) {
  EffectSummary s;
  for (const Effect& e : effects) {
    switch (e.cause) {
      case Cause::HeadingOffset:
        s.heading_offset_deg += e.parameter("heading_offset_deg");
        s.changes_waves = true;
        break;
      case Cause::FrequencyDependentHeading:
        s.kelvin_speed = e.parameter("speed_m_s");
        s.changes_waves = true;
        break;
      case Cause::WaveGaugeGain: s.gauge_gain *= e.parameter("gauge_gain"); break;
      case Cause::GaugeTimeOffset: s.time_offset += e.parameter("time_offset_s"); break;
      case Cause::PassingShipSuction: s.suction_gain += e.parameter("suction_gain"); break;
      case Cause::ViscousRollDamping:
      case Cause::ViscousPitchDamping:
      case Cause::InertiaError:
      case Cause::GmError:
      case Cause::HorizontalRestoring: s.changes_model = true; break;
      default: break;
    }
  }
  return s;
}

wake::PassingTrack track_of(const PassingShip& p) {
  wake::PassingTrack track;
  track.speed = p.speed;
  track.direction_deg = p.direction_deg;
  track.track_x = 0.0;
  track.track_y = p.track_y;
  track.abeam_time = p.abeam_time.value_or(0.0);
  return track;
}

// A heading the table can interpolate: turned by whole turns into the table's range when it
// fits, else clamped to the nearer end (a fit may try headings beyond the table; there the
// prediction is flat rather than an error).
double heading_in_table(const std::vector<double>& headings, double heading) {
  const auto [low, high] = std::minmax_element(headings.begin(), headings.end());
  const double wrapped = *low + std::fmod(std::fmod(heading - *low, 360.0) + 360.0, 360.0);
  if (wrapped <= *high) return wrapped;
  return wrapped - *high <= *low + 360.0 - wrapped ? *high : *low;
}

// The modes whose rows or columns the change D(w) = Z(w) - Z0(w) touches: those of the changed
// mass, stiffness and linear damping, and every mode with quadratic damping (its B_eq).
std::vector<int> changed_modes(const Matrix6d& d_mass, const Matrix6d& d_stiffness, const Vector6d& d_linear,
                               const Vector6d& quadratic, bool linearise) {
  std::vector<int> modes;
  for (int j = 0; j < 6; ++j) {
    const bool matrices = !d_mass.row(j).isZero(0.0) || !d_mass.col(j).isZero(0.0) || !d_stiffness.row(j).isZero(0.0) ||
                          !d_stiffness.col(j).isZero(0.0);
    if (matrices || d_linear[j] != 0.0 || (linearise && quadratic[j] != 0.0)) modes.push_back(j);
  }
  return modes;
}

// Small complex matrices (at most 6 x 6) without heap allocation.
using SmallMatrix = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVector = Eigen::Matrix<Complex, Eigen::Dynamic, 1, 0, 6, 1>;

// A x = b for a small system: one and two unknowns directly (Cramer's rule, stable for 2 x 2:
// Higham 2002, Accuracy and Stability of Numerical Algorithms, sec. 1.10.1), more by partial-pivot LU.
// 1 / z as conj(z) / |z|^2: the systems here are I + D G, of order one, so |z|^2 neither
// overflows nor underflows, and it spares the library's guarded complex division.
Complex reciprocal(Complex z) { return std::conj(z) / std::norm(z); }

SmallVector solve_small(const SmallMatrix& a, const SmallVector& b) {
  if (a.rows() == 1) return SmallVector::Constant(1, b[0] * reciprocal(a(0, 0)));
  if (a.rows() == 2) {
    const Complex inverse_det = reciprocal(a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0));
    SmallVector x(2);
    x << (b[0] * a(1, 1) - a(0, 1) * b[1]) * inverse_det, (a(0, 0) * b[1] - b[0] * a(1, 0)) * inverse_det;
    return x;
  }
  return a.partialPivLu().solve(b);
}

// The samples a prediction reaches ahead of its record: the prediction at t needs the gauge record
// up to t + tau, because the excitation relative to the elevation at the origin is not causal (a
// long hull meets a wave before its origin does, over about L / (2 c)) and the gauge-to-origin
// shift e^{ik d} leads it by d / c when the gauge is down-wave. Measured, not estimated: the
// impulse response h_j of each measured mode (the band's transfer functions `transfer`, inverse
// FFT over the padded `length`) has its acausal part at the end of the circular array; tau is the
// least lag beyond which that part holds less than kAcausalEnergy of h_j's energy. The last tau
// samples of a record miss the waves after it, so the misfit leaves them out.
constexpr double kAcausalEnergy = 1e-3;

// The least share of the suction's sway force energy, in the best repeat, inside the scored part
// of the records for the cause to be tried.
constexpr double kLeastScoredSuction = 0.1;

Eigen::Index acausal_span(const std::vector<ComplexVector>& transfer, Eigen::Index length, const std::vector<Mode>& modes) {
  Eigen::Index span = 0;
  for (Mode mode : modes) {
    const Eigen::VectorXd h = inverse_real_fft(transfer[static_cast<std::size_t>(index(mode))], length);
    const double total = h.squaredNorm();
    if (!(total > 0.0)) continue;
    // h at lag -m is h[length - m], m = 1..length/2.
    double acausal = 0.0;
    Eigen::Index lag = length / 2;
    for (Eigen::Index m = length / 2; m >= 1; --m) {
      acausal += h[length - m] * h[length - m];
      if (acausal > kAcausalEnergy * total) break;
      lag = m - 1;
    }
    span = std::max(span, lag);
  }
  return span;
}

}  // namespace

void ForwardModelOptions::validate() const {
  replay.validate();
  require_option(misfit.skip_start >= 0.0 && std::isfinite(misfit.skip_start), "misfit.skip_start", misfit.skip_start,
                 "must be >= 0 s");
  if (heading_deg) require_option(std::isfinite(*heading_deg), "heading_deg", *heading_deg, "must be finite");
  require_option(relaxation > 0.0 && relaxation <= 1.0, "relaxation", relaxation, "must be in (0, 1]");
}

std::optional<SuctionHulls> suction_hulls(const Experiment& experiment, const ShipModel& ship, std::string& why_not) {
  const ShipDescription& stated = experiment.ship;
  if (!experiment.passing_ship) {
    why_not = "the experiment has no [passing_ship]";
    return std::nullopt;
  }
  const PassingShip& p = *experiment.passing_ship;
  if (!p.abeam_time) {
    why_not = "the [passing_ship] has no abeam_time_s";
    return std::nullopt;
  }
  SuctionHulls hulls;
  hulls.passing = wake::hull_from_block_coefficient(p.length, p.beam, p.draft, kPassingBlockCoefficient);
  if (stated.length && stated.beam && stated.draft) {
    const double cb = std::clamp(stated.mass / (experiment.rho * *stated.length * *stated.beam * *stated.draft), 0.25, 0.99);
    hulls.at_rest = wake::hull_from_block_coefficient(*stated.length, *stated.beam, *stated.draft, cb);
    if (!stated.dimensions_source.empty()) {
      std::ostringstream note;
      note << std::setprecision(3) << "suction: the main dimensions of the moored ship from " << stated.dimensions_source
           << ": L = " << *stated.length << " m, B = " << *stated.beam << " m, T = " << *stated.draft << " m, Cb = " << cb;
      hulls.estimated = note.str();
    }
    return hulls;
  }
  const Matrix6d c = ship.restoring();
  const std::optional<MainDimensions> d =
      main_dimensions_from_hydrostatics(ship.mass.mass, experiment.rho, ship.hydrodynamics->table.g, c(2, 2), c(4, 4), why_not);
  if (!d) {
    why_not = "the experiment's [ship] has no length_m, beam_m and draft_m, and " + why_not;
    return std::nullopt;
  }
  hulls.at_rest = wake::hull_from_block_coefficient(d->length, d->beam, d->draft, std::clamp(d->block_coefficient, 0.25, 0.99));
  std::ostringstream note;
  note << std::setprecision(3) << "suction: the experiment states no main dimensions of the moored ship; estimated from its mass "
       << "and the tables' C33 and C55 (diagnosis/hull_estimate.hpp, B/T = " << kAssumedBeamToDraft << " assumed): L = " << d->length
       << " m, B = " << d->beam << " m, T = " << d->draft << " m, Cb = " << d->block_coefficient;
  hulls.estimated = note.str();
  return hulls;
}

std::optional<Eigen::MatrixXd> suction_force_series(const SuctionHulls& hulls, const Experiment& experiment, const Record& record,
                                                    std::string& why_not) {
  try {
    const wake::SuctionModel model(hulls.passing, hulls.at_rest, experiment.rho, experiment.depth);
    wake::TimeGrid grid;
    grid.start = record.start, grid.step = record.step, grid.count = static_cast<int>(record.samples);
    const std::vector<wake::SuctionForce> series = wake::suction_series(model, track_of(*experiment.passing_ship), grid);
    Eigen::MatrixXd force = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(series.size()), 6);
    for (std::size_t k = 0; k < series.size(); ++k) {
      force(static_cast<Eigen::Index>(k), 0) = series[k].surge;
      force(static_cast<Eigen::Index>(k), 1) = series[k].sway;
      force(static_cast<Eigen::Index>(k), 5) = series[k].yaw;
    }
    return force;
  } catch (const InputError& error) {
    why_not = std::string("the suction model refuses the passing ship: ") + error.what();
    return std::nullopt;
  }
}

double kelvin_heading_deg(double omega, double speed, double g, double depth, double direction_deg, int side) {
  // cos theta = c(w) / U, c = w / k(w) the phase speed (cause.hpp; deep water g / (U w)).
  const double k = core::wave_number(omega, depth, g);
  const double ratio = k > 0.0 ? omega / (k * speed) : 1.0;
  const double theta = ratio >= 1.0 ? 0.0 : std::acos(ratio);
  return direction_deg + side * theta / kDeg;
}

// The bins of one record grid and the stated model's impedance on them, shared by its runs.
struct ForwardModel::Grid {
  Eigen::Index length = 0;
  double step = 0.0;
  std::vector<double> omega;          // bins 0..count-1, all <= the table's last frequency
  std::vector<double> wavenumber;
  std::vector<Matrix6cd> impedance;   // Z0(w_k) without B_eq
  std::vector<Matrix6cd> inverse;     // Z0^{-1}
};

struct ForwardModel::PreparedRun {
  std::shared_ptr<const Grid> grid;
  Eigen::Index samples = 0;
  double gauge_x = 0.0, gauge_y = 0.0, heading_deg = 0.0;
  ComplexVector eta;                  // gauge bins (mean removed), grid's bins only
  std::vector<Vector6cd> wave_force;  // X(w, beta_nominal) e^{ik d} eta per bin
  std::vector<Vector6cd> suction;     // F_s(w) of gain 1; empty when not applicable
  std::string suction_why_not;
  Vector6d gauge_noise_response = Vector6d::Zero();  // s_g^2 (2 / L) sum_band |H_j|^2 (noise_floor)
};

ForwardModel::ForwardModel(const ShipModel& ship, const Experiment& experiment, const ForwardModelOptions& options)
    : ship_(ship), options_(options), passing_(experiment.passing_ship), g_(ship.hydrodynamics->table.g),
      depth_(ship.hydrodynamics->table.depth) {
  options.validate();
  if (experiment.runs.empty()) throw InputError((experiment.folder / "experiment.toml").string(), 0, "runs", "no runs to diagnose");
  const HydrodynamicModel& h = *ship.hydrodynamics;
  for (int m = 0; m < 6; ++m) {
    bool everywhere = true;
    for (const Run& run : experiment.runs) everywhere = everywhere && run.record.has(mode_at(m));
    if (everywhere) modes_.push_back(mode_at(m));
  }
  if (modes_.empty())
    throw InputError(experiment.runs.front().record.file.string(), 1, "motions", "no motion column that every run records");

  // Per run: the gauge's bins and its wave band (every bin when wave_band_factor is 0).
  struct Gauged {
    GaugeRecord gauge;
    ComplexVector eta;
    experiments::WaveBand band;
  };
  std::vector<Gauged> gauged;
  for (const Run& run : experiment.runs) {
    std::string gauge_name;
    Gauged g{gauge_of_run(experiment, run, options.gauge, gauge_name), {}, {}};
    if (g.gauge.elevation.size() < 4) throw InputError(run.record.file.string(), 1, "t_s", "a run needs at least 4 samples");
    const Eigen::Index length = padded_length(g.gauge.elevation.size());
    g.eta = real_fft(g.gauge.elevation.array() - g.gauge.elevation.mean(), length);
    const double padding = static_cast<double>(length) / static_cast<double>(g.gauge.elevation.size());
    if (options.replay.wave_band_factor > 0.0) {
      g.band = experiments::wave_band(g.eta, padding, options.replay.wave_band_factor);
    } else {
      g.band.first = 1, g.band.last = g.eta.size() - 1;
      g.band.noise_density = experiments::noise_density(g.eta, padding);
    }
    gauged.push_back(std::move(g));
  }
  // Grids: the bins up to the table's last frequency and the widest band of their runs.
  std::map<std::pair<Eigen::Index, double>, std::size_t> widest;
  for (const Gauged& g : gauged) {
    std::size_t& w = widest[{padded_length(g.gauge.elevation.size()), g.gauge.step}];
    w = std::max(w, g.band.last + 1);
  }
  std::map<std::pair<Eigen::Index, double>, std::shared_ptr<Grid>> grids;
  for (const auto& [key, band] : widest) {
    auto grid = std::make_shared<Grid>();
    grid->length = key.first, grid->step = key.second;
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(band); ++k) {
      const double w = bin_frequency(k, grid->length, grid->step);
      if (w > h.excitation->omega_max()) break;
      grid->omega.push_back(w);
      grid->wavenumber.push_back(core::wave_number(w, depth_, g_));
      const Matrix6cd z = k == 0 ? Matrix6cd::Identity() : ship.impedance(w, options.replay.radiation);
      grid->impedance.push_back(z);
      grid->inverse.push_back(z.inverse());
    }
    grids[key] = grid;
  }

  std::string hulls_why_not;
  double scored_suction = 0.0;  // the largest share of a run's sway suction energy the misfit scores
  std::vector<std::shared_ptr<PreparedRun>> editable;  // runs_, before they are final
  const std::optional<SuctionHulls> hulls = suction_hulls(experiment, ship, hulls_why_not);
  if (hulls && !hulls->estimated.empty()) notes_.push_back(hulls->estimated);
  for (std::size_t r = 0; r < experiment.runs.size(); ++r) {
    const Run& run = experiment.runs[r];
    const GaugeRecord& gauge = gauged[r].gauge;
    auto prepared = std::make_shared<PreparedRun>();
    prepared->samples = gauge.elevation.size();
    prepared->gauge_x = gauge.x, prepared->gauge_y = gauge.y;
    prepared->heading_deg = heading_of_run(run, options.heading_deg);
    const Eigen::Index length = padded_length(prepared->samples);
    prepared->grid = grids.at({length, gauge.step});
    const Grid& grid = *prepared->grid;
    const experiments::WaveBand& band = gauged[r].band;
    const std::size_t count = std::min(grid.omega.size(), band.last + 1), from = std::max<std::size_t>(1, band.first / 2);
    prepared->eta.assign(grid.omega.size(), 0.0);
    for (std::size_t k = from; k < count; ++k) prepared->eta[k] = experiments::band_weight(k, band) * gauged[r].eta[k];
    prepared->wave_force.assign(grid.omega.size(), Vector6cd::Zero());
    const double beta = prepared->heading_deg * kDeg;
    const double distance = gauge.x * std::cos(beta) + gauge.y * std::sin(beta);
    // The stated model's response to the gauge's elevation, |H_j|^2 summed over the band (noise_floor).
    Vector6d response_power = Vector6d::Zero();
    std::vector<ComplexVector> transfer(6, ComplexVector(static_cast<std::size_t>(length / 2 + 1), 0.0));
    for (std::size_t k = from; k < count; ++k) {
      const Vector6cd per_elevation = h.excitation->at(grid.omega[k], heading_in_table(h.table.heading_deg, prepared->heading_deg)) *
                                      std::polar(1.0, grid.wavenumber[k] * distance);
      prepared->wave_force[k] = per_elevation * prepared->eta[k];
      const Vector6cd h_k = experiments::band_weight(k, band) * (grid.inverse[k] * per_elevation);
      response_power += h_k.cwiseAbs2();
      for (int j = 0; j < 6; ++j) transfer[static_cast<std::size_t>(j)][k] = h_k[j];
    }
    const Eigen::Index end_skip = std::min<Eigen::Index>(acausal_span(transfer, length, modes_), prepared->samples / 6);
    prepared->gauge_noise_response =
        response_power * (2.0 / static_cast<double>(length)) * (band.noise_density / static_cast<double>(prepared->samples));
    std::optional<Eigen::MatrixXd> force;
    if (hulls) force = suction_force_series(*hulls, experiment, run.record, prepared->suction_why_not);
    else prepared->suction_why_not = hulls_why_not;
    if (force) {
      prepared->suction.assign(grid.omega.size(), Vector6cd::Zero());
      for (int mode : {0, 1, 5}) {
        const ComplexVector bins = real_fft(force->col(mode), length);
        for (std::size_t k = 1; k < grid.omega.size(); ++k) prepared->suction[k][mode] = bins[k];
      }
    }
    runs_.push_back(prepared);
    editable.push_back(prepared);
    skip_.push_back(std::min<Eigen::Index>(static_cast<Eigen::Index>(std::ceil(options.misfit.skip_start / gauge.step - 1e-9)),
                                           prepared->samples - 4));
    skip_end_.push_back(std::min<Eigen::Index>(end_skip, prepared->samples - skip_.back() - 4));
    if (force) {
      const Eigen::VectorXd sway = force->col(1);
      const double total = sway.squaredNorm();
      scored_suction = std::max(scored_suction, total > 0.0 ? sway.segment(skip_.back(), prepared->samples - skip_.back() - skip_end_.back()).squaredNorm() / total : 0.0);
    }
  }
  // A pass whose sway pulse falls where the misfit does not look (the start-up skipped, the
  // acausal end) cannot be judged: the suction is not applicable, and the report says why.
  if (!editable.empty() && !editable.front()->suction.empty() && scored_suction < kLeastScoredSuction) {
    std::ostringstream why;
    why << std::setprecision(3) << "the passing ship's suction pulse (abeam at t = " << experiment.passing_ship->abeam_time.value_or(0.0)
        << " s) lies outside the part of the records the misfit scores (from t = " << options.misfit.skip_start
        << " s, after the stated model's start from rest): " << 100.0 * scored_suction << " % of its sway force there at most";
    for (const std::shared_ptr<PreparedRun>& run : editable) run->suction.clear(), run->suction_why_not = why.str();
  }
  std::vector<Eigen::MatrixXd> measured;
  for (const Run& run : experiment.runs) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(run.record.samples), 6);
    for (Mode mode : modes_) m.col(index(mode)) = run.record.motion(mode);
    measured.push_back(std::move(m));
  }
  for (std::size_t r = 0; r < measured.size(); ++r) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(measured[r].rows(), 6);
    const Eigen::Index n = m.rows() - skip_[r] - skip_end_[r];
    for (Mode mode : modes_) m.col(index(mode)).segment(skip_[r], n) = detrended(measured[r].col(index(mode)), static_cast<int>(r));
    std::vector<double> floor;
    for (Mode mode : modes_) {
      const Eigen::VectorXd used = m.col(index(mode)).segment(skip_[r], n);
      const double variance = used.squaredNorm() / static_cast<double>(n);
      const double motion_noise =
          experiments::noise_density(real_fft(used, padded_length(n)), static_cast<double>(padded_length(n)) / static_cast<double>(n)) /
          static_cast<double>(n);
      const double total = motion_noise + runs_[r]->gauge_noise_response[index(mode)];
      floor.push_back(variance > 0.0 ? std::sqrt(total / variance) : 0.0);
    }
    noise_floor_.push_back(std::move(floor));
    measured_.push_back(std::move(m));
  }
}

Eigen::VectorXd ForwardModel::detrended(const Eigen::VectorXd& x, int run) const {
  const auto r = static_cast<std::size_t>(run);
  const Eigen::VectorXd used = x.segment(skip_[r], x.size() - skip_[r] - skip_end_[r]);
  if (options_.misfit.detrend) return remove_linear_trend(used);
  return used.array() - used.mean();
}

double ForwardModel::samples_used(int run) const {
  const auto r = static_cast<std::size_t>(run);
  return static_cast<double>(runs_[r]->samples - skip_[r] - skip_end_[r]);
}

Eigen::Index ForwardModel::first_used(int run) const { return skip_[static_cast<std::size_t>(run)]; }

Eigen::Index ForwardModel::residual_count(int run) const {
  return static_cast<Eigen::Index>(modes_.size()) * static_cast<Eigen::Index>(samples_used(run));
}

const Eigen::MatrixXd& ForwardModel::measured(int run) const { return measured_[static_cast<std::size_t>(run)]; }

ForwardModel ForwardModel::with_measured(const std::vector<Eigen::MatrixXd>& measured) const {
  HYDROBEM_VERIFY(measured.size() == runs_.size(), measured.size() << " measured records for " << runs_.size() << " runs");
  ForwardModel copy = *this;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    HYDROBEM_VERIFY(measured[r].rows() == runs_[r]->samples && measured[r].cols() == 6, "measured record " << r << " has the wrong shape");
    for (Mode mode : modes_)
      copy.measured_[r].col(index(mode)).segment(skip_[r], static_cast<Eigen::Index>(samples_used(static_cast<int>(r)))) =
          detrended(measured[r].col(index(mode)), static_cast<int>(r));
  }
  return copy;
}

bool ForwardModel::applicable(Cause cause, std::string& why_not) const {
  auto has = [&](Mode m) { return std::find(modes_.begin(), modes_.end(), m) != modes_.end(); };
  switch (cause) {
    case Cause::FrequencyDependentHeading:
      if (!passing_) {
        why_not = "the experiment has no [passing_ship]";
        return false;
      }
      return true;
    case Cause::PassingShipSuction:
      if (runs_.front()->suction.empty()) {
        why_not = runs_.front()->suction_why_not;
        return false;
      }
      return true;
    case Cause::HorizontalRestoring:
      if (!has(Mode::Surge) && !has(Mode::Sway) && !has(Mode::Yaw)) {
        why_not = "no surge, sway or yaw records";
        return false;
      }
      return true;
    case Cause::ViscousRollDamping:
      if (!has(Mode::Roll)) {
        why_not = "no roll records";
        return false;
      }
      return true;
    case Cause::ViscousPitchDamping:
      if (!has(Mode::Pitch)) {
        why_not = "no pitch records";
        return false;
      }
      return true;
    case Cause::SensorMisalignment:
      if (!has(Mode::Roll) && !has(Mode::Pitch) && !has(Mode::Surge) && !has(Mode::Sway)) {
        why_not = "no roll, pitch, surge or sway records (the channels a misaligned sensor mixes)";
        return false;
      }
      return true;
    default: return true;
  }
}

// The response xi = Z^{-1} F per bin, with the quadratic damping linearised as
// replay_frequency_domain does. Z = Z0 + D with D nonzero only in the rows and columns of the
// changed modes S (most causes touch one or two), so xi comes from the stored Z0^{-1} = G by the
// Woodbury identity (Golub & Van Loan 2013, Matrix Computations 4th ed., sec. 2.1.4) on |S| x |S|:
//   x0 = G F,  (I + D_SS G_SS) y = D_SS x0_S,  xi = x0 - G_{:S} y,
// y the force the change adds (y = D_SS xi_S). What B_eq does not change is gathered once; each
// linearisation step then costs one |S| x |S| solve per bin and updates xi_S only (the quadratic
// damping's modes are in S). When every mode changes, Z is factorised whole.
struct ForwardModel::ModelChange {
  Matrix6d mass, stiffness;  // dM, dC
  Vector6d linear;           // dB_1
  Vector6d quadratic;        // B_2 of the modified model
  bool linearise = false;
};

std::vector<Vector6cd> ForwardModel::responses(const Grid& grid, Eigen::Index samples, const std::vector<Vector6cd>& force,
                                               const ModelChange& change, std::vector<std::string>* warnings) const {
  const std::size_t count = force.size();
  const Complex i(0.0, 1.0);
  std::vector<Vector6cd> response(count, Vector6cd::Zero());
  const std::vector<int> s = changed_modes(change.mass, change.stiffness, change.linear, change.quadratic, change.linearise);
  const auto m = static_cast<Eigen::Index>(s.size());
  if (m == 0) {
    for (std::size_t k = 1; k < count; ++k)
      if (!force[k].isZero(0.0)) response[k] = grid.inverse[k] * force[k];
    return response;
  }
  auto fixed_change = [&](double w, int a, int b) {
    Complex d = -w * w * change.mass(a, b) + change.stiffness(a, b);
    if (a == b) d += i * w * change.linear[a];
    return d;
  };
  // Per bin, what does not change while B_eq iterates: x0 = G F, G_SS, I + D_SS G_SS and
  // D_SS x0_S with D without B_eq (B_eq adds i w B_eq,a to D_aa, so i w B_eq,a G_a. to row a of
  // the system and i w B_eq,a x0_a to its right-hand side).
  const bool reduce = m < 6;
  std::vector<Vector6cd> x0(reduce ? count : 0);
  std::vector<SmallMatrix> g(reduce ? count : 0), system_base(reduce ? count : 0);
  std::vector<SmallVector> rhs_base(reduce ? count : 0), added(reduce ? count : 0);  // added: y
  if (reduce)
    for (std::size_t k = 1; k < count; ++k) {
      if (force[k].isZero(0.0)) continue;
      const double w = grid.omega[k];
      x0[k] = grid.inverse[k] * force[k];
      SmallMatrix d(m, m);
      g[k].resize(m, m);
      rhs_base[k].resize(m);
      for (Eigen::Index a = 0; a < m; ++a)
        for (Eigen::Index b = 0; b < m; ++b) g[k](a, b) = grid.inverse[k](s[a], s[b]), d(a, b) = fixed_change(w, s[a], s[b]);
      system_base[k] = d * g[k];
      system_base[k].diagonal().array() += 1.0;
      for (Eigen::Index a = 0; a < m; ++a) {
        rhs_base[k][a] = 0.0;
        for (Eigen::Index b = 0; b < m; ++b) rhs_base[k][a] += d(a, b) * x0[k][s[b]];
      }
    }

  Vector6d equivalent = Vector6d::Zero();
  experiments::EquivalentDampingIteration iteration_step(options_.relaxation);
  const int iterations = change.linearise ? options_.replay.max_iterations : 1;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Vector6d velocity_square_sum = Vector6d::Zero();
    for (std::size_t k = 1; k < count; ++k) {
      if (force[k].isZero(0.0)) continue;
      const double w = grid.omega[k];
      // Parseval over the padded record, as replay.cpp sums it.
      const double weight = 2.0 * w * w / static_cast<double>(grid.length);
      if (reduce) {
        SmallMatrix system = system_base[k];
        SmallVector rhs = rhs_base[k];
        for (Eigen::Index a = 0; a < m; ++a) {
          const Complex d = i * w * equivalent[s[a]];
          system.row(a) += d * g[k].row(a);
          rhs[a] += d * x0[k][s[a]];
        }
        added[k] = solve_small(system, rhs);
        const SmallVector correction = g[k] * added[k];  // xi_S = x0_S - G_SS y
        for (Eigen::Index a = 0; a < m; ++a) velocity_square_sum[s[a]] += weight * std::norm(x0[k][s[a]] - correction[a]);
      } else {
        Matrix6cd z = grid.impedance[k];
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b) z(a, b) += fixed_change(w, a, b);
        z.diagonal() += i * w * equivalent.cast<Complex>();
        response[k] = z.partialPivLu().solve(force[k]);
        velocity_square_sum += weight * response[k].cwiseAbs2();
      }
    }
    if (!change.linearise) break;
    const Vector6d sigma = (velocity_square_sum / static_cast<double>(samples)).cwiseSqrt();
    const Vector6d next = std::sqrt(8.0 / kPi) * sigma.cwiseProduct(change.quadratic);
    const double step = (next - equivalent).cwiseAbs().maxCoeff() / std::max(next.cwiseAbs().maxCoeff(), 1e-300);
    equivalent = iteration_step.next(equivalent, next);
    if (step < options_.replay.tolerance) break;
    if (iteration + 1 == iterations && warnings)
      warnings->push_back("the equivalent linearisation of the quadratic damping did not converge in " +
                          std::to_string(iterations) + " iterations");
  }
  if (reduce)
    for (std::size_t k = 1; k < count; ++k) {
      if (force[k].isZero(0.0)) continue;
      response[k] = x0[k];
      for (Eigen::Index a = 0; a < m; ++a) response[k] -= grid.inverse[k].col(s[a]) * added[k][a];
    }
  return response;
}

Eigen::MatrixXd ForwardModel::motions(int run_index, const std::vector<Effect>& effects, std::vector<std::string>* warnings) const {
  const PreparedRun& run = *runs_[static_cast<std::size_t>(run_index)];
  const Grid& grid = *run.grid;
  const HydrodynamicModel& h = *ship_.hydrodynamics;
  const EffectSummary s = summarise(effects);
  const std::size_t count = grid.omega.size();

  // The model's changes as matrices: Z = Z0 - w^2 dM + i w dB_1 + dC (ship_model.hpp's Z).
  const ShipModel modified = s.changes_model ? apply_to_model(ship_, effects) : ship_;
  const Matrix6d d_mass = modified.mass_matrix() - ship_.mass_matrix();
  const Matrix6d d_stiffness = (modified.restoring() + modified.springs) - (ship_.restoring() + ship_.springs);
  const Vector6d d_linear = modified.damping.linear - ship_.damping.linear;
  const Vector6d quadratic = modified.damping.quadratic;
  const bool linearise = options_.replay.linearise_quadratic && quadratic.cwiseAbs().maxCoeff() > 0.0;

  // The forcing per bin.
  const int side = passing_ ? track_of(*passing_).side_of(0.0, 0.0) : 1;
  std::vector<Vector6cd> force(count, Vector6cd::Zero());
  for (std::size_t k = 1; k < count; ++k) {
    const double w = grid.omega[k];
    Complex factor = std::polar(1.0 / s.gauge_gain, -w * s.time_offset);
    Vector6cd f;
    if (!s.changes_waves) {
      f = run.wave_force[k] * factor;
    } else {
      const double heading = heading_in_table(
          h.table.heading_deg, s.kelvin_speed ? kelvin_heading_deg(w, *s.kelvin_speed, g_, depth_, passing_->direction_deg, side)
                                              : run.heading_deg + s.heading_offset_deg);
      const double beta = heading * kDeg;
      factor *= std::polar(1.0, grid.wavenumber[k] * (run.gauge_x * std::cos(beta) + run.gauge_y * std::sin(beta)));
      f = h.excitation->at(w, heading) * (factor * run.eta[k]);
    }
    if (s.suction_gain != 0.0 && !run.suction.empty()) f += s.suction_gain * run.suction[k];
    force[k] = f;
  }

  const std::vector<Vector6cd> response =
      responses(grid, run.samples, force, ModelChange{d_mass, d_stiffness, d_linear, quadratic, linearise}, warnings);

  Eigen::MatrixXd out(run.samples, 6);
  ComplexVector spectrum(static_cast<std::size_t>(grid.length / 2 + 1), 0.0);
  for (int mode = 0; mode < 6; ++mode) {
    for (std::size_t k = 1; k < count; ++k) spectrum[k] = response[k][mode];
    out.col(mode) = inverse_real_fft(spectrum, grid.length).head(run.samples);
  }
  apply_to_sensors(out, effects);
  return out;
}

ReplayResult ForwardModel::predict(int run, const std::vector<Effect>& effects) const {
  ReplayResult result;
  result.step = runs_[static_cast<std::size_t>(run)]->grid->step;
  result.motions = motions(run, effects, &result.warnings);
  return result;
}

void ForwardModel::residuals(int run, const std::vector<Effect>& effects, Eigen::VectorXd& out, Eigen::Index offset) const {
  const Eigen::MatrixXd simulated = motions(run, effects, nullptr);
  const Eigen::Index skip = skip_[static_cast<std::size_t>(run)], n = static_cast<Eigen::Index>(samples_used(run));
  const Eigen::MatrixXd& m = measured_[static_cast<std::size_t>(run)];
  for (Mode mode : modes_) {
    const int c = index(mode);
    const double rms = std::sqrt(m.col(c).segment(skip, n).squaredNorm() / static_cast<double>(n));
    const double scale = rms > 0.0 ? 1.0 / (rms * std::sqrt(static_cast<double>(n))) : 0.0;
    out.segment(offset, n) = (detrended(simulated.col(c), run) - m.col(c).segment(skip, n)) * scale;
    offset += n;
  }
}

std::vector<double> ForwardModel::mode_errors(int run, const std::vector<Effect>& effects) const {
  Eigen::VectorXd r(residual_count(run));
  residuals(run, effects, r, 0);
  const Eigen::Index n = static_cast<Eigen::Index>(samples_used(run));
  std::vector<double> errors;
  for (std::size_t j = 0; j < modes_.size(); ++j) errors.push_back(r.segment(static_cast<Eigen::Index>(j) * n, n).norm());
  return errors;
}

double ForwardModel::peak_period() const {
  double sum = 0.0;
  for (const auto& run : runs_) {
    std::size_t peak = 1;
    for (std::size_t k = 1; k < run->eta.size(); ++k)
      if (std::norm(run->eta[k]) > std::norm(run->eta[peak])) peak = k;
    sum += 2.0 * kPi / run->grid->omega[std::min(peak, run->grid->omega.size() - 1)];
  }
  return sum / static_cast<double>(runs_.size());
}

}  // namespace hydrobem::diagnosis
