// The synthetic experiment of diagnosis/synthesize.hpp: waves, truth, hidden effects, noise,
// and the folder of spec/measured-data.md.
//
// Time axes. The record's time t runs from 0 to duration at 1 / sample_rate. The stepper's time
// s = t + W starts W (the warm-up) before the record, at rest, the wave force ramped in over
// [0, W/2] (timedomain::components_excitation's cosine ramp); a component whose elevation at the
// origin is a cos(w t + phase) in record time is a cos(w s + phase - w W) in stepper time. The
// stepper runs at a step dividing the sample step (stable with its margin and at least 40 steps
// per period of the table's last frequency, as experiments/replay.cpp chooses it) and its force
// is sampled at half that step, so RK4's mid-points fall on samples.
//
// The passing ship's wake (PassingShip waves) is the Kelvin wake of its Wigley-family hull
// (wake/kelvin_wake.hpp) at the ship's origin over the record, decomposed into plane waves each
// from its own direction (wake/passing_track.hpp directional_components); those components drive
// the stepper and give the gauge records, as long-crested components would. The decomposition is
// periodic in the record's length, so the stepper starts at the record's start with no warm-up
// (the wake is quiet there when the ship passes mid-record). The suction force (passing hull on
// the moored hull, wake/suction_force.hpp) is computed on a coarse grid (its time scale is the
// passing time L / U) and interpolated linearly onto the force grid.
#include "diagnosis/synthesize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "core/atomic_file.hpp"
#include "core/text_format.hpp"
#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "rao/wamit_writer.hpp"
#include "timedomain/cummins_stepper.hpp"
#include "wake/hull_form.hpp"
#include "wake/kelvin_wake.hpp"
#include "wake/passing_track.hpp"
#include "wake/steady_waves.hpp"
#include "wake/suction_force.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr int kStepsPerPeriod = 40;          // at the table's last frequency (as replay's)
constexpr double kWarmUpPeriods = 20.0;      // automatic warm-up, in longest natural periods
constexpr double kDecayRollDeg = 5.0;        // initial angle of the roll decay test
constexpr double kDecayPitchDeg = 2.0;       // initial angle of the pitch decay test
constexpr double kDecayPeriods = 20.0;       // length of a decay record, in natural periods
constexpr double kSuctionSamplesPerPassage = 40.0;  // suction grid: L / U divided by this

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw InputError("", 0, field, message);
}

// `heading` (deg) moved by whole turns into the table's heading range [front, back], or an
// InputError naming `field` and the range: the table is interpolated, never extrapolated.
double heading_in_table(const rao::HydroDatabase& table, double heading, const std::string& field) {
  const auto [low, high] = std::minmax_element(table.heading_deg.begin(), table.heading_deg.end());
  constexpr double kSlack = 1e-9;
  for (double turn : {0.0, -360.0, 360.0, -720.0, 720.0}) {
    const double h = heading + turn;
    if (h >= *low - kSlack && h <= *high + kSlack) return std::clamp(h, *low, *high);
  }
  throw InputError("", 0, field,
                   "a wave heading of " + number_text(heading) + " deg lies outside the table's heading range [" + number_text(*low) +
                       ", " + number_text(*high) + "] deg (the table is interpolated, never extrapolated)");
}

void require_in_frequency_range(const timedomain::ExcitationTable& table, double omega, const std::string& field) {
  constexpr double kSlack = 1e-9;
  require(omega >= table.omega_min() * (1.0 - kSlack) && omega <= table.omega_max() * (1.0 + kSlack), field,
          "a wave component at " + number_text(omega) + " rad/s lies outside the table's frequency range [" +
              number_text(table.omega_min()) + ", " + number_text(table.omega_max()) + "] rad/s");
}

const timedomain::ExcitationTable& excitation_of(const SynthesisSpec& spec) { return *spec.ship.hydrodynamics->excitation; }

wake::PassingTrack track_of(const PassingShip& ship) {
  wake::PassingTrack track;
  track.speed = ship.speed;
  track.direction_deg = ship.direction_deg;
  track.track_y = ship.track_y;
  track.abeam_time = ship.abeam_time.value_or(0.0);
  return track;
}

// The per-repeat random draws that are not phases: noise and the passing ship's jitter.
std::mt19937_64 repeat_generator(const SynthesisSpec& spec, int repeat, std::uint64_t stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(spec.seed), static_cast<std::uint32_t>(spec.seed >> 32),
                         static_cast<std::uint32_t>(repeat), static_cast<std::uint32_t>(stream)};
  return std::mt19937_64(sequence);
}
constexpr std::uint64_t kNoiseStream = 1, kPassingStream = 2;

