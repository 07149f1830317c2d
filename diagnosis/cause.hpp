#pragma once
// The causes a diagnosis can name (spec/measured-data.md, "What a diagnosis reports"), each a
// parametric extension of the plain model, and an Effect: one cause with its parameter values.
// The same Effect describes what `hydrobem diagnose` fits (diagnosis/diagnosis.hpp) and what
// `hydrobem synthesize` hides in a synthetic experiment (diagnosis/synthesize.hpp), so a test
// can hide an effect and compare the diagnosis's parameters with the hidden ones.
//
// Names are the spec's (more may be added, never renamed). Parameters, SI, and their meaning:
//
//   viscous_roll_damping        b44_linear (N m s/rad), b44_quadratic (N m s^2/rad^2): added to
//                               the roll damping, moment -b1 x' - b2 x'|x'| (the seed's eqs. 5-6)
//   viscous_pitch_damping       b55_linear, b55_quadratic: the same for pitch
//   heading_offset              heading_offset_deg: the waves travel at the run's nominal heading
//                               + this (DESIGN.md heading: propagation direction, CCW from +x)
//   frequency_dependent_heading speed_m_s: the waves come from a ship passing at this speed on the
//                               experiment's [passing_ship] track; a component of frequency w
//                               travels at theta(w) from the track's direction gamma, cos theta =
//                               c(w) / U with c = w / k(w) its phase speed (deep water: g / (U w),
//                               the Kelvin wake's relation; finite depth: k tanh(k h) = w^2 / g);
//                               heading beta(w) = gamma + s theta(w), s = +1 when the ship lies to
//                               port of the track, -1 to starboard (wake/passing_track.hpp
//                               side_of); components with c(w) >= U (no Kelvin angle) travel at
//                               theta = 0. The run's nominal heading is then not used.
//   passing_ship_suction        suction_gain (-): the slender-body suction force of the
//                               experiment's passing ship (wake/suction_force.hpp, surge, sway,
//                               yaw) times this gain acts on the ship besides the waves
//   gauge_time_offset           time_offset_s: the wave the ship felt at time t is the one the
//                               gauge record shows at t - time_offset_s (the gauge's clock is
//                               early by this; in the frequency domain eta(w) e^{-i w tau})
//   inertia_error               roll_inertia_factor, pitch_inertia_factor (-): the true moments
//                               of inertia about the COG are these times the stated ones
//                               (radius of gyration times the square root)
//   gm_error                    gm_change_m: the metacentric heights are off by this, as a wrong
//                               VCG makes them: C44 and C55 both gain m g gm_change_m
//   horizontal_restoring        c11_n_per_m, c22_n_per_m, c66_n_m_per_rad: springs in surge, sway
//                               and yaw (a mooring, or the slowly varying drift's restoring)
//   sensor_misalignment         misalignment_deg: the motion sensor's axes are turned about z by
//                               this angle (counter-clockwise seen from above), so each measured
//                               horizontal pair mixes: roll_m = cos a roll + sin a pitch,
//                               pitch_m = -sin a roll + cos a pitch, and the same for
//                               (surge, sway); heave and yaw are unchanged. Then the axes' own
//                               misalignment, a small matrix per triad: roll_from_pitch,
//                               pitch_from_roll, surge_from_sway, sway_from_surge (-), the
//                               fraction of the other channel of its pair that a channel also
//                               reads (a tilted sensor axis: roll_from_pitch = 0.15 reads 15 % of
//                               the pitch in roll, pitch unaffected). A rotation is the
//                               antisymmetric part of that matrix (f_pq = -f_qp = sin a, to first
//                               order), so the diagnosis fits the four fractions and holds the
//                               angle at 0 (diagnosis/cause_fit_setup.hpp)
//   wave_gauge_gain             gauge_gain (-): the gauge reads this times the true elevation
//                               (a calibration error; an extra cause, not in the spec's list)
//
// Every parameter has a neutral value (0, or 1 for factors and gains) at which the extension is
// the plain model. `none` has no parameters.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagnosis/experiments_types.hpp"
#include "experiments/ship_model.hpp"

namespace hydrobem::diagnosis {

enum class Cause {
  None,
  ViscousRollDamping,
  ViscousPitchDamping,
  HeadingOffset,
  FrequencyDependentHeading,
  PassingShipSuction,
  GaugeTimeOffset,
  InertiaError,
  GmError,
  HorizontalRestoring,
  SensorMisalignment,
  WaveGaugeGain,
};

std::string to_string(Cause cause);                    // the spec's names: "viscous_roll_damping" ...
Cause cause_from_string(const std::string& text);      // throws InputError naming the known names
const std::vector<Cause>& all_causes();                // every cause but None, in the order above

struct CauseParameter {
  std::string name;     // e.g. "b44_quadratic"
  std::string unit;     // e.g. "N m s^2/rad^2"
  double neutral = 0.0; // the plain model's value
};

// The parameters of a cause, in a fixed order (empty for None).
const std::vector<CauseParameter>& cause_parameters(Cause cause);

// One cause with its parameter values; a parameter left out has its neutral value.
struct Effect {
  Cause cause = Cause::None;
  std::map<std::string, double> parameters;

  double parameter(const std::string& name) const;  // the value, or the neutral one; InputError if unknown
  Eigen::VectorXd values() const;                   // in cause_parameters(cause) order
  static Effect from_values(Cause cause, const Eigen::VectorXd& values);
  void validate() const;  // InputError naming an unknown parameter, or a non-finite or invalid value
                          // (factors and gains must be > 0, damping and springs >= 0, speed > 0)
};

// The effect of `cause` among `effects`, or null.
const Effect* find_effect(const std::vector<Effect>& effects, Cause cause);
// A parameter of `cause` among `effects`: its value, or the neutral one when the cause is absent.
double effect_parameter(const std::vector<Effect>& effects, Cause cause, const std::string& name);

// The causes that change the ship model itself (viscous damping, inertia, GM, springs) applied
// to a copy of `ship`; the other causes leave it unchanged (they act on the waves, the forcing,
// the time axis or the sensors, which each replay or synthesis applies itself).
ShipModel apply_to_model(const ShipModel& ship, const std::vector<Effect>& effects);

// sensor_misalignment applied to measured-like motions (samples x 6, m and rad) in place: what
// the misaligned sensor reads when the ship moves as `motions`. Other causes: no change.
void apply_to_sensors(Eigen::MatrixXd& motions, const std::vector<Effect>& effects);

}  // namespace hydrobem::diagnosis
