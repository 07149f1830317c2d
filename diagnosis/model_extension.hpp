#pragma once
// The frequency-domain forward model of every cause (diagnosis/cause.hpp): what the stated ship
// model, extended by a set of Effects, predicts for each repeat of an experiment, and how far that
// is from the measured motions. The diagnosis (diagnosis/diagnosis.hpp) fits Effects with it.
//
// Per run, prepared once: the gauge record's DFT zero-padded as replay_frequency_domain does
// (experiments/replay.hpp), the bins up to the table's last frequency, the gauge position, the
// nominal heading, the wave force at that heading, the passing ship's suction force (when the
// experiment states what it needs) and the measured motions, detrended as experiments/misfit.hpp
// does. Runs on the same grid share the impedance Z0(w) of the stated model and its inverse.
//
// A prediction, per bin w (e^{iwt}, DESIGN.md), with the effects' parameters:
//   beta(w)  = nominal heading + heading_offset_deg, or for frequency_dependent_heading the Kelvin
//              direction gamma + s theta(w), cos theta = c(w)/U (cause.hpp; c >= U: theta = 0)
//   eta_0(w) = eta_g(w) / gauge_gain e^{+i k (x_g cos beta + y_g sin beta)} e^{-i w tau}
//              (the gauge-to-origin shift of replay.hpp; time offset tau, cause.hpp)
//   F(w)     = X(w, beta) eta_0(w) + suction_gain F_s(w)
//   Z(w)     = Z0(w) - w^2 dM + i w (dB_1 + B_eq) + dC   (dM, dB_1, dC: apply_to_model's changes;
//              B_eq = sqrt(8/pi) sigma_v B_2 the stochastic linearisation of the quadratic damping,
//              per run, iterated exactly as replay_frequency_domain iterates it)
//   xi(w)    = Z(w)^{-1} F(w), transformed back, cut to the record, then apply_to_sensors.
// The gauge's bins enter only within its wave band (experiments/wave_band.hpp, faded in over the
// octave below it), as replay_frequency_domain takes them.
// With no effects the prediction equals replay_frequency_domain's to rounding.
//
// Residuals: per run and measured mode, (s - m) / (rms(m) sqrt(n)) over the samples after
// misfit.skip_start and before the record's end that the prediction cannot reach (first_used),
// s and m detrended (each its own least-squares line when misfit.detrend), so
// that their sum of squares over one run and mode is that mode's NRMSE^2: every mode weighs the
// same, whatever its unit or size.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "experiments/ship_model.hpp"
#include "experiments/spectral.hpp"
#include "wake/hull_form.hpp"

namespace hydrobem::diagnosis {

struct ForwardModelOptions {
  std::optional<std::string> gauge;   // default: the first gauge of each record with a position
  std::optional<double> heading_deg;  // default: each run's heading_deg
  FrequencyDomainReplayOptions replay;
  MisfitOptions misfit;
  // The bins that force the model: replay.wave_band_factor's wave band of each gauge record
  // (experiments/replay.hpp), up to the table's last frequency; outside it the gauge carries only
  // noise, and noise must drive nothing.
  // The linearisation's relaxed step: B_eq <- B_eq^(1-r) B_next^r per mode until the secant
  // takes over (experiments/equivalent_linearisation.hpp). 1 is replay_frequency_domain's; near
  // resonance sigma_v ~ 1 / B_eq makes it oscillate, and r = 0.5 (the geometric mean) lands there
  // in one step.
  double relaxation = 1.0;
  void validate() const;
};

// The two hulls of the suction model (wake/suction_force.hpp) for an experiment: the ship at rest
// from experiment.ship.length/beam/draft with the block coefficient of its mass (clamped to the
// hull family's [0.25, 0.99]; stated in [ship] or taken from its run file's mesh, ShipDescription::
// dimensions_source), or, when the experiment has no main dimensions, estimated from
// the stated mass and the tables' C33 and C55 (diagnosis/hull_estimate.hpp; `estimated` then says
// so, with the numbers); the passing one from [passing_ship] with Cb = 4/9, the Wigley form (the
// spec states no displacement for it; the fitted suction_gain absorbs the difference). Empty, with
// the reason in `why_not`, when the experiment lacks the passing ship or its abeam time, or the
// tables give no waterplane to estimate from.
struct SuctionHulls {
  wake::HullForm passing, at_rest;
  // Where the moored hull's dimensions came from, with the numbers, for the report: empty when
  // the experiment's [ship] stated them, else the run file's mesh or the hydrostatic estimate.
  std::string estimated;
};
std::optional<SuctionHulls> suction_hulls(const Experiment& experiment, const ShipModel& ship, std::string& why_not);

// The suction force (N, N m) on the record's grid t = start + k step (samples x 6, surge, sway and
// yaw filled) of the experiment's passing ship with gain 1; empty with `why_not` when not possible.
std::optional<Eigen::MatrixXd> suction_force_series(const SuctionHulls& hulls, const Experiment& experiment, const Record& record,
                                                    std::string& why_not);

// The Kelvin direction beta(w) (deg) of cause.hpp's frequency_dependent_heading.
double kelvin_heading_deg(double omega, double speed, double g, double depth, double direction_deg, int side);

class ForwardModel {
 public:
  // Prepares every run of `experiment` (throws InputError when a run has no gauge or heading).
  ForwardModel(const ShipModel& ship, const Experiment& experiment, const ForwardModelOptions& options = {});