// ---- The waves -------------------------------------------------------------------------------

// Spectrum options with the frequency range filled in: the given one (which must lie in the
// table's), or 0.5 wp .. 4 wp clipped to the table's.
timedomain::SpectrumOptions spectrum_options(const SynthesisSpec& spec, int repeat) {
  const timedomain::ExcitationTable& table = excitation_of(spec);
  timedomain::SpectrumOptions o = spec.waves.spectrum;
  o.seed = spec.seed + static_cast<std::uint64_t>(repeat);
  const double wp = 2.0 * kPi / o.peak_period;
  if (o.omega_min > 0.0) require_in_frequency_range(table, o.omega_min, "waves.omega_min");
  else o.omega_min = std::max(0.5 * wp, table.omega_min());
  if (o.omega_max > 0.0) require_in_frequency_range(table, o.omega_max, "waves.omega_max");
  else o.omega_max = std::min(4.0 * wp, table.omega_max());
  require(o.omega_max > o.omega_min, "waves.peak_period",
          "the spectrum's range 0.5 wp .. 4 wp (wp = " + number_text(wp) + " rad/s) does not overlap the table's frequencies [" +
              number_text(table.omega_min()) + ", " + number_text(table.omega_max()) + "] rad/s");
  return o;
}

// WaveGroups: equal components spread evenly over the band, random phases per repeat; with
// m0 = sum a^2 / 2 and Hs = 4 sqrt(m0) (DNV-RP-C205 (2010) sec. 3.5.5), a = Hs / sqrt(8 n).
std::vector<timedomain::WaveComponent> group_components(const SynthesisSpec& spec, int repeat) {
  const SyntheticWaves& w = spec.waves;
  const timedomain::ExcitationTable& table = excitation_of(spec);
  for (double omega : {w.group_omega - 0.5 * w.group_bandwidth, w.group_omega + 0.5 * w.group_bandwidth})
    require_in_frequency_range(table, omega, "waves.group_omega");
  std::mt19937_64 random(spec.seed + static_cast<std::uint64_t>(repeat));
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  std::vector<timedomain::WaveComponent> components;
  const int n = w.group_components;
  for (int j = 0; j < n; ++j) {
    const double omega = n == 1 ? w.group_omega : w.group_omega - 0.5 * w.group_bandwidth + w.group_bandwidth * j / (n - 1);
    components.push_back({w.significant_height / std::sqrt(8.0 * n), omega, w.spectrum.heading_deg, phase(random)});
  }
  return components;
}

// The passing ship of one repeat: the nominal one with its speed and track jittered.
PassingShip jittered_passing_ship(const SynthesisSpec& spec, int repeat) {
  PassingShip ship = *spec.passing_ship;
  std::mt19937_64 random = repeat_generator(spec, repeat, kPassingStream);
  std::normal_distribution<double> normal(0.0, 1.0);
  ship.speed += spec.speed_spread * normal(random);
  ship.track_y += spec.track_spread * normal(random);
  require(ship.speed > 0.0, "passing_ship.speed_spread",
          "repeat " + std::to_string(repeat + 1) + " drew a speed of " + number_text(ship.speed) + " m/s: make the spread smaller");
  return ship;
}

wake::HullForm passing_hull(const SynthesisSpec& spec) {
  const PassingShip& p = *spec.passing_ship;
  return wake::hull_from_block_coefficient(p.length, p.beam, p.draft, spec.passing_block_coefficient);
}

