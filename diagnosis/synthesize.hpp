#pragma once
// A synthetic experiment: an experiment folder (spec/measured-data.md) written from a model, a
// wave field, chosen hidden effects (diagnosis/cause.hpp) and sensor noise, so a user can ask
// "could our gauges even detect this effect?" and the tests can hide an effect and require
// `hydrobem diagnose` to find it.
//
// The truth is simulated independently of the diagnosis's frequency-domain replay: the motions
// come from the time-domain Cummins stepper (timedomain/cummins_stepper.hpp: quadratic damping
// exact, directional components each with its own heading, the suction force as an external
// force series), and the gauge record is the analytic elevation of the same wave components at
// the gauge's position. Per repeat: new random phases (and a new noise draw) from the seed.
// The hidden effects act where they belong: on the true ship (viscous damping, inertia, GM,
// springs: apply_to_model), on the waves (heading offset; frequency-dependent heading: every
// component turned to the Kelvin-wake direction of its frequency), on the forcing (the passing
// ship's suction force times its gain), on the time axis (the gauge record written time_offset_s
// early) and on the sensors (misalignment: apply_to_sensors; gauge gain). The folder states the
// NOMINAL model (the ship's mass properties and tables without the hidden effects, each run's
// nominal heading), as an experimenter would.
//
// Noise: white Gaussian, standard deviation a fraction of each channel's rms (gauge and each
// motion separately), seeded (std::mt19937_64), independent per channel and repeat.
//
// The waves, per kind. Spectrum: timedomain::spectrum_components with seed + repeat (random
// phases, jittered frequencies), its range 0.5 wp .. 4 wp clipped to the table's frequencies
// unless given (then it must lie inside them). WaveGroups: the stated equal components, random
// phases per repeat. PassingShip: the Kelvin wake (wake/kelvin_wake.hpp, Michell thin-ship) of the
// passing Wigley-family hull at the ship's origin over the record, with waves up to the table's
// last frequency, decomposed into plane waves each from its own heading (wake/passing_track.hpp
// directional_components: periodic in the record's length, so the stepper starts at the record's
// start); per repeat the speed and track offset get their seeded jitter. Every component must lie
// in the table's frequency and heading range (interpolated, never extrapolated): otherwise an
// InputError names the field and the range. Each gauge record is the analytic elevation of the
// same components at the gauge (k from core/dispersion.hpp at the depth).
// The suction (passing_ship_suction): wake/suction_force.hpp of the passing hull on the moored
// hull (ship_length/beam/draft, the block coefficient of ship.mass), about the ship's origin taken
// as its midship, for a track along x, summed into the stepper's force.
//
// What the folder cannot state: the nominal model's own viscous damping and springs (experiment.toml
// has no keys for them) act in the truth but a reader of the folder does not see them.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/ship_model.hpp"
#include "timedomain/wave_excitation.hpp"

