#pragma once
// The simulation file (TOML) of `hydrobem simulate`: which tables, the body, the radiation
// memory, the forcing, the external forces, the run and its output. Every key is checked:
// unknown keys and wrong types are InputErrors naming the file, the line and the dotted key.
//
//   [tables]      prefix (WAMIT files, relative to this file), rho, g, length (ULEN), depth (m or
//                 "infinite"; WAMIT's numeric files do not carry it: absent = infinite)
//   [body]        mass, center_of_gravity [3], radii_of_gyration [3] or [[3x3]] (about the origin,
//                 WAMIT's XPRDCT), or mass_matrix [[6x6]]; restoring_vcg: the VCG the table's .hst
//                 was computed with, the difference adds -m g (z_g - VCG) to C44 and C55
//   [radiation]   memory_duration, memory_tolerance, remove_spikes, infinite_added_mass
//                 ("table" | "ogilvie"), terms_per_decade, term_damping (the passive fit,
//                 timedomain/radiation_state_space.hpp), model ("automatic" | "state_space" |
//                 "convolution": timedomain/radiation_model_choice.hpp)
//   [simulation]  duration, time_step, output_every, initial_position [6], initial_velocity [6],
//                 kinematics ("small_angle" | "exact"), allow_unstable (run a linearised system
//                 that grows), max_translation (m), max_rotation (rad) (timedomain/cummins_stepper.hpp)
//   [waves]       type = "none" | "regular" | "components" | "spectrum" | "record" | "force", ramp (s)
//                 regular: amplitude, period or omega, heading, phase_deg
//                 components: [[waves.component]] with the keys of a regular wave
//                 spectrum: spectrum ("jonswap" | "pierson_moskowitz"), significant_height,
//                   peak_period, gamma, heading, omega_min, omega_max, component_count, seed
//                 record: file (CSV t, eta; uniform), gauge [x, y], heading
//                 force: file (CSV t, F1..F6; uniform)
//   [external_force]  file (CSV t, F1..F6 in N and N m, uniform step; the format of [waves]
//                 type = "force"): a force ADDED to whatever [waves] gives, interpolated linearly
//                 like the force input; it must cover the whole run
//   [damping]     linear [6], quadratic [6]              (the seed paper's eqs. 5-6)
//   [springs]     stiffness [6] (diagonal) or [[6x6]]
//   [[mooring]]   name, anchor [3], fairlead [3], stiffness, pretension
//   [[fender]]    name, contact [3], normal [3], gap, stiffness, exponent
//   [current], [wind]  speed, direction (deg, toward), coefficients [c1, c2, c6]
//   [drift]       second-order drift of the waves (timedomain/drift_force.hpp): table
//                 ("near_field" | "far_field"; absent = near field when the tables have it),
//                 slow_drift ("geometric_mean" | "arithmetic_mean" | "none" = mean drift only)
//   [output]      file (CSV), plots (prefix of the SVG plots, timedomain/time_series_plots.hpp),
//                 both relative to this file
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rao/wamit_scaling.hpp"
#include "timedomain/cummins_stepper.hpp"
#include "timedomain/drift_force.hpp"
#include "timedomain/external_forces.hpp"
#include "timedomain/radiation_model_choice.hpp"
#include "timedomain/radiation_state_space.hpp"
#include "timedomain/retardation.hpp"
#include "timedomain/wave_excitation.hpp"

namespace hydrobem::timedomain {

enum class WaveInputKind { None, Regular, Components, Spectrum, Record, Force };
std::string to_string(WaveInputKind kind);
WaveInputKind wave_input_kind_from_string(const std::string& text);  // throws InputError

struct WaveInput {
  WaveInputKind kind = WaveInputKind::None;
  double ramp = 0.0;                       // s, cosine ramp of regular, component and spectrum waves
  std::vector<WaveComponent> components;   // regular (one) and components
  SpectrumOptions spectrum;
  std::filesystem::path file;              // record or force (absolute)
  double gauge_x = 0.0, gauge_y = 0.0, heading_deg = 0.0;  // record
};

struct DriftInput {
  std::optional<DriftTableKind> table;  // absent: MeanDriftTable::preferred_kind
  SlowDrift slow_drift = SlowDrift::GeometricMean;
};

struct SimulationFile {
  std::filesystem::path path;              // the file itself
  std::filesystem::path tables_prefix;     // absolute
  rao::WamitScaling scaling;
  double depth = std::numeric_limits<double>::infinity();  // m, of the tables (dispersion relation)
  Matrix6d mass = Matrix6d::Zero();
  std::optional<double> restoring_vcg;     // m
  double center_of_gravity_z = 0.0;        // m
  RetardationOptions radiation;
  StateSpaceOptions fit;
  RadiationModelKind radiation_model = RadiationModelKind::Automatic;
  StepperOptions stepper;
  WaveInput waves;
  ExternalForces external;
  std::filesystem::path external_force_file;  // [external_force] file (absolute); empty = none
  std::optional<DriftInput> drift;         // absent = no drift force
  std::filesystem::path output;            // absolute; empty = none
  std::filesystem::path plots;             // absolute prefix of the SVG plots; empty = none
};

// Parses and validates the file. Throws InputError (file, line, key) on any problem.
SimulationFile read_simulation_file(const std::filesystem::path& path);

}  // namespace hydrobem::timedomain