// The wake at the ship's origin over the record, as directional components (see the top).
std::vector<timedomain::WaveComponent> wake_components(const SynthesisSpec& spec, int repeat, Eigen::Index samples) {
  const PassingShip ship = jittered_passing_ship(spec, repeat);
  const wake::PassingTrack track = track_of(ship);
  wake::TimeGrid grid;
  grid.step = 1.0 / spec.sample_rate;
  grid.count = static_cast<int>(samples);
  wake::WakeOptions options;
  for (double t : {grid.time(0), grid.time(grid.count - 1)}) {
    const Eigen::Vector2d local = track.to_ship_frame(0.0, 0.0, t);
    options.max_x = std::max(options.max_x, std::abs(local.x()));
    options.max_y = std::max(options.max_y, std::abs(local.y()));
  }
  const double g = spec.ship.hydrodynamics->table.g;
  // Waves faster than the table's last frequency are left out (their direction would be too
  // steep to use, and the record would alias them): the pattern stops at that frequency's angle.
  const double omega_max = excitation_of(spec).omega_max();
  require(omega_max / core::wave_number(omega_max, spec.depth, g) < ship.speed, "passing_ship.speed_m_s",
          "at " + number_text(ship.speed) + " m/s every wave of the wake is faster than the table's last frequency " + number_text(omega_max) + " rad/s");
  options.max_angle_deg = std::min(options.max_angle_deg, wake::steady_wave_angle(omega_max, ship.speed, g, spec.depth) / kDegree);
  options.taper_deg = std::min(options.taper_deg, 0.5 * options.max_angle_deg);
  const wake::KelvinWake pattern(passing_hull(spec), ship.speed, g, spec.depth, options);
  const std::vector<double> record = wake::elevation_series(pattern, track, 0.0, 0.0, grid);
  const wake::DirectionalDecomposition split = wake::directional_components(record, grid, track, 0.0, 0.0, g, spec.depth);
  std::vector<timedomain::WaveComponent> components;
  for (const wake::DirectionalComponent& c : split.components)
    components.push_back({c.amplitude, c.omega, c.heading_deg, c.phase});
  return components;
}

// The components as the true sea has them (hidden wave effects applied, headings in the table's
// range, frequencies inside the table's), elevation phases at the origin in record time.
std::vector<timedomain::WaveComponent> true_components(const SynthesisSpec& spec, int repeat, Eigen::Index samples) {
  std::vector<timedomain::WaveComponent> components;
  switch (spec.waves.kind) {
    case SyntheticWaveKind::Spectrum: components = timedomain::spectrum_components(spectrum_options(spec, repeat)); break;
    case SyntheticWaveKind::WaveGroups: components = group_components(spec, repeat); break;
    case SyntheticWaveKind::PassingShip: components = wake_components(spec, repeat, samples); break;
  }
  const rao::HydroDatabase& table = spec.ship.hydrodynamics->table;
  const double offset = effect_parameter(spec.hidden, Cause::HeadingOffset, "heading_offset_deg");
  const Effect* kelvin = find_effect(spec.hidden, Cause::FrequencyDependentHeading);
  std::string field = spec.waves.kind == SyntheticWaveKind::PassingShip ? "passing_ship" : "waves.heading_deg";
  if (offset != 0.0) field = "heading_offset.heading_offset_deg";
  std::vector<timedomain::WaveComponent> kept;
  for (timedomain::WaveComponent c : components) {
    if (spec.waves.kind == SyntheticWaveKind::PassingShip && (c.omega < excitation_of(spec).omega_min() || c.omega > excitation_of(spec).omega_max()))
      continue;  // the wake's energy outside the table is left out (the table cannot say what it does)
    c.heading_deg += offset;
    if (kelvin) {
      // cause.hpp: cos theta = c(w) / U, beta = gamma + s theta, theta = 0 when c >= U.
      const double speed = kelvin->parameter("speed_m_s");
      const double celerity = c.omega / core::wave_number(c.omega, spec.depth, table.g);
      const double theta = celerity < speed ? std::acos(celerity / speed) : 0.0;
      const int side = track_of(*spec.passing_ship).side_of(0.0, 0.0);
      c.heading_deg = spec.passing_ship->direction_deg + side * theta / kDegree + offset;
      field = "frequency_dependent_heading.speed_m_s";
    }
    c.heading_deg = heading_in_table(table, c.heading_deg, field);
    kept.push_back(c);
  }
  require(!kept.empty(), "passing_ship", "no component of the passing ship's wake lies in the table's frequency range");
  return kept;
}

// The elevation at (x, y) on the record grid (record time, shifted by `time_shift`):
// eta = sum a cos(w (t + shift) + phase - k (x cos b + y sin b)) (DESIGN.md: e^{iwt}, waves
// travelling toward heading b), k from the dispersion relation at the depth.
Eigen::VectorXd gauge_elevation(const std::vector<timedomain::WaveComponent>& components, double g, double depth, double x,
                                double y, double step, Eigen::Index samples, double time_shift) {
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(samples);
  for (const timedomain::WaveComponent& c : components) {
    const double b = c.heading_deg * kDegree;
    const double phase = c.phase + c.omega * time_shift - core::wave_number(c.omega, depth, g) * (x * std::cos(b) + y * std::sin(b));
    for (Eigen::Index k = 0; k < samples; ++k) eta[k] += c.amplitude * std::cos(c.omega * step * static_cast<double>(k) + phase);
  }
  return eta;
}

// ---- The truth -------------------------------------------------------------------------------