namespace hydrobem::diagnosis {

enum class SyntheticWaveKind {
  Spectrum,     // long-crested random waves of a JONSWAP / Pierson-Moskowitz spectrum
  WaveGroups,   // a few close frequencies beating: groups like the seed's wake records
  PassingShip,  // the Kelvin wake of `passing_ship` (wake/kelvin_wake.hpp) at the ship
};
std::string to_string(SyntheticWaveKind kind);                       // "spectrum", "wave_groups", "passing_ship"
SyntheticWaveKind synthetic_wave_kind_from_string(const std::string& text);  // throws InputError

struct SyntheticWaves {
  SyntheticWaveKind kind = SyntheticWaveKind::Spectrum;
  timedomain::SpectrumOptions spectrum;  // Spectrum: Hs, Tp, gamma, heading (the nominal one), range, count
  // WaveGroups: `group_components` equal components spread over +-group_bandwidth/2 around
  // group_omega, amplitudes giving significant_height, at spectrum.heading_deg.
  double group_omega = 0.0;              // rad/s
  double group_bandwidth = 0.0;          // rad/s
  int group_components = 5;
  double significant_height = 0.0;       // m (WaveGroups)
  void validate() const;                 // InputError naming the field, its value and the rule
};

struct SyntheticNoise {
  double gauge_fraction = 0.0;   // gauge noise std / gauge rms
  double motion_fraction = 0.0;  // each motion's noise std / its rms
  void validate() const;
};

struct SynthesisSpec {
  std::string name = "synthetic";
  ShipModel ship;                              // the nominal (stated) model
  double depth = 0.0;                          // m, infinity = deep (must match the tables')
  std::vector<Gauge> gauges;                   // the first one is the record's reference gauge
  std::optional<PassingShip> passing_ship;     // needed by PassingShip waves and the wake causes
  SyntheticWaves waves;
  std::vector<Effect> hidden;                  // the hidden effects, applied to the truth
  SyntheticNoise noise;
  int repeats = 10;
  double duration = 600.0;                     // s per repeat
  double sample_rate = 4.0;                    // Hz of the written records
  double time_step = 0.0;                      // s of the stepper; 0 = automatic (stable, accurate)
  std::uint64_t seed = 1;
  bool decay_tests = false;                    // also write roll and pitch free-decay records of the truth
  // Seconds simulated before each record starts, the waves ramped in (cosine) over its first
  // half, so the record holds the ship's steady response; unset = automatic: 20 times the longest
  // undamped natural period of heave, roll and pitch, 2 pi sqrt((M + A_inf)_ii / C_ii). PassingShip
  // waves start at the record's start (the wake's own record is quiet there): none.
  std::optional<double> warm_up;
  // The moored ship's main dimensions (m), needed by passing_ship_suction (a Wigley-family hull
  // with the block coefficient of ship.mass, wake/hull_form.hpp) and written as [ship] length_m ...
  std::optional<double> ship_length, ship_beam, ship_draft;
  // The passing hull: the Wigley-family form of passing_ship's length, beam and draft with this
  // block coefficient (4/9: Wigley's hull).
  double passing_block_coefficient = 4.0 / 9.0;
  // PassingShip waves, per repeat (seeded): the passing ship's speed gets a Gaussian jitter of this
  // standard deviation (m/s) and its track's offset one of track_spread (m); the written
  // [passing_ship] keeps the nominal values.
  double speed_spread = 0.0;
  double track_spread = 0.0;
  void validate() const;
};

// Writes the experiment folder (experiment.toml, tables/<name>.1 .3 .hst of the nominal model's
// tables, runs/T01.csv ...) into `folder`, every file atomically; the folder's experiment.toml
// loads with load_experiment. Throws InputError for an invalid spec (naming the field). The
// stepper's warnings (e.g. a given time_step too coarse to be accurate) are appended to
// `warnings` when given.
void synthesize_experiment(const SynthesisSpec& spec, const std::filesystem::path& folder,
                           std::vector<std::string>* warnings = nullptr);

// The synthesis file of `hydrobem synthesize SPEC.toml` (every key checked, errors name file,
// line and key): [model] (experiment = folder whose ship and gauges to use, or tables + mass
// properties), [waves], [[effects]] (cause = "...", and its parameters by name), [noise],
// [output] (folder, repeats, duration_s, sample_rate_hz, seed, method).
struct SynthesisFile {
  SynthesisSpec spec;
  std::filesystem::path output_folder;  // absolute
  std::filesystem::path source;         // absolute: the synthesis file read
  // [output] method: "time_domain" (default: synthesize_experiment here) or "exact_frequency"
  // (diagnosis/exact_synthesis.hpp, which apps/ calls: this folder cannot use diagnosis/).
  std::string method = "time_domain";
};
SynthesisFile read_synthesis_file(const std::filesystem::path& file);

// Runs `action`; an InputError it throws that names no file (a spec's validate(), a wave outside
// the table found while synthesizing) is rethrown naming `file.source`, the line and the key the
// field came from ("waves.peak_period" -> waves.peak_period_s).
void located_in(const SynthesisFile& file, const std::function<void()>& action);

// synthesize_experiment(file.spec, file.output_folder) with errors located in the synthesis file.
void synthesize_experiment(const SynthesisFile& file, std::vector<std::string>* warnings = nullptr);

}  // namespace hydrobem::diagnosis
