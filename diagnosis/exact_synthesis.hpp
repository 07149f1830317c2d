#pragma once
// The exact synthesizer: a synthetic experiment folder (spec/measured-data.md) made by linear
// frequency-domain synthesis straight from WAMIT-format tables, sharing no code with the
// diagnosis's forward model (experiments/ship_model.hpp impedance and rao, model_extension,
// apply_to_model, apply_to_sensors, replay, timedomain/, wake/suction_force.hpp), so that it can
// test that model. The second synthesizer beside diagnosis/synthesize.hpp (the time-domain one).
//
// The sea: long-crested JONSWAP waves (Hs, Tp, gamma; DNV-RP-C205 (2010) eq. 3.5.5-3.5.6, with
// A_gamma = 1 - 0.287 ln gamma) as a sum of components a_k cos(w_k t + p_k) at the origin
// (DESIGN.md: e^{iwt}, eta = Re{a e^{i(wt - k(x cos b + y sin b))}}, heading b the propagation
// direction CCW from +x, phases relative to the elevation at the origin), a_k = sqrt(2 S(w_k) dw).
// Frequencies: `components` equal bins over [omega_min, omega_max] (default 0.5 w_p .. 4 w_p
// clipped to the table's frequencies), one component at a uniformly random point of each bin
// (not on any DFT bin); or, `periodic`, the multiples of 2 pi / duration in the range, so that
// every record is periodic in its length. Phases uniform in [0, 2 pi), new per repeat (seeded).
// Records: N = round(duration x rate) samples at t_k = k / rate, a steady state (no start-up).
//
// The truth per component: motion = RAO(w_k, b_k) a_k e^{i p_k} (diagnosis/exact_response.hpp:
// the tables interpolated in this code, a 6x6 complex solve per component); the gauge record is
// the analytic elevation of the same components at the gauge (k from core/dispersion.hpp at the
// table's depth). The stated ship's viscous damping and springs (ExactShip) act in the truth too.
//
// Hidden effects (diagnosis/cause.hpp names and parameters; two or more at once, each cause
// once), each applied here, in its own code, with the meaning cause.hpp states:
//   viscous_roll_damping, viscous_pitch_damping  b44/b55_linear added to B; b44/b55_quadratic by
//       stochastic linearisation per repeat: B_eq = sqrt(8/pi) sigma_v B_2 (Borgman 1969, "Ocean
//       wave simulation for engineering design", J. Waterways Harbors Div. ASCE 95(WW4); e.g.
//       Journee & Massie 2001, Offshore Hydromechanics, sec. 6.3.2), sigma_v^2 = sum_k |w_k
//       xi_k a_k|^2 / 2 the rate's variance of that repeat's components, iterated to a fixed point
//       (B_eq relative change < 1e-10; under-relaxed by 1/2)
//   heading_offset             every component's heading + heading_offset_deg
//   frequency_dependent_heading the Kelvin relation cos theta = c(w) / U (c = w / k(w) at the
//       depth; theta = 0 when c >= U), heading = gamma + s theta with gamma the stated passing
//       ship's direction_deg and s = +1 when the ship lies to port of its track, -1 to starboard;
//       the sea's nominal heading is then not used (heading_offset still adds)
//   passing_ship_suction       the slender-body suction (diagnosis/slender_suction.hpp) of the
//       stated passing ship (volume passing_block_coefficient L B T) on the ship (volume mass /
//       rho, length ExactShip::length) times suction_gain, surge, sway and yaw, about the origin as
//       the midship; its response by FFT (FFTW) on a grid 8 times the record's length, zero-padded
//       around the record (the pulse is over long before its ends), xi(w) = Z(w)^{-1} F(w), the
//       zero-frequency bin 0 (the pulse carries no net impulse); needs abeam_time_s
//   gauge_time_offset          each gauge records at t the true elevation at t + time_offset_s
//   inertia_error              the true roll / pitch moments of inertia about the COG are
//       roll/pitch_inertia_factor times the stated ones
//   gm_error                   C44 and C55 both gain m g gm_change_m
//   horizontal_restoring       springs c11_n_per_m, c22_n_per_m, c66_n_m_per_rad added to C
//   wave_gauge_gain            each gauge reads gauge_gain times the true elevation
//   sensor_misalignment        misalignment_deg: the sensor frame turned about z (cause.hpp:
//       roll_m = cos a roll + sin a pitch, pitch_m = -sin a roll + cos a pitch, and the same for
//       (surge, sway))
// and, beyond cause.hpp (its sensor_misalignment has only misalignment_deg), the general small
// misalignment matrix per sensor triad, SensorMixing below: measured = (I + F) R(a) true per triad
// (translations surge, sway, heave; rotations roll, pitch, yaw), F the off-diagonal fractions named
// "<channel>_from_<channel>" within one triad, e.g. roll_from_pitch = 0.15: the roll channel reads
// roll + 0.15 pitch, pitch unaffected. The twelve names: surge_from_sway, surge_from_heave,
// sway_from_surge, sway_from_heave, heave_from_surge, heave_from_sway, roll_from_pitch,
// roll_from_yaw, pitch_from_roll, pitch_from_yaw, yaw_from_roll, yaw_from_pitch. A test that
// hides a mixing names sensor_misalignment as the hidden cause (with or without misalignment_deg).
//
// Sensors last: white Gaussian noise of standard deviation `fraction` x the channel's rms (each
// gauge and each motion, after gain, offset and misalignment), std::mt19937_64 seeded from (seed,
// repeat, stream): independent per channel and repeat.
//
// The folder states the NOMINAL model as an experimenter would: [ship] tables (tables/<name>.1 .3
// .hst: the given tables, restoring as given), mass_kg, cog_m, gyration_radii_m, main dimensions
// when given; the gauges; the passing ship when given; each run's nominal heading (the sea's).
// The stated viscous damping and springs have no keys (a reader must be told them). Every file
// is written atomically (core/atomic_file.hpp).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/exact_response.hpp"
#include "diagnosis/cause.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/ship_model.hpp"
#include "diagnosis/synthesize.hpp"
#include "rao/hydro_database.hpp"