  int runs() const { return static_cast<int>(runs_.size()); }
  const std::vector<Mode>& modes() const { return modes_; }  // the measured modes (every run has them)
  const ShipModel& ship() const { return ship_; }
  double samples_used(int run) const;                        // samples after skip_start, before the record's end
  Eigen::Index first_used(int run) const;                    // the first of them
  // (The record's end: the samples whose prediction needs waves after the record, measured from
  // the stated model's acausal response span, at most a sixth of the record.)

  // Whether the experiment has what the cause needs; when not, `why_not` says what is missing.
  bool applicable(Cause cause, std::string& why_not) const;

  // The motions the model extended by `effects` predicts for `run` as its sensors read them
  // (samples x 6, m and rad), and the warnings of the linearisation.
  ReplayResult predict(int run, const std::vector<Effect>& effects) const;

  // The residuals above of `run`, appended at `offset` of `out` (modes() x samples_used(run) of them).
  void residuals(int run, const std::vector<Effect>& effects, Eigen::VectorXd& out, Eigen::Index offset) const;
  Eigen::Index residual_count(int run) const;

  // NRMSE per measured mode of `run` (detrended as above).
  std::vector<double> mode_errors(int run, const std::vector<Effect>& effects) const;

  // The NRMSE per measured mode that the stated model would have on `run` if it were exactly
  // right, from the noise alone: sqrt((s_m^2 + s_g^2 (2 / L) sum_band |H_j(w_k)|^2) / var(m_j)),
  // s_m^2 and s_g^2 the white-noise variances of the motion record and of the gauge
  // (experiments/wave_band.hpp's noise density over the sample count), H_j the stated model's
  // response to the gauge's elevation (RAO times the gauge-to-origin shift), L the padded length
  // (Parseval over the band's bins, both signs of frequency). A mode's floor: how far noise alone
  // keeps its error from zero.
  const std::vector<double>& noise_floor(int run) const { return noise_floor_[static_cast<std::size_t>(run)]; }

  // The same model compared with other measured motions (samples x 6 per run, as the records'
  // grids): the diagnosis's null experiment replaces the measurement by a surrogate.
  ForwardModel with_measured(const std::vector<Eigen::MatrixXd>& measured) const;
  const Eigen::MatrixXd& measured(int run) const;  // detrended measured motions, samples x 6

  // Peak period of the gauge spectrum (s), averaged over the runs: a time scale for the fits.
  double peak_period() const;
  // What the model assumed that the experiment did not state (e.g. the moored hull's estimated
  // dimensions), for the report.
  const std::vector<std::string>& notes() const { return notes_; }
  // The stated speed of the experiment's passing ship (m/s), 0 when there is none.
  double passing_speed() const { return passing_ ? passing_->speed : 0.0; }

 private:
  struct Grid;
  struct PreparedRun;
  struct ModelChange;
  std::vector<Vector6cd> responses(const Grid& grid, Eigen::Index samples, const std::vector<Vector6cd>& force,
                                   const ModelChange& change, std::vector<std::string>* warnings) const;
  Eigen::MatrixXd motions(int run, const std::vector<Effect>& effects, std::vector<std::string>* warnings) const;
  Eigen::VectorXd detrended(const Eigen::VectorXd& x, int run) const;  // the used samples of `run`

  ShipModel ship_;
  ForwardModelOptions options_;
  std::optional<PassingShip> passing_;
  double g_ = 9.81, depth_ = 0.0;
  std::vector<Mode> modes_;
  std::vector<std::shared_ptr<const PreparedRun>> runs_;
  std::vector<Eigen::MatrixXd> measured_;  // detrended (whole record), samples x 6
  std::vector<Eigen::Index> skip_, skip_end_;
  std::vector<std::vector<double>> noise_floor_;  // per run, per measured mode
  std::vector<std::string> notes_;
};

}  // namespace hydrobem::diagnosis