double longest_natural_period(const ShipModel& ship) {
  const timedomain::BodyModel body = ship.body();
  double longest = 0.0;
  for (int i : {2, 3, 4}) {
    const double c = body.restoring(i, i) + ship.springs(i, i), m = body.mass(i, i) + body.added_mass_infinite(i, i);
    if (c > 0.0 && m > 0.0) longest = std::max(longest, 2.0 * kPi * std::sqrt(m / c));
  }
  return longest;
}

double natural_period(const ShipModel& ship, int mode) {
  const timedomain::BodyModel body = ship.body();
  const double c = body.restoring(mode, mode) + ship.springs(mode, mode), m = body.mass(mode, mode) + body.added_mass_infinite(mode, mode);
  require(c > 0.0 && m > 0.0, "output.decay_tests", "the ship has no restoring in mode " + std::to_string(mode + 1) + " to decay against");
  return 2.0 * kPi * std::sqrt(m / c);
}

// Stepper substeps per sample: stable with the stepper's margin and kStepsPerPeriod at the
// table's last frequency (experiments/replay.cpp's rule), or `time_step` when given and smaller.
int substeps_per_sample(const SynthesisSpec& spec, const ShipModel& truth) {
  timedomain::StepperOptions probe;
  probe.time_step = 1e-6;
  probe.duration = 1.0;
  const timedomain::StabilityCheck check = timedomain::check_step(truth.body(), truth.external(), probe);
  double target = std::min(0.8 * check.largest_stable_step, 2.0 * kPi / (excitation_of(spec).omega_max() * kStepsPerPeriod));
  if (spec.time_step > 0.0) target = std::min(target, spec.time_step);
  return std::max(1, static_cast<int>(std::ceil(1.0 / (spec.sample_rate * target) - 1e-9)));
}

// The suction of the passing ship on the moored one (times `gain`) on the grid start + k step.
timedomain::ForceSeries suction_force(const SynthesisSpec& spec, double gain, double start, double step, Eigen::Index count) {
  const PassingShip& p = *spec.passing_ship;
  const double rho = spec.ship.hydrodynamics->table.rho;
  const wake::HullForm moored = wake::hull_from_block_coefficient(
      *spec.ship_length, *spec.ship_beam, *spec.ship_draft,
      wake::block_coefficient_from_mass(spec.ship.mass.mass, rho, *spec.ship_length, *spec.ship_beam, *spec.ship_draft));
  const wake::SuctionModel model(passing_hull(spec), moored, rho, spec.depth);
  wake::TimeGrid coarse;
  coarse.start = start;
  coarse.step = std::min(step * static_cast<double>(count - 1) / 2.0, p.length / (p.speed * kSuctionSamplesPerPassage));
  coarse.count = static_cast<int>(std::ceil(step * static_cast<double>(count - 1) / coarse.step)) + 1;
  const std::vector<wake::SuctionForce> force = wake::suction_series(model, track_of(p), coarse);
  timedomain::ForceSeries series;
  series.start = start;
  series.step = step;
  series.values = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const double u = step * static_cast<double>(k) / coarse.step;
    const int i = std::min(static_cast<int>(u), coarse.count - 2);
    const double f = u - i;
    const auto lerp = [&](double wake::SuctionForce::*member) { return gain * ((1.0 - f) * force[i].*member + f * force[i + 1].*member); };
    series.values(0, k) = lerp(&wake::SuctionForce::surge);
    series.values(1, k) = lerp(&wake::SuctionForce::sway);
    series.values(5, k) = lerp(&wake::SuctionForce::yaw);
  }
  return series;
}

struct Timing {
  double sample_step = 0.0;   // s
  Eigen::Index samples = 0;   // of the record
  Eigen::Index warm_up_samples = 0;
  int substeps = 1;
};