namespace hydrobem::diagnosis {

// The stated ship.
struct ExactShip {
  // Dimensional (rao/wamit_reader.hpp, which leaves the depth infinite: set it for finite-depth
  // tables); its restoring (.hst) is the one for `mass`'s COG.
  rao::HydroDatabase table;
  experiments::MassProperties mass;
  Vector6d linear_damping = Vector6d::Zero();    // stated viscous damping (kg/s, N m s/rad), true as well
  Vector6d quadratic_damping = Vector6d::Zero(); // (N s^2/m^2, N m s^2/rad^2)
  Matrix6d springs = Matrix6d::Zero();           // stated springs, true as well
  std::optional<double> length, beam, draft;     // m; the suction needs the length
};

struct ExactSea {
  double significant_height = 3.0;  // m
  double peak_period = 10.0;        // s
  double gamma = 3.3;               // JONSWAP peak enhancement (1: Pierson-Moskowitz)
  double heading_deg = 150.0;       // nominal (and, without heading effects, true) heading
  double omega_min = 0.0;           // rad/s; 0 = 0.5 w_p clipped to the table
  double omega_max = 0.0;           // rad/s; 0 = 4 w_p clipped to the table
  int components = 200;             // random components (ignored when periodic)
  bool periodic = false;            // components on the multiples of 2 pi / duration
};

struct ExactNoise {
  double gauge_fraction = 0.0;
  double motion_fraction = 0.0;
};

// The misalignment matrix's fractions by name (see the top); an unknown name is an InputError.
using SensorMixing = std::map<std::string, double>;
const std::vector<std::string>& sensor_mixing_names();

struct ExactSynthesisSpec {
  std::string name = "exact";
  ExactShip ship;
  std::vector<experiments::Gauge> gauges;              // at least one
  std::optional<experiments::PassingShip> passing_ship;
  double passing_block_coefficient = 4.0 / 9.0;        // of the passing hull's volume C_b L B T
  ExactSea sea;
  std::vector<Effect> hidden;
  SensorMixing mixing;
  ExactNoise noise;
  int repeats = 5;
  double duration = 600.0;    // s per repeat
  double sample_rate = 1.0;   // Hz
  std::uint64_t seed = 1;
  // InputError naming the field: bad values, an effect given twice, a wave or sensor effect whose
  // needs are missing (the passing ship, its abeam time, the ship's length), a Nyquist frequency
  // below the sea's highest component.
  void validate() const;
};

struct ExactComponent {
  double amplitude = 0.0;    // m
  double omega = 0.0;        // rad/s
  double heading_deg = 0.0;  // the true heading
  double phase = 0.0;        // rad, of the elevation at the origin: a cos(w t + phase)
};

// The true ship of a spec: the stated one with the model effects (damping, inertia, GM, springs).
RigidBody true_body(const ExactSynthesisSpec& spec);

// One repeat, in memory (what write_exact_experiment writes).
struct ExactRepeat {
  std::vector<ExactComponent> components;  // as the truth has them (heading effects applied)
  Eigen::MatrixXd true_motions;            // samples x 6 (m, rad), before the sensors
  Eigen::MatrixXd motions;                 // as measured (misalignment, noise)
  std::vector<Eigen::VectorXd> gauges;     // per spec.gauges, as recorded (gain, offset, noise)
  Vector6d equivalent_damping = Vector6d::Zero();  // B_eq of the quadratic damping, this repeat
  double step = 0.0;                       // s
};

ExactRepeat synthesize_exact_repeat(const ExactSynthesisSpec& spec, int repeat);

// Writes the folder (experiment.toml, tables/<name>.1 .3 .hst, runs/T01.csv ...), every file
// atomically; it loads with experiments::load_experiment.
void write_exact_experiment(const ExactSynthesisSpec& spec, const std::filesystem::path& folder);

// The exact synthesizer's spec of a synthesis file's (`hydrobem synthesize` with [output] method =
// "exact_frequency"): the same ship (its tables' restoring with the VCG correction
// -m g (z_g - vcg) on C44 and C55 where restoring_vcg is set, WAMIT manual v7.4 eq. 3.2), damping,
// springs, gauges, passing ship, JONSWAP / Pierson-Moskowitz (gamma 1) sea, effects, noise and
// output. InputError naming the field for what this synthesizer does not make: waves other than
// a spectrum, decay tests, a stepper's time step or warm-up, the passing ship's jitter.
ExactSynthesisSpec exact_spec_from(const SynthesisSpec& spec);

}  // namespace hydrobem::diagnosis
