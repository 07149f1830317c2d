// The exact synthesizer (diagnosis/exact_synthesis.hpp) against identities: the gauge record
// carries the stated Hs, a component's phase between gauge and origin is k (x cos b + y sin b),
// each hidden effect changes what it should and nothing else (gauge time offset: the phase w tau;
// gain: the gauge only; heading effects: the components' headings, the Kelvin relation; model
// effects: the motions only, the quadratic damping's B_eq against the record's own rate;
// misalignment: exactly the stated channels; suction: a low-frequency pulse abeam), noise of the
// stated size, independent per channel and repeat, and a folder that loads.
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/diagnosis/exact_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using diagnosis::Cause;
using diagnosis::Effect;
using testing::ExactCase;
using testing::Ship;

constexpr double kPi = std::numbers::pi;

// One noise-free repeat of the FPSO case, 600 s at 1 Hz, with a second gauge at (60, -80) m.
ExactSynthesisSpec base(bool periodic = false) {
  ExactCase c;
  c.repeats = 2;
  c.gauge_noise = c.motion_noise = 0.0;
  c.sea.periodic = periodic;
  ExactSynthesisSpec spec = testing::exact_spec(c);
  spec.gauges.push_back({"S2", 60.0, -80.0});
  return spec;
}

// The complex amplitude of a record at bin n of its DFT (the record periodic in its length).
std::complex<double> bin(const Eigen::VectorXd& x, long n) {
  std::complex<double> sum = 0.0;
  for (Eigen::Index k = 0; k < x.size(); ++k) sum += x[k] * std::polar(1.0, -2.0 * kPi * static_cast<double>(n * k) / static_cast<double>(x.size()));
  return 2.0 * sum / static_cast<double>(x.size());
}

long bin_of(const ExactSynthesisSpec& spec, double omega) { return std::lround(omega * spec.duration / (2.0 * kPi)); }

double rms(const Eigen::VectorXd& x) { return std::sqrt(x.squaredNorm() / static_cast<double>(x.size())); }

// Hs = 4 sqrt(m0) (DNV-RP-C205 sec. 3.5.5); the range 0.5 wp .. 4 wp holds all but 0.3 % of the
// JONSWAP variance (Hs 2.9988 m of 3 m by numerical integration of the spectrum). Periodic
// components are orthogonal over the record, so the record's variance is their sum a^2 / 2
// exactly: Hs within 1 %. Random components: their sum a^2 / 2 within 2 % (each bin's variance
// taken at a random point of it); a record's own variance then scatters by about 6 % over a
// 600 s record (some 60 degrees of freedom), which is sampling, not the synthesizer.
TEST(ExactSynthesis, GaugeRecordCarriesTheStatedSignificantHeight) {
  for (bool periodic : {true, false}) {
    ExactSynthesisSpec spec = base(periodic);
    spec.gauges = {{"O", 0.0, 0.0}};
    const ExactRepeat r = synthesize_exact_repeat(spec, 0);
    double m0 = 0.0;
    for (const ExactComponent& c : r.components) m0 += 0.5 * c.amplitude * c.amplitude;
    EXPECT_NEAR(4.0 * std::sqrt(m0), spec.sea.significant_height, (periodic ? 0.01 : 0.02) * spec.sea.significant_height) << periodic;
    if (periodic) {
      EXPECT_NEAR(4.0 * rms(r.gauges[0]), 4.0 * std::sqrt(m0), 1e-9);
    }
  }
}

// Periodic components sit on the record's DFT bins: per component, the gauge at (x, y) against
// the origin is e^{-i k (x cos b + y sin b)} with deep-water k = w^2 / g; its amplitude a.
TEST(ExactSynthesis, PhaseBetweenGaugeAndOriginIsTheWaveNumberTimesTheDistanceAlongTheWave) {
  ExactSynthesisSpec spec = base(true);
  spec.gauges = {{"O", 0.0, 0.0}, {"G", 60.0, -80.0}};
  const ExactRepeat r = synthesize_exact_repeat(spec, 0);
  ASSERT_GT(r.components.size(), 100u);
  for (std::size_t i = 0; i < r.components.size(); i += 17) {
    const ExactComponent& c = r.components[i];
    const long n = bin_of(spec, c.omega);
    const std::complex<double> origin = bin(r.gauges[0], n), gauge = bin(r.gauges[1], n);
    const double b = c.heading_deg * kPi / 180.0, k = c.omega * c.omega / testing::kG;
    EXPECT_NEAR(std::abs(origin), c.amplitude, 1e-6 * c.amplitude);
    EXPECT_NEAR(std::arg(origin), std::remainder(c.phase, 2.0 * kPi), 1e-6);
    EXPECT_NEAR(std::abs(gauge / origin - std::polar(1.0, -k * (60.0 * std::cos(b) - 80.0 * std::sin(b)))), 0.0, 1e-6) << c.omega;
  }
}