// The true motions (samples x 6, m and rad) on the record grid.
Eigen::MatrixXd true_motions(const SynthesisSpec& spec, const ShipModel& truth, const Timing& timing,
                             const std::vector<timedomain::WaveComponent>& components, std::vector<std::string>& warnings) {
  const double warm_up = timing.sample_step * static_cast<double>(timing.warm_up_samples);
  const double dt = timing.sample_step / timing.substeps;
  const Eigen::Index total = timing.warm_up_samples + timing.samples;
  const Eigen::Index force_count = 2 * timing.substeps * (total - 1) + 3;
  std::vector<timedomain::WaveComponent> shifted = components;
  for (timedomain::WaveComponent& c : shifted) c.phase -= c.omega * warm_up;
  timedomain::ForceSeries force = timedomain::components_excitation(shifted, excitation_of(spec), 0.5 * dt, force_count, 0.5 * warm_up);
  const double gain = effect_parameter(spec.hidden, Cause::PassingShipSuction, "suction_gain");
  if (gain != 0.0) force.values += suction_force(spec, gain, -warm_up, 0.5 * dt, force_count).values;

  timedomain::StepperOptions stepper;
  stepper.time_step = dt;
  stepper.output_every = timing.substeps;
  stepper.duration = timing.sample_step * static_cast<double>(total - 1);
  const timedomain::SimulationResult run = timedomain::simulate(truth.body(), truth.external(), &force, stepper);
  warnings.insert(warnings.end(), run.warnings.begin(), run.warnings.end());
  Eigen::MatrixXd motions = Eigen::MatrixXd::Zero(timing.samples, 6);
  for (Eigen::Index k = 0; k < timing.samples; ++k) {
    const auto at = static_cast<std::size_t>(timing.warm_up_samples + k);
    if (at < run.position.size()) motions.row(k) = run.position[at].transpose();
  }
  return motions;
}

Eigen::MatrixXd decay_motions(const SynthesisSpec& spec, const ShipModel& truth, const Timing& timing, int mode, double angle_deg) {
  timedomain::StepperOptions stepper;
  stepper.time_step = timing.sample_step / timing.substeps;
  stepper.output_every = timing.substeps;
  const Eigen::Index samples = std::min<Eigen::Index>(
      timing.samples, static_cast<Eigen::Index>(std::ceil(kDecayPeriods * natural_period(truth, mode) * spec.sample_rate)) + 1);
  stepper.duration = timing.sample_step * static_cast<double>(samples - 1);
  stepper.initial_position[mode] = angle_deg * kDegree;
  const timedomain::SimulationResult run = timedomain::simulate(truth.body(), truth.external(), nullptr, stepper);
  Eigen::MatrixXd motions = Eigen::MatrixXd::Zero(samples, 6);
  for (Eigen::Index k = 0; k < samples && static_cast<std::size_t>(k) < run.position.size(); ++k)
    motions.row(k) = run.position[static_cast<std::size_t>(k)].transpose();
  return motions;
}

// ---- Sensors and files -----------------------------------------------------------------------

void add_noise(Eigen::VectorXd& channel, double fraction, std::mt19937_64& random) {
  if (fraction <= 0.0) return;
  const double rms = std::sqrt(channel.squaredNorm() / static_cast<double>(channel.size()));
  std::normal_distribution<double> normal(0.0, fraction * rms);
  for (Eigen::Index k = 0; k < channel.size(); ++k) channel[k] += normal(random);
}

struct Columns {
  std::vector<std::string> names;
  std::vector<Eigen::VectorXd> values;  // in the file's units
};

void write_csv(const std::filesystem::path& path, const std::string& comment, double step, const Columns& columns) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# " << comment << "\nt_s";
    for (const std::string& name : columns.names) out << ',' << name;
    out << '\n';
    const Eigen::Index samples = columns.values.front().size();
    for (Eigen::Index k = 0; k < samples; ++k) {
      out << number_text(step * static_cast<double>(k));
      for (const Eigen::VectorXd& v : columns.values) out << ',' << number_text(v[k]);
      out << '\n';
    }
  });
}

void append_motions(Columns& columns, const Eigen::MatrixXd& motions) {
  for (int mode = 0; mode < 6; ++mode) {
    columns.names.push_back(column_name(mode_at(mode)));
    columns.values.push_back(is_rotation(mode_at(mode)) ? Eigen::VectorXd(motions.col(mode) / kDegree) : Eigen::VectorXd(motions.col(mode)));
  }
}

// Sensors: misalignment (cause.hpp), then noise of each channel's rms.
void measure_motions(const SynthesisSpec& spec, Eigen::MatrixXd& motions, std::mt19937_64& random) {
  apply_to_sensors(motions, spec.hidden);
  for (int mode = 0; mode < 6; ++mode) {
    Eigen::VectorXd channel = motions.col(mode);
    add_noise(channel, spec.noise.motion_fraction, random);
    motions.col(mode) = channel;
  }
}

void write_tables(const SynthesisSpec& spec, const std::filesystem::path& prefix) {
  rao::HydroDatabase table = spec.ship.hydrodynamics->table;
  table.name = spec.name;
  table.length_scale = 1.0;  // the folder is read with ULEN = 1
  table.restoring = Eigen::MatrixXd(spec.ship.restoring());  // the nominal restoring, VCG correction included
  std::filesystem::create_directories(prefix.parent_path());
  rao::WamitWriteOptions options;
  options.significant_digits = 10;
  rao::write_wamit_tables(table, prefix, options);
}

