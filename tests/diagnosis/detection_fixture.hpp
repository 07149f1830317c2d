#pragma once
// Detection tests (tests/diagnosis/detection_*_test.cpp): an effect hidden in a synthetic
// experiment made by synthesize_experiment (the time-domain truth: the Cummins stepper with the
// hidden effect, plus sensor noise), then diagnosed as a user would (load the folder, default
// candidates but the stepper's radiation model, compare the outcome). A test knows what it hid only to check the answer.
//
// The case: the FPSO of tests/data/wamit/07 (roll damping 2 % of critical stated and true), a
// gauge 80 m to starboard, a passing ship stated (250 m at 12 m/s on the track y = -300 m toward
// +x, abeam at 300 s) so that the wake causes are candidates too; noise 3 % of the gauge's rms,
// 5 % of each motion's; repeats of 600 s. The sea: long-crested JONSWAP waves Hs 3 m, Tp 10 s at
// 150 deg unless a case needs others (Sea, which also carries the stated passing ship's speed and
// a moored case's horizontal damping). The FPSO's natural periods (tables, stated mass):
// heave 10.2 s, roll 13.1 s (radiation damping 0.3 % of critical), pitch 9.8 s (9 %).
//
// Sampling: 5 repeats at 1 Hz unless stated (the spectrum ends at 4 w_p = 2.5 rad/s, below the
// Nyquist frequency pi rad/s), the cheapest that still detects.
//
// passes: 1 where one effect (or none) is hidden, so that `cause` (decided in the first pass) is
// checked at half the cost; the two-effect test uses two.
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnosis/diagnosis.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/diagnosis/fpso_ship.hpp"