// gauge_time_offset: the record at t is the true elevation at t + tau, so each component's gauge
// phase moves by +w tau; the motions do not move. wave_gauge_gain: the gauges scale, nothing else.
TEST(ExactSynthesis, GaugeTimeOffsetShiftsTheGaugePhaseByOmegaTauAndGainScalesOnlyTheGauges) {
  const ExactSynthesisSpec plain = base(true);
  ExactSynthesisSpec shifted = plain, gained = plain;
  shifted.hidden = {Effect{Cause::GaugeTimeOffset, {{"time_offset_s", 1.7}}}};
  gained.hidden = {Effect{Cause::WaveGaugeGain, {{"gauge_gain", 1.25}}}};
  const ExactRepeat a = synthesize_exact_repeat(plain, 1), b = synthesize_exact_repeat(shifted, 1), c = synthesize_exact_repeat(gained, 1);
  EXPECT_EQ((a.motions - b.motions).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.motions - c.motions).cwiseAbs().maxCoeff(), 0.0);
  for (std::size_t g = 0; g < 2; ++g) EXPECT_NEAR((c.gauges[g] - 1.25 * a.gauges[g]).cwiseAbs().maxCoeff(), 0.0, 1e-12 * rms(a.gauges[g]));
  for (std::size_t i = 0; i < a.components.size(); i += 13) {
    const long n = bin_of(plain, a.components[i].omega);
    const std::complex<double> ratio = bin(b.gauges[1], n) / bin(a.gauges[1], n);
    EXPECT_NEAR(std::abs(ratio - std::polar(1.0, a.components[i].omega * 1.7)), 0.0, 1e-6) << a.components[i].omega;
  }
}

// heading_offset turns every component and leaves the gauge at the origin unchanged; the
// Kelvin heading puts each component at gamma + theta, cos theta = g / (w U) (deep water; the
// origin lies to port of the track y = -300 m toward +x), theta = 0 where g / w >= U.
TEST(ExactSynthesis, HeadingEffectsTurnTheComponentsAsCauseHppStates) {
  ExactSynthesisSpec plain = base(), turned = base(), kelvin = base();
  plain.gauges = turned.gauges = {{"O", 0.0, 0.0}};
  turned.hidden = {Effect{Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}};
  kelvin.hidden = {Effect{Cause::FrequencyDependentHeading, {{"speed_m_s", 12.0}}}};
  const ExactRepeat a = synthesize_exact_repeat(plain, 0), b = synthesize_exact_repeat(turned, 0), k = synthesize_exact_repeat(kelvin, 0);
  EXPECT_NEAR((a.gauges[0] - b.gauges[0]).cwiseAbs().maxCoeff(), 0.0, 1e-12 * rms(a.gauges[0]));
  EXPECT_GT(rms(a.motions.col(3) - b.motions.col(3)), 0.05 * rms(a.motions.col(3)));
  int steep = 0;
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.components[i].heading_deg, a.components[i].heading_deg + 10.0);
    const double w = k.components[i].omega, ratio = testing::kG / (w * 12.0);
    const double theta = ratio < 1.0 ? std::acos(ratio) * 180.0 / kPi : 0.0;
    EXPECT_NEAR(k.components[i].heading_deg, theta, 1e-9) << w;
    steep += theta > 30.0;
  }
  EXPECT_GT(steep, 10);
}