std::string run_name(int repeat) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "T%02d", repeat + 1);
  return buffer;
}

void write_experiment_toml(const SynthesisSpec& spec, const std::filesystem::path& folder) {
  const rao::HydroDatabase& table = spec.ship.hydrodynamics->table;
  write_file_atomically(folder / "experiment.toml", [&](std::ostream& out) {
    out << "# A synthetic experiment written by hydrobem synthesize: the NOMINAL model is stated here;\n"
           "# hidden effects, if any, act only on the records.\n";
    out << "name = " << toml_string(spec.name) << '\n';
    out << "water_depth_m = " << (std::isinf(spec.depth) ? std::string("\"infinite\"") : toml_number(spec.depth)) << '\n';
    out << "density_kg_m3 = " << toml_number(table.rho) << '\n';
    out << "gravity_m_s2 = " << toml_number(table.g) << "\n\n";
    out << "[ship]\ntables = " << toml_string("tables/" + spec.name) << '\n';
    out << "mass_kg = " << toml_number(spec.ship.mass.mass) << '\n';
    out << "cog_m = " << toml_vector(spec.ship.mass.center_of_gravity) << '\n';
    out << "gyration_radii_m = " << toml_vector(spec.ship.mass.gyration_radii) << '\n';
    for (const auto& [key, value] : {std::pair{"length_m", spec.ship_length}, std::pair{"beam_m", spec.ship_beam}, std::pair{"draft_m", spec.ship_draft}})
      if (value) out << key << " = " << toml_number(*value) << '\n';
    for (const Gauge& g : spec.gauges)
      out << "\n[[gauges]]\nname = " << toml_string(g.name) << "\nx_m = " << toml_number(g.x) << "\ny_m = " << toml_number(g.y) << '\n';
    if (spec.passing_ship) {
      const PassingShip& p = *spec.passing_ship;
      out << "\n[passing_ship]\nlength_m = " << toml_number(p.length) << "\nbeam_m = " << toml_number(p.beam)
          << "\ndraft_m = " << toml_number(p.draft) << "\nspeed_m_s = " << toml_number(p.speed) << "\ntrack_y_m = " << toml_number(p.track_y)
          << "\ndirection_deg = " << toml_number(p.direction_deg) << '\n';
      if (p.abeam_time) out << "abeam_time_s = " << toml_number(*p.abeam_time) << '\n';
    }
    if (spec.decay_tests)
      for (const char* mode : {"roll", "pitch"})
        out << "\n[[decay]]\nfile = " << toml_string(std::string("decay/") + mode + "_01.csv") << "\nmode = " << toml_string(mode) << '\n';
    for (int r = 0; r < spec.repeats; ++r)
      out << "\n[[runs]]\nfile = " << toml_string("runs/" + run_name(r) + ".csv") << "\nheading_deg = " << toml_number(spec.waves.spectrum.heading_deg) << '\n';
  });
}

bool wants_passing_ship(const SynthesisSpec& spec) {
  return spec.waves.kind == SyntheticWaveKind::PassingShip || find_effect(spec.hidden, Cause::FrequencyDependentHeading) ||
         find_effect(spec.hidden, Cause::PassingShipSuction);
}

}  // namespace

std::string to_string(SyntheticWaveKind kind) {
  switch (kind) {
    case SyntheticWaveKind::Spectrum: return "spectrum";
    case SyntheticWaveKind::WaveGroups: return "wave_groups";
    case SyntheticWaveKind::PassingShip: return "passing_ship";
  }
  return "spectrum";
}

SyntheticWaveKind synthetic_wave_kind_from_string(const std::string& text) {
  for (SyntheticWaveKind kind : {SyntheticWaveKind::Spectrum, SyntheticWaveKind::WaveGroups, SyntheticWaveKind::PassingShip})
    if (text == to_string(kind)) return kind;
  throw InputError("", 0, "waves.kind", "'" + text + "' is not one of: spectrum, wave_groups, passing_ship");
}

