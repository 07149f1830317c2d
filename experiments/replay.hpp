#pragma once
// Replay: the ship's motions simulated from a gauge record, to set beside the measured ones.
//
// The gauge at (x_g, y_g) (ship coordinates) measures a long-crested wave travelling at heading
// beta (DESIGN.md: propagation direction, CCW from +x). A component of frequency w seen at the
// gauge with complex amplitude eta_g is, at the origin, eta_0 = eta_g e^{+i k (x_g cos beta +
// y_g sin beta)} with k from the dispersion relation of the table's depth
// (core/dispersion.hpp; timedomain/wave_excitation.hpp uses the same shift).
//
// Two replays of one model:
// - time domain: the Cummins stepper (timedomain/cummins_stepper.hpp) driven by the excitation
//   of timedomain::record_excitation, the record first interpolated (band-limited,
//   experiments/spectral.hpp) to half the stepper's step so the force is not interpolated
//   linearly; it includes the quadratic damping and starts from rest at the record's first sample.
// - frequency domain: xi(w) = Z(w)^{-1} X(w, beta) eta_0(w) on the bins of the zero-padded DFT of
//   the record, transformed back (ship_model.hpp for Z), with A(w) and B(w) from the tables by
//   default (RadiationModel::Table: the frequency-domain model itself; the stepper's fitted
//   state-space model misses the table's B(w) by a few per cent, which a diagnosis would read as a
//   cause; RadiationModel::StateSpace gives the exact linear counterpart of the stepper instead).
//   Exact for a linear model; the quadratic
//   damping enters, when `linearise_quadratic`, as the stochastic equivalent linear damping
//   B_eq = sqrt(8/pi) sigma_v B_2 (Borgman 1969; e.g. Journee & Massie 2001, sec. 6.3.2), with
//   sigma_v the replayed velocity's standard deviation, iterated to a fixed point
//   (experiments/equivalent_linearisation.hpp).
// The DC bin and bins above the table's last frequency are set to zero; the record's mean is
// removed (a gauge's offset is not a wave). The frequency-domain replay is forced only within the
// gauge's wave band (experiments/wave_band.hpp: where its spectrum stands `wave_band_factor`
// times above its noise floor): outside it the record holds noise and the leakage of a finite
// record, which a free ship's surge, sway and yaw (no restoring: 1/w^2) would turn into drift.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiments/ship_model.hpp"

namespace hydrobem::experiments {

struct GaugeRecord {
  Eigen::VectorXd elevation;  // m, at t = k step
  double step = 0.0;          // s
  double x = 0.0, y = 0.0;    // m, gauge position in ship coordinates
};

// The samples shifted from the gauge to the origin (frequency domain), same length.
Eigen::VectorXd elevation_at_origin(const GaugeRecord& gauge, double heading_deg, double g, double depth);

struct ReplayResult {
  double step = 0.0;              // s
  Eigen::MatrixXd motions;        // samples x 6 (m, rad), on the gauge record's grid
  std::vector<std::string> warnings;
};

struct TimeDomainReplayOptions {
  double max_time_step = 0.0;     // s; 0 = the record step divided until stable and accurate
  int steps_per_period = 40;      // at the table's last frequency, for the automatic step
  void validate() const;          // throws InputError naming the field, its value and the rule
};

ReplayResult replay_time_domain(const ShipModel& ship, const GaugeRecord& gauge, double heading_deg,
                                const TimeDomainReplayOptions& options = {});

struct FrequencyDomainReplayOptions {
  RadiationModel radiation = RadiationModel::Table;
  double wave_band_factor = 10.0;  // 0: every bin up to the table's last frequency
  bool linearise_quadratic = true;
  int max_iterations = 50;         // of the equivalent linearisation
  double tolerance = 1e-6;         // relative change of B_eq
  void validate() const;
};

ReplayResult replay_frequency_domain(const ShipModel& ship, const GaugeRecord& gauge, double heading_deg,
                                     const FrequencyDomainReplayOptions& options = {});

}  // namespace hydrobem::experiments