// Model effects act on the motions only: the gauges are unchanged and the motions move. The
// quadratic roll damping's B_eq is sqrt(8/pi) sigma_v b2 with sigma_v the roll rate's standard
// deviation measured on the record itself (periodic components, so the record's variance is the
// components' sum; central differences at 4 Hz, sin(w dt) / dt for w: within 1 %).
TEST(ExactSynthesis, ModelEffectsMoveOnlyTheMotionsAndQuadraticDampingIsLinearisedOnTheRecordsOwnRate) {
  const ExactSynthesisSpec plain = base();
  const ExactRepeat a = synthesize_exact_repeat(plain, 0);
  for (const Effect& effect : {Effect{Cause::InertiaError, {{"roll_inertia_factor", 1.15}}}, Effect{Cause::GmError, {{"gm_change_m", 0.5}}},
                               Effect{Cause::HorizontalRestoring, {{"c22_n_per_m", 2e7}}}, Effect{Cause::ViscousRollDamping, {{"b44_linear", 1e9}}},
                               Effect{Cause::ViscousPitchDamping, {{"b55_linear", 1e10}}}}) {
    ExactSynthesisSpec hidden = plain;
    hidden.hidden = {effect};
    const ExactRepeat b = synthesize_exact_repeat(hidden, 0);
    SCOPED_TRACE(to_string(effect.cause));
    EXPECT_EQ((a.gauges[0] - b.gauges[0]).cwiseAbs().maxCoeff(), 0.0);
    const int mode = effect.cause == Cause::HorizontalRestoring ? 1 : effect.cause == Cause::ViscousPitchDamping ? 4 : 3;
    EXPECT_GT(rms(a.motions.col(mode) - b.motions.col(mode)), 0.01 * rms(a.motions.col(mode)));
  }
  ExactSynthesisSpec quadratic = base(true);
  quadratic.sample_rate = 4.0;
  quadratic.hidden = {Effect{Cause::ViscousRollDamping, {{"b44_quadratic", 5e10}}}};
  const ExactRepeat q = synthesize_exact_repeat(quadratic, 0);
  const Eigen::VectorXd roll = q.true_motions.col(3);
  const Eigen::Index n = roll.size();
  const Eigen::VectorXd rate = (roll.segment(2, n - 2) - roll.segment(0, n - 2)) * quadratic.sample_rate / 2.0;
  const double sigma = std::sqrt((rate.array() - rate.mean()).square().mean());
  EXPECT_GT(q.equivalent_damping[3], 0.0);
  EXPECT_NEAR(q.equivalent_damping[3], std::sqrt(8.0 / kPi) * sigma * 5e10, 0.01 * q.equivalent_damping[3]);
  EXPECT_EQ(q.equivalent_damping[4], 0.0);
}

// Several effects at once, each as alone: a heading offset, a gauge's gain and clock, the roll
// damping; and a new sea (phases) per repeat.
TEST(ExactSynthesis, EffectsActTogetherAsEachAloneAndEveryRepeatHasNewPhases) {
  ExactSynthesisSpec turned = base(true), all = base(true);
  turned.hidden = {Effect{Cause::HeadingOffset, {{"heading_offset_deg", -10.0}}}};
  all.hidden = {Effect{Cause::HeadingOffset, {{"heading_offset_deg", -10.0}}}, Effect{Cause::WaveGaugeGain, {{"gauge_gain", 0.9}}},
                Effect{Cause::GaugeTimeOffset, {{"time_offset_s", 2.0}}}, Effect{Cause::ViscousRollDamping, {{"b44_linear", 1e9}}}};
  const ExactRepeat a = synthesize_exact_repeat(turned, 0), b = synthesize_exact_repeat(all, 0), next = synthesize_exact_repeat(all, 1);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t i = 0; i < a.components.size(); i += 11) {
    EXPECT_DOUBLE_EQ(b.components[i].heading_deg, 140.0);
    const long n = bin_of(all, a.components[i].omega);
    const std::complex<double> ratio = bin(b.gauges[1], n) / bin(a.gauges[1], n);
    EXPECT_NEAR(std::abs(ratio - 0.9 * std::polar(1.0, a.components[i].omega * 2.0)), 0.0, 1e-6) << a.components[i].omega;
    EXPECT_NE(next.components[i].phase, b.components[i].phase);
  }
  EXPECT_GT(rms(a.motions.col(3) - b.motions.col(3)), 0.05 * rms(a.motions.col(3)));  // the damping
  EXPECT_LT(rms(a.motions.col(2) - b.motions.col(2)), 1e-3 * rms(a.motions.col(2)));  // heave barely feels roll damping
}