void SyntheticWaves::validate() const {
  switch (kind) {
    case SyntheticWaveKind::Spectrum:
      spectrum.validate();
      break;
    case SyntheticWaveKind::WaveGroups:
      require_option(group_omega > 0.0 && std::isfinite(group_omega), "waves.group_omega", group_omega, "must be > 0 rad/s");
      require_option(group_components >= 1, "waves.group_components", group_components, "must be >= 1");
      require_option(group_bandwidth >= 0.0 && group_bandwidth < 2.0 * group_omega, "waves.group_bandwidth", group_bandwidth,
                     "must lie in [0, 2 group_omega) rad/s");
      require_option(group_components == 1 || group_bandwidth > 0.0, "waves.group_bandwidth", group_bandwidth,
                     "must be > 0 rad/s for more than one component");
      require_option(significant_height > 0.0 && std::isfinite(significant_height), "waves.significant_height", significant_height, "must be > 0 m");
      break;
    case SyntheticWaveKind::PassingShip:
      break;
  }
  require_option(std::isfinite(spectrum.heading_deg), "waves.heading_deg", spectrum.heading_deg, "must be finite");
}

void SyntheticNoise::validate() const {
  require_option(gauge_fraction >= 0.0 && gauge_fraction < 10.0, "noise.gauge_fraction", gauge_fraction, "must lie in [0, 10)");
  require_option(motion_fraction >= 0.0 && motion_fraction < 10.0, "noise.motion_fraction", motion_fraction, "must lie in [0, 10)");
}

void SynthesisSpec::validate() const {
  require(!name.empty() && name.find_first_of("/\\\"") == std::string::npos, "name",
          "'" + name + "' must be a non-empty file name (no '/', '\\' or '\"')");
  require(ship.hydrodynamics != nullptr, "model", "the ship has no hydrodynamic model");
  require(ship.hydrodynamics->excitation.has_value(), "model", "the ship's tables have no excitation");
  ship.mass.validate();
  const double table_depth = ship.hydrodynamics->table.depth;
  require(depth > 0.0 && (depth == table_depth || std::abs(depth - table_depth) <= 1e-9 * depth), "water_depth_m",
          "is " + number_text(depth) + " m but the tables are for " + number_text(table_depth) + " m");
  require(!gauges.empty(), "gauges", "at least one gauge is needed (the first is the record's reference)");
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    require(!gauges[i].name.empty() && gauges[i].name.find_first_of(",\"\n #") == std::string::npos, "gauges.name",
            "'" + gauges[i].name + "' must be a non-empty column name (no ',', '\"', '#' or blanks)");
    require(std::isfinite(gauges[i].x) && std::isfinite(gauges[i].y), "gauges." + gauges[i].name, "its position must be finite");
    for (std::size_t j = 0; j < i; ++j) require(gauges[j].name != gauges[i].name, "gauges.name", "'" + gauges[i].name + "' is given twice");
  }
  waves.validate();
  noise.validate();
  for (std::size_t i = 0; i < hidden.size(); ++i) {
    hidden[i].validate();
    require(hidden[i].cause != Cause::None, "effects.cause", "'none' is not an effect to hide");
    for (std::size_t j = 0; j < i; ++j)
      require(hidden[j].cause != hidden[i].cause, "effects.cause", to_string(hidden[i].cause) + " is given twice");
  }
  require_option(repeats >= 1, "output.repeats", repeats, "must be >= 1");
  require_option(duration > 0.0 && std::isfinite(duration), "output.duration", duration, "must be > 0 s");
  require_option(sample_rate > 0.0 && std::isfinite(sample_rate), "output.sample_rate", sample_rate, "must be > 0 Hz");
  require_option(duration * sample_rate >= 16.0, "output.duration", duration, "must hold at least 16 samples at the sample rate");
  require_option(time_step >= 0.0 && std::isfinite(time_step), "output.time_step", time_step, "must be >= 0 s (0 = automatic)");
  if (warm_up) require_option(*warm_up >= 0.0 && std::isfinite(*warm_up), "output.warm_up", *warm_up, "must be >= 0 s");
  require_option(passing_block_coefficient >= 0.25 && passing_block_coefficient < 1.0, "passing_ship.block_coefficient",
                 passing_block_coefficient, "must lie in [0.25, 1)");
  require_option(speed_spread >= 0.0 && std::isfinite(speed_spread), "passing_ship.speed_spread", speed_spread, "must be >= 0 m/s");
  require_option(track_spread >= 0.0 && std::isfinite(track_spread), "passing_ship.track_spread", track_spread, "must be >= 0 m");
  for (const auto& [field, value] : {std::pair{"ship.length_m", ship_length}, std::pair{"ship.beam_m", ship_beam}, std::pair{"ship.draft_m", ship_draft}})
    if (value) require_option(*value > 0.0 && std::isfinite(*value), field, *value, "must be > 0 m");
  if (wants_passing_ship(*this)) require(passing_ship.has_value(), "passing_ship", "the waves or the hidden effects need the passing ship");
  if (waves.kind == SyntheticWaveKind::PassingShip)
    require(passing_ship->abeam_time.has_value(), "passing_ship.abeam_time_s", "passing_ship waves need the time the ship passes abeam");
  if (find_effect(hidden, Cause::PassingShipSuction)) {
    require(passing_ship->abeam_time.has_value(), "passing_ship.abeam_time_s", "the suction force needs the time the ship passes abeam");
    require(ship_length && ship_beam && ship_draft, "ship.length_m", "the suction force needs the moored ship's length_m, beam_m and draft_m");
  }
}