namespace hydrobem::diagnosis::testing {

// `horizontal_damping` (N s/m): linear damping stated and true in surge and sway, and times
// (54 m)^2 in yaw (the yaw radius of gyration): a moored ship's line and fender damping.
inline ShipModel stated_fpso(double horizontal_damping = 0.0) {
  ShipModel ship = fpso_ship();
  ship.damping.linear[3] = 6e8;  // N m s/rad: about 2 % of critical in roll
  ship.damping.linear[0] = ship.damping.linear[1] = horizontal_damping;
  ship.damping.linear[5] = horizontal_damping * 54.0 * 54.0;
  return ship;
}

struct Sampling {
  int repeats = 5;
  double rate = 1.0;  // Hz
};

struct Sea {
  SyntheticWaveKind kind = SyntheticWaveKind::Spectrum;
  double significant_height = 3.0;  // m
  double peak_period = 10.0;        // s
  double heading_deg = 150.0;       // the runs' nominal heading (PassingShip: what the runs state)
  double passing_speed = 12.0;      // m/s of the stated passing ship
  double horizontal_damping = 0.0;  // N s/m: stated_fpso's, for a moored case
};

inline PassingShip stated_passing_ship(double speed) {
  PassingShip passing;
  passing.length = 250.0, passing.beam = 40.0, passing.draft = 12.0;
  passing.speed = speed, passing.track_y = -300.0, passing.direction_deg = 0.0, passing.abeam_time = 300.0;
  return passing;
}

inline SynthesisSpec fpso_spec(const std::vector<Effect>& hidden, std::uint64_t seed, Sampling sampling, Sea sea) {
  SynthesisSpec spec;
  spec.name = "fpso-detection";
  spec.ship = stated_fpso(sea.horizontal_damping);
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {Gauge{"S1", 0.0, -80.0}};
  spec.waves.kind = sea.kind;
  spec.waves.spectrum.significant_height = sea.significant_height;
  spec.waves.spectrum.peak_period = sea.peak_period;
  spec.waves.spectrum.heading_deg = sea.heading_deg;
  spec.noise.gauge_fraction = 0.03;
  spec.noise.motion_fraction = 0.05;
  spec.repeats = sampling.repeats;
  spec.duration = 600.0;
  spec.sample_rate = sampling.rate;
  spec.seed = seed;
  spec.ship_length = 200.0, spec.ship_beam = 44.0, spec.ship_draft = 12.0;
  spec.passing_ship = stated_passing_ship(sea.passing_speed);
  spec.hidden = hidden;
  return spec;
}

struct Detected {
  Diagnosis diagnosis;
  Experiment experiment;  // what was diagnosed (records in memory)
};

inline Detected diagnose_synthetic(const std::vector<Effect>& hidden, std::uint64_t seed, const std::string& tag, int passes,
                                   Sampling sampling = {}, Sea sea = {}) {
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / ("detection_" + tag);
  std::filesystem::remove_all(folder);
  synthesize_experiment(fpso_spec(hidden, seed, sampling, sea), folder);
  Detected out;
  out.experiment = load_experiment(folder);
  DiagnosisOptions options;
  options.max_causes = passes;
  // The truth of these experiments is the stepper, whose radiation is its fitted state-space
  // model, not the table: the diagnosis is given that model, so that what it finds is the hidden
  // effect and not the fit's own per cent off the table (that case is the exact synthesizer's,
  // detection_exact_test.cpp, diagnosed with the tables as a user would be).
  options.replay.radiation = RadiationModel::StateSpace;
  out.diagnosis = diagnose(out.experiment, stated_fpso(sea.horizontal_damping), options);
  std::filesystem::remove_all(folder);
  return out;
}

// Every candidate of every pass with its parameters and evidence, for a failure message.
inline std::string explain(const Diagnosis& d) {
  std::string out;
  for (std::size_t p = 0; p < d.passes.size(); ++p)
    for (const CandidateFit& c : d.passes[p].candidates) {
      out += "\n  pass " + std::to_string(p + 1) + " " + to_string(c.effects.back().cause) + (c.significant ? " [significant]" : "");
      for (const FittedParameter& q : c.parameters) out += " " + q.name + " = " + std::to_string(q.value) + " +- " + std::to_string(q.uncertainty);
      out += " (" + c.evidence + ")";
    }
  return out;
}

inline double fitted(const CandidateFit& finding, const std::string& name) {
  for (const FittedParameter& p : finding.parameters)
    if (p.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

inline const CandidateFit* finding_of(const Diagnosis& d, Cause cause) {
  for (const CandidateFit& f : d.findings)
    if (f.effects.back().cause == cause) return &f;
  return nullptr;
}

// The rms of a measured angle's rate, sigma_v ~ w_n rms(angle) (as the fit's damping scale takes
// it: the records are narrow-banded about the natural frequency w_n), over the repeats.
inline double rate_rms(const Experiment& e, Mode mode, double natural_period) {
  double sum = 0.0;
  for (const Run& run : e.runs) {
    const Eigen::VectorXd& x = run.record.motion(mode);
    sum += (x.array() - x.mean()).square().mean();
  }
  return 2.0 * std::numbers::pi / natural_period * std::sqrt(sum / static_cast<double>(e.runs.size()));
}

// What a detection compares: a value of the finding (a parameter, or a combination of them) and
// the hidden one, within `tolerance` (absolute, in the value's unit).
struct Check {
  std::string what;
  std::function<double(const CandidateFit&, const Experiment&)> fitted;
  std::function<double(const Effect&, const Experiment&)> hidden;
  double tolerance = 0.0;  // absolute
  double relative = 0.0;   // or, when > 0, this fraction of the hidden value
};

inline Check parameter_check(const std::string& name, double tolerance) {
  return Check{name, [name](const CandidateFit& f, const Experiment&) { return fitted(f, name); },
               [name](const Effect& e, const Experiment&) { return e.parameter(name); }, tolerance};
}

inline Check relative_parameter_check(const std::string& name, double fraction) {
  Check check = parameter_check(name, 0.0);
  check.relative = fraction;
  return check;
}

// A sensor frame turned by a: the fitted channel fractions of the rotational pair hold it as their
// antisymmetric part, f_rp = -f_pr = sin a (diagnosis/cause.hpp), so the angle compared is
// asin((f_rp - f_pr) / 2) in degrees, against the hidden misalignment_deg.
inline Check frame_rotation_check(double tolerance_deg) {
  Check check;
  check.what = "frame rotation (deg) from the fitted channel fractions";
  check.fitted = [](const CandidateFit& f, const Experiment&) {
    return std::asin(0.5 * (fitted(f, "roll_from_pitch") - fitted(f, "pitch_from_roll"))) * 180.0 / std::numbers::pi;
  };
  check.hidden = [](const Effect& h, const Experiment&) { return h.parameter("misalignment_deg"); };
  check.tolerance = tolerance_deg;
  return check;
}

// Viscous damping: records of one sea state fix only the equivalent linear damping
// B_eq = b_1 + sqrt(8/pi) sigma_v b_2 (docs/diagnosis.md, sec. 2), so that is what is compared,
// fitted and hidden at the same sigma_v (rate_rms of the measured angle), within `fraction` of
// the hidden B_eq.
inline Check equivalent_damping_check(Mode mode, double natural_period, double fraction) {
  const std::string b1 = mode == Mode::Roll ? "b44_linear" : "b55_linear", b2 = mode == Mode::Roll ? "b44_quadratic" : "b55_quadratic";
  const auto sigma = [mode, natural_period](const Experiment& e) { return std::sqrt(8.0 / std::numbers::pi) * rate_rms(e, mode, natural_period); };
  Check check;
  check.what = "equivalent linear " + to_string(mode) + " damping (N m s/rad)";
  check.fitted = [=](const CandidateFit& f, const Experiment& e) { return fitted(f, b1) + sigma(e) * fitted(f, b2); };
  check.hidden = [=](const Effect& h, const Experiment& e) { return h.parameter(b1) + sigma(e) * h.parameter(b2); };
  check.relative = fraction;
  return check;
}

struct DetectionCase {
  std::string tag;
  Effect hidden;
  Check check;
  std::uint64_t seed = 7;
  Sampling sampling;
  Sea sea;
};

// What every detection case checks of its diagnosis `out`: `cause` is the hidden one and its
// value is recovered.
inline void check_detected(const DetectionCase& c, const Detected& out) {
  const Diagnosis& d = out.diagnosis;
  ASSERT_EQ(to_string(d.cause), to_string(c.hidden.cause)) << explain(d);
  ASSERT_FALSE(d.findings.empty());
  const double hidden = c.check.hidden(c.hidden, out.experiment), value = c.check.fitted(d.findings.front(), out.experiment);
  const double tolerance = c.check.relative > 0.0 ? c.check.relative * std::abs(hidden) : c.check.tolerance;
  ::testing::Test::RecordProperty("fitted", std::to_string(value));  // in --gtest_output=xml, for docs/diagnosis.md
  ::testing::Test::RecordProperty("evidence", d.findings.front().evidence);
  EXPECT_NEAR(value, hidden, tolerance) << c.check.what << explain(d);
}

inline Detected diagnose_case(const DetectionCase& c) { return diagnose_synthetic({c.hidden}, c.seed, c.tag, 1, c.sampling, c.sea); }

// The test body every detection case runs.
inline void expect_detected(const DetectionCase& c) { check_detected(c, diagnose_case(c)); }

// The first-pass candidate of `cause`, or null.
inline const CandidateFit* first_pass_candidate(const Diagnosis& d, Cause cause) {
  if (d.passes.empty()) return nullptr;
  for (const CandidateFit& c : d.passes.front().candidates)
    if (c.effects.back().cause == cause) return &c;
  return nullptr;
}

inline void PrintTo(const DetectionCase& c, std::ostream* os) { *os << c.tag; }

inline std::string case_name(const ::testing::TestParamInfo<DetectionCase>& info) { return info.param.tag; }

}  // namespace hydrobem::diagnosis::testing