// The misalignment: the rotation of cause.hpp (roll_m = cos a roll + sin a pitch, pitch_m =
// -sin a roll + cos a pitch, the same for surge and sway; heave and yaw unchanged), and the
// matrix: roll_from_pitch = 0.15 makes roll read roll + 0.15 pitch and nothing else changes.
TEST(ExactSynthesis, MisalignmentMixesExactlyTheStatedChannels) {
  ExactSynthesisSpec turned = base(), mixed = base();
  turned.hidden = {Effect{Cause::SensorMisalignment, {{"misalignment_deg", 20.0}}}};
  mixed.mixing = {{"roll_from_pitch", 0.15}, {"sway_from_heave", -0.05}};
  const ExactRepeat t = synthesize_exact_repeat(turned, 0), m = synthesize_exact_repeat(mixed, 0);
  const Eigen::MatrixXd& x = t.true_motions;
  const double c = std::cos(20.0 * kPi / 180.0), s = std::sin(20.0 * kPi / 180.0);
  const auto near = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff() <= 1e-12 * std::max(rms(b), 1e-30); };
  EXPECT_TRUE(near(t.motions.col(3), c * x.col(3) + s * x.col(4)));
  EXPECT_TRUE(near(t.motions.col(4), -s * x.col(3) + c * x.col(4)));
  EXPECT_TRUE(near(t.motions.col(0), c * x.col(0) + s * x.col(1)));
  EXPECT_TRUE(near(t.motions.col(1), -s * x.col(0) + c * x.col(1)));
  EXPECT_TRUE(near(t.motions.col(2), x.col(2)));
  EXPECT_TRUE(near(t.motions.col(5), x.col(5)));
  const Eigen::MatrixXd& y = m.true_motions;
  EXPECT_TRUE(near(m.motions.col(3), y.col(3) + 0.15 * y.col(4)));
  EXPECT_TRUE(near(m.motions.col(1), y.col(1) - 0.05 * y.col(2)));
  for (int mode : {0, 2, 4, 5}) EXPECT_EQ((m.motions.col(mode) - y.col(mode)).cwiseAbs().maxCoeff(), 0.0) << mode;
  ExactSynthesisSpec unknown = base();
  unknown.mixing = {{"roll_from_heave", 0.1}};  // across the triads
  EXPECT_THROW(synthesize_exact_repeat(unknown, 0), InputError);
}