void synthesize_experiment(const SynthesisSpec& spec, const std::filesystem::path& folder, std::vector<std::string>* warnings) {
  spec.validate();
  const ShipModel truth = apply_to_model(spec.ship, spec.hidden);
  const rao::HydroDatabase& table = spec.ship.hydrodynamics->table;

  Timing timing;
  timing.sample_step = 1.0 / spec.sample_rate;
  timing.samples = static_cast<Eigen::Index>(std::floor(spec.duration * spec.sample_rate + 1e-9)) + 1;
  const double warm_up = spec.waves.kind == SyntheticWaveKind::PassingShip ? 0.0 : spec.warm_up.value_or(kWarmUpPeriods * longest_natural_period(truth));
  timing.warm_up_samples = static_cast<Eigen::Index>(std::ceil(warm_up * spec.sample_rate - 1e-9));
  timing.substeps = substeps_per_sample(spec, truth);

  const double tau = effect_parameter(spec.hidden, Cause::GaugeTimeOffset, "time_offset_s");
  const double gain = effect_parameter(spec.hidden, Cause::WaveGaugeGain, "gauge_gain");
  std::vector<std::string> stepper_warnings;
  std::filesystem::create_directories(folder / "runs");
  for (int repeat = 0; repeat < spec.repeats; ++repeat) {
    const std::vector<timedomain::WaveComponent> components = true_components(spec, repeat, timing.samples);
    const double fastest = std::max_element(components.begin(), components.end(), [](const auto& a, const auto& b) { return a.omega < b.omega; })->omega;
    require(fastest < kPi * spec.sample_rate, "output.sample_rate",
            "is " + number_text(spec.sample_rate) + " Hz: its Nyquist frequency " + number_text(kPi * spec.sample_rate) +
                " rad/s lies below the waves' " + number_text(fastest) + " rad/s");
    std::mt19937_64 random = repeat_generator(spec, repeat, kNoiseStream);
    Columns columns;
    for (const Gauge& g : spec.gauges) {
      // cause.hpp gauge_time_offset: the record at t holds the true elevation at t + tau.
      Eigen::VectorXd eta = gain * gauge_elevation(components, table.g, spec.depth, g.x, g.y, timing.sample_step, timing.samples, tau);
      add_noise(eta, spec.noise.gauge_fraction, random);
      columns.names.push_back(g.name + "_m");
      columns.values.push_back(std::move(eta));
    }
    Eigen::MatrixXd motions = true_motions(spec, truth, timing, components, stepper_warnings);
    measure_motions(spec, motions, random);
    append_motions(columns, motions);
    write_csv(folder / "runs" / (run_name(repeat) + ".csv"), spec.name + ", repeat " + std::to_string(repeat + 1) + " (synthetic)",
              timing.sample_step, columns);
  }
  if (spec.decay_tests) {
    std::filesystem::create_directories(folder / "decay");
    for (const auto& [mode, angle, name] : {std::tuple{3, kDecayRollDeg, "roll"}, std::tuple{4, kDecayPitchDeg, "pitch"}}) {
      Eigen::MatrixXd motions = decay_motions(spec, truth, timing, mode, angle);
      std::mt19937_64 random = repeat_generator(spec, spec.repeats + mode, kNoiseStream);
      measure_motions(spec, motions, random);
      Columns columns;
      append_motions(columns, motions);
      write_csv(folder / "decay" / (std::string(name) + "_01.csv"),
                spec.name + ", " + name + " free decay from " + number_text(angle) + " deg (synthetic)", timing.sample_step, columns);
    }
  }
  write_tables(spec, folder / "tables" / spec.name);
  write_experiment_toml(spec, folder);
  if (warnings)
    for (const std::string& w : stepper_warnings)  // the same warning of every repeat once
      if (std::find(warnings->begin(), warnings->end(), w) == warnings->end()) warnings->push_back(w);
}

}  // namespace hydrobem::diagnosis