// The suction of the 250 m passing ship at 12 m/s, 300 m to starboard, abeam at 300 s: a pulse
// in sway that peaks within one passage time L / U of
// abeam, surge and yaw besides; the gauges unchanged; twice the gain, twice the pulse.
TEST(ExactSynthesis, SuctionAddsASwayPulseAbeamAndNothingToTheGauges) {
  const ExactSynthesisSpec plain = base();
  ExactSynthesisSpec one = plain, two = plain;
  one.hidden = {Effect{Cause::PassingShipSuction, {{"suction_gain", 1.0}}}};
  two.hidden = {Effect{Cause::PassingShipSuction, {{"suction_gain", 2.0}}}};
  const ExactRepeat a = synthesize_exact_repeat(plain, 0), b = synthesize_exact_repeat(one, 0), c = synthesize_exact_repeat(two, 0);
  EXPECT_EQ((a.gauges[0] - b.gauges[0]).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixXd pulse = b.motions - a.motions;
  EXPECT_NEAR((c.motions - a.motions - 2.0 * pulse).cwiseAbs().maxCoeff(), 0.0, 1e-9 * pulse.cwiseAbs().maxCoeff());
  Eigen::Index at = 0;
  const double peak = pulse.col(1).cwiseAbs().maxCoeff(&at);
  EXPECT_GT(peak, 0.05);  // m: of physical size (the 200 m FPSO is pulled by decimetres)
  EXPECT_NEAR(static_cast<double>(at) * b.step, 300.0, 250.0 / 12.0 + 60.0);
  EXPECT_GT(pulse.col(0).cwiseAbs().maxCoeff(), 0.01 * peak);
  EXPECT_GT(pulse.col(5).cwiseAbs().maxCoeff(), 1e-6);
}

// Noise: the stated fraction of each channel's rms, independent per channel and repeat.
TEST(ExactSynthesis, NoiseHasTheStatedSizeAndIsIndependentPerChannelAndRepeat) {
  ExactSynthesisSpec spec = base();
  spec.noise = {0.03, 0.05};
  ExactSynthesisSpec clean = base();
  const ExactRepeat a = synthesize_exact_repeat(spec, 0), b = synthesize_exact_repeat(spec, 1), c = synthesize_exact_repeat(clean, 0);
  std::vector<Eigen::VectorXd> noise;
  for (int mode = 0; mode < 6; ++mode) {
    const Eigen::VectorXd e = a.motions.col(mode) - a.true_motions.col(mode);
    EXPECT_NEAR(rms(e), 0.05 * rms(a.true_motions.col(mode)), 0.1 * 0.05 * rms(a.true_motions.col(mode))) << mode;
    noise.push_back(e / rms(e));
  }
  const Eigen::VectorXd g = a.gauges[0] - c.gauges[0];
  EXPECT_NEAR(rms(g), 0.03 * rms(c.gauges[0]), 0.1 * 0.03 * rms(c.gauges[0]));
  noise.push_back(g / rms(g));
  noise.push_back((b.motions.col(3) - b.true_motions.col(3)) / rms(b.motions.col(3) - b.true_motions.col(3)));
  const double bound = 4.0 / std::sqrt(static_cast<double>(g.size()));  // 4 standard errors of a correlation
  for (std::size_t i = 0; i < noise.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_LT(std::abs(noise[i].dot(noise[j])) / static_cast<double>(g.size()), bound) << i << " " << j;
}

// The folder loads as measured data: the stated model, the gauges, the runs at their nominal
// heading, the records as synthesized (to the file's 10 digits).
TEST(ExactSynthesis, FolderLoadsWithTheStatedModelAndTheRecords) {
  ExactCase c;
  c.repeats = 2;
  c.hidden = {Effect{Cause::InertiaError, {{"roll_inertia_factor", 1.2}}}};
  const testing::ExactExperiment e = testing::exact_experiment(c, "loads");
  EXPECT_TRUE(e.experiment.warnings.empty());
  ASSERT_EQ(e.experiment.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(*e.experiment.runs[1].heading_deg, 150.0);
  EXPECT_DOUBLE_EQ(e.experiment.ship.gyration_radii[0], 16.3);  // stated, not the truth's
  EXPECT_DOUBLE_EQ(e.experiment.gauge("S1").y, -80.0);
  ASSERT_TRUE(e.experiment.passing_ship.has_value());
  const ExactRepeat r = synthesize_exact_repeat(testing::exact_spec(c), 1);
  const experiments::Record& record = e.experiment.runs[1].record;
  ASSERT_EQ(record.samples, 600u);
  EXPECT_DOUBLE_EQ(record.step, 1.0);
  EXPECT_NEAR((record.motion(experiments::Mode::Roll) - r.motions.col(3)).cwiseAbs().maxCoeff(), 0.0, 1e-8 * rms(r.motions.col(3)));
  EXPECT_NEAR((record.gauge("S1") - r.gauges[0]).cwiseAbs().maxCoeff(), 0.0, 1e-8 * rms(r.gauges[0]));
}

TEST(ExactSynthesis, RefusesWhatItCannotMake) {
  ExactSynthesisSpec spec = base();
  spec.sea.heading_deg = 200.0;  // the FPSO's table holds 0..180 deg
  EXPECT_THROW(synthesize_exact_repeat(spec, 0), InputError);
  spec = base();
  spec.sample_rate = 0.3;  // Nyquist 0.94 rad/s below the sea's 2.5 rad/s
  EXPECT_THROW(spec.validate(), InputError);
  spec = base();
  spec.hidden = {Effect{Cause::PassingShipSuction, {{"suction_gain", 1.0}}}};
  spec.ship.length.reset();
  EXPECT_THROW(spec.validate(), InputError);
  spec = base();
  spec.hidden = {Effect{Cause::GmError, {{"gm_change_m", 0.1}}}, Effect{Cause::GmError, {{"gm_change_m", 0.2}}}};
  EXPECT_THROW(spec.validate(), InputError);
}

}  // namespace
}  // namespace hydrobem::diagnosis
