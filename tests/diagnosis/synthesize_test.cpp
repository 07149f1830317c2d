// The synthetic experiment (diagnosis/synthesize.hpp) on the FPSO of tests/data/wamit/07: the
// folder loads, the truth agrees with the frequency-domain replay when nothing is hidden, and each
// hidden effect leaves the signature cause.hpp defines.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "diagnosis/synthesize.hpp"
#include "rao/wamit_reader.hpp"
#include "wake/kelvin_wake.hpp"
#include "wake/passing_track.hpp"
#include "wake/steady_waves.hpp"
#include "tests/diagnosis/fpso_ship.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// An empty folder per call: <tmp>/hydrobem_synthesize_<test name>_<tag>/, removed afterwards.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& tag) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("hydrobem_synthesize_" + std::string(info->name()) + "_" + tag);
    std::filesystem::remove_all(path_);
  }
  ~OutputFolder() { std::filesystem::remove_all(path_); }
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A JONSWAP sea (Hs 4 m, Tp 10 s) from 150 deg on the FPSO, gauge 80 m to starboard, 2 repeats
// of 300 s at 2 Hz, no effect, no noise.
SynthesisSpec fpso_spec() {
  SynthesisSpec spec;
  spec.name = "fpso";
  spec.ship = testing::fpso_ship();
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {{"S1", 0.0, -80.0}};
  spec.waves.kind = SyntheticWaveKind::Spectrum;
  spec.waves.spectrum.significant_height = 4.0;
  spec.waves.spectrum.peak_period = 10.0;
  spec.waves.spectrum.heading_deg = 150.0;
  spec.waves.spectrum.component_count = 100;
  spec.repeats = 2;
  spec.duration = 300.0;
  spec.sample_rate = 2.0;
  spec.seed = 7;
  return spec;
}

Experiment synthesized(const SynthesisSpec& spec, const OutputFolder& folder) {
  synthesize_experiment(spec, folder.path());
  return load_experiment(folder.path());
}

double rms(const Eigen::VectorXd& x) { return std::sqrt(x.squaredNorm() / static_cast<double>(x.size())); }

// Values are written with 10 significant digits.
constexpr double kWrittenDigits = 1e-9;

TEST(Synthesize, WritesAFolderThatLoadsWithTheNominalModelEveryRunAndTheDecayTests) {
  SynthesisSpec spec = fpso_spec();
  spec.decay_tests = true;
  spec.hidden = {{Cause::InertiaError, {{"roll_inertia_factor", 1.2}}}};
  const OutputFolder folder("run");
  const Experiment e = synthesized(spec, folder);
  EXPECT_EQ(e.name, "fpso");
  EXPECT_TRUE(std::isinf(e.depth));
  EXPECT_DOUBLE_EQ(e.rho, 1025.0);
  EXPECT_DOUBLE_EQ(e.g, 9.80665);
  EXPECT_TRUE(e.warnings.empty()) << e.warnings.front();
  // The nominal mass properties, not the hidden inertia error.
  EXPECT_NEAR(e.ship.mass, spec.ship.mass.mass, kWrittenDigits * spec.ship.mass.mass);
  EXPECT_NEAR(e.ship.gyration_radii[0], 16.3, kWrittenDigits * 16.3);
  ASSERT_EQ(e.gauges.size(), 1u);
  EXPECT_EQ(e.gauges[0].name, "S1");
  EXPECT_DOUBLE_EQ(e.gauges[0].y, -80.0);
  ASSERT_EQ(e.runs.size(), 2u);
  for (const experiments::Run& run : e.runs) {
    ASSERT_TRUE(run.heading_deg.has_value());
    EXPECT_DOUBLE_EQ(*run.heading_deg, 150.0);
    EXPECT_EQ(run.record.samples, 601u);
    EXPECT_DOUBLE_EQ(run.record.step, 0.5);
    for (int mode = 0; mode < 6; ++mode) EXPECT_TRUE(run.record.has(mode_at(mode)));
    EXPECT_GT(rms(run.record.gauge("S1")), 0.5);  // Hs 4 m: rms about 1 m
  }
  // New phases per repeat.
  EXPECT_GT(rms(e.runs[0].record.gauge("S1") - e.runs[1].record.gauge("S1")), 0.5);
  // The tables read back as they were (10 digits written; same rho, g, ULEN = 1).
  const rao::HydroDatabase back = rao::read_wamit_tables(*e.ship.tables_prefix, rao::WamitScaling{e.rho, e.g, 1.0});
  const rao::HydroDatabase& table = spec.ship.hydrodynamics->table;
  ASSERT_EQ(back.omega.size(), table.omega.size());
  for (std::size_t i = 0; i < table.omega.size(); i += 7) {
    EXPECT_NEAR(back.omega[i], table.omega[i], 1e-8 * table.omega[i]);
    EXPECT_LT((back.added_mass[i] - table.added_mass[i]).norm(), 1e-8 * table.added_mass[i].norm());
    EXPECT_LT((back.excitation[i] - table.excitation[i]).norm(), 1e-8 * table.excitation[i].norm());
  }
  ASSERT_EQ(e.decay.size(), 2u);
  EXPECT_EQ(e.decay[0].mode, Mode::Roll);
  const Eigen::VectorXd roll = e.decay[0].record.motion(Mode::Roll);
  EXPECT_NEAR(roll[0], 5.0 * kDegree, 1e-9);
  EXPECT_LT(roll.tail(40).cwiseAbs().maxCoeff(), roll.head(40).cwiseAbs().maxCoeff());
  EXPECT_EQ(e.decay[1].mode, Mode::Pitch);
  EXPECT_NEAR(e.decay[1].record.motion(Mode::Pitch)[0], 2.0 * kDegree, 1e-9);
}

// Stepper (truth) against the frequency-domain replay of the written gauge record: the same
// model, so only the RK4 step and the record's ends (the replay sees no wave before t = 0; the
// first and last 50 s are left out) separate them.
constexpr double kTruthAgainstReplay = 0.02;

TEST(Synthesize, WithNothingHiddenTheFrequencyDomainReplayReproducesTheWrittenMotions) {
  SynthesisSpec spec = fpso_spec();
  spec.ship.damping.linear[3] = 6e8;  // N m s/rad, about 2 % of critical: the bare FPSO's roll rings for hours
  spec.duration = 1200.0;
  spec.repeats = 1;
  const OutputFolder folder("clean");
  const Experiment e = synthesized(spec, folder);
  const Record& record = e.runs[0].record;
  const GaugeRecord gauge{record.gauge("S1"), record.step, e.gauges[0].x, e.gauges[0].y};
  FrequencyDomainReplayOptions stepper_radiation;  // the truth's stepper radiation model, in the frequency domain
  stepper_radiation.radiation = RadiationModel::StateSpace;
  const ReplayResult replay = replay_frequency_domain(spec.ship, gauge, *e.runs[0].heading_deg, stepper_radiation);
  MisfitOptions options;
  options.skip_start = 300.0;
  const Eigen::Index kept = static_cast<Eigen::Index>(record.samples) - 600;
  for (Mode mode : {Mode::Heave, Mode::Roll, Mode::Pitch}) {
    const Misfit m = compare_motion(record.motion(mode).head(kept), replay.motions.col(index(mode)).head(kept), record.step, options);
    EXPECT_LT(m.nrmse, kTruthAgainstReplay) << to_string(mode) << " corr " << m.correlation << " amp " << m.amplitude_ratio;
  }
}

TEST(Synthesize, GaugeTimeOffsetShiftsTheGaugeColumnByExactlyTau) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  const OutputFolder plain_folder("plain"), offset_folder("offset");
  const Experiment plain = synthesized(spec, plain_folder);
  constexpr double kTau = 2.0;  // s: 4 samples at 2 Hz
  spec.hidden = {{Cause::GaugeTimeOffset, {{"time_offset_s", kTau}}}};
  const Experiment offset = synthesized(spec, offset_folder);
  const Eigen::VectorXd a = plain.runs[0].record.gauge("S1"), b = offset.runs[0].record.gauge("S1");
  const Eigen::Index n = a.size() - 4;
  // The written column at t is the true elevation at t + tau.
  EXPECT_LT((b.head(n) - a.tail(n)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_GT((b - a).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_EQ(plain.runs[0].record.motion(Mode::Roll), offset.runs[0].record.motion(Mode::Roll));
}

TEST(Synthesize, WaveGaugeGainScalesTheGaugeColumnAndNothingElse) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  const OutputFolder plain_folder("plain"), gain_folder("gain");
  const Experiment plain = synthesized(spec, plain_folder);
  spec.hidden = {{Cause::WaveGaugeGain, {{"gauge_gain", 1.15}}}};
  const Experiment gained = synthesized(spec, gain_folder);
  const Eigen::VectorXd a = plain.runs[0].record.gauge("S1"), b = gained.runs[0].record.gauge("S1");
  EXPECT_LT((b - 1.15 * a).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(plain.runs[0].record.motion(Mode::Heave), gained.runs[0].record.motion(Mode::Heave));
}

TEST(Synthesize, SensorMisalignmentMixesRollAndPitchAsTheCauseStates) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  const OutputFolder plain_folder("plain"), turned_folder("turned");
  const Experiment plain = synthesized(spec, plain_folder);
  constexpr double kAngle = 8.0;  // deg
  spec.hidden = {{Cause::SensorMisalignment, {{"misalignment_deg", kAngle}}}};
  const Experiment turned = synthesized(spec, turned_folder);
  const Record &a = plain.runs[0].record, &b = turned.runs[0].record;
  const double c = std::cos(kAngle * kDegree), s = std::sin(kAngle * kDegree);
  const Eigen::VectorXd roll = c * a.motion(Mode::Roll) + s * a.motion(Mode::Pitch);
  const Eigen::VectorXd pitch = -s * a.motion(Mode::Roll) + c * a.motion(Mode::Pitch);
  const double scale = a.motion(Mode::Roll).cwiseAbs().maxCoeff();
  EXPECT_LT((b.motion(Mode::Roll) - roll).cwiseAbs().maxCoeff(), 1e-8 * scale);
  EXPECT_LT((b.motion(Mode::Pitch) - pitch).cwiseAbs().maxCoeff(), 1e-8 * scale);
  EXPECT_EQ(a.motion(Mode::Heave), b.motion(Mode::Heave));
  EXPECT_EQ(a.gauge("S1"), b.gauge("S1"));
}

TEST(Synthesize, HeadingOffsetEqualsSynthesizingAtTheOtherHeadingWhileRunsStateTheNominalOne) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  const OutputFolder offset_folder("offset"), turned_folder("turned");
  spec.hidden = {{Cause::HeadingOffset, {{"heading_offset_deg", 12.0}}}};
  const Experiment offset = synthesized(spec, offset_folder);
  spec.hidden.clear();
  spec.waves.spectrum.heading_deg = 162.0;
  const Experiment turned = synthesized(spec, turned_folder);
  EXPECT_DOUBLE_EQ(*offset.runs[0].heading_deg, 150.0);
  EXPECT_DOUBLE_EQ(*turned.runs[0].heading_deg, 162.0);
  EXPECT_EQ(offset.runs[0].record.gauge("S1"), turned.runs[0].record.gauge("S1"));
  for (int mode = 0; mode < 6; ++mode)
    EXPECT_EQ(offset.runs[0].record.motion(mode_at(mode)), turned.runs[0].record.motion(mode_at(mode))) << mode;
}

TEST(Synthesize, HiddenViscousRollDampingLowersTheRollRms) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  const OutputFolder plain_folder("plain"), damped_folder("damped");
  const Experiment plain = synthesized(spec, plain_folder);
  spec.hidden = {{Cause::ViscousRollDamping, {{"b44_linear", 1e9}, {"b44_quadratic", 1e10}}}};
  const Experiment damped = synthesized(spec, damped_folder);
  const double before = rms(plain.runs[0].record.motion(Mode::Roll)), after = rms(damped.runs[0].record.motion(Mode::Roll));
  EXPECT_LT(after, 0.8 * before);
  EXPECT_EQ(plain.runs[0].record.gauge("S1"), damped.runs[0].record.gauge("S1"));
}

// The sample standard deviation of 1200 draws is within 5 % of the true one with a margin of
// about 2.5 standard errors (1 / sqrt(2 n) = 2 %).
constexpr double kNoiseStd = 0.05;

TEST(Synthesize, NoiseHasTheRequestedStandardDeviationPerChannel) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  spec.sample_rate = 4.0;
  const OutputFolder clean_folder("clean"), noisy_folder("noisy");
  const Experiment clean = synthesized(spec, clean_folder);
  spec.noise = {0.10, 0.05};
  const Experiment noisy = synthesized(spec, noisy_folder);
  const auto check = [](const Eigen::VectorXd& truth, const Eigen::VectorXd& measured, double fraction, const char* what) {
    const Eigen::VectorXd noise = measured - truth;
    const double std = std::sqrt((noise.array() - noise.mean()).square().mean());
    EXPECT_NEAR(std / (fraction * rms(truth)), 1.0, kNoiseStd) << what;
  };
  check(clean.runs[0].record.gauge("S1"), noisy.runs[0].record.gauge("S1"), 0.10, "gauge");
  for (Mode mode : {Mode::Heave, Mode::Roll, Mode::Pitch})
    check(clean.runs[0].record.motion(mode), noisy.runs[0].record.motion(mode), 0.05, to_string(mode).c_str());
}

TEST(Synthesize, WaveGroupsHaveTheRequestedSignificantHeight) {
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  spec.duration = 600.0;
  spec.waves.kind = SyntheticWaveKind::WaveGroups;
  spec.waves.group_omega = 0.6;
  spec.waves.group_bandwidth = 0.4;
  spec.waves.group_components = 5;
  spec.waves.significant_height = 3.0;
  const OutputFolder folder("groups");
  const Experiment e = synthesized(spec, folder);
  // Hs = 4 sqrt(m0); the cross terms of components 0.1 rad/s apart average out over 600 s to
  // about 1 / (0.1 x 600) of m0.
  EXPECT_NEAR(4.0 * rms(e.runs[0].record.gauge("S1")), 3.0, 0.05 * 3.0);
  EXPECT_GT(rms(e.runs[0].record.motion(Mode::Roll)), 0.0);
}

TEST(Synthesize, RefusesASpecWhoseWavesLeaveTheTableNamingTheField) {
  const OutputFolder folder("bad");
  SynthesisSpec spec = fpso_spec();
  spec.waves.spectrum.heading_deg = 250.0;  // the FPSO's table holds 0 .. 180 deg
  InputError error = testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); });
  EXPECT_EQ(error.field(), "waves.heading_deg");
  EXPECT_NE(error.message().find("[0, 180]"), std::string::npos) << error.message();

  spec = fpso_spec();
  spec.hidden = {{Cause::HeadingOffset, {{"heading_offset_deg", 40.0}}}};  // 150 + 40 > 180
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "heading_offset.heading_offset_deg");

  spec = fpso_spec();
  spec.waves.spectrum.omega_max = 9.0;  // rad/s, beyond the table's 5.98
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "waves.omega_max");

  spec = fpso_spec();
  spec.sample_rate = 0.2;  // Nyquist 0.63 rad/s, below the waves
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "output.sample_rate");

  spec = fpso_spec();
  spec.repeats = 0;
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "output.repeats");

  spec = fpso_spec();
  spec.hidden = {{Cause::PassingShipSuction, {{"suction_gain", 1.0}}}};  // no passing ship given
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "passing_ship");
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "experiment.toml"));
}


// A 150 m ship passing the FPSO at 6 m/s on the track y = -150 m toward +x, abeam at 100 s: the
// FPSO lies to port of its track, so the wake arrives from headings 0 to about 75 deg, inside
// the table's 0 .. 180 deg.
PassingShip passing_ship() {
  PassingShip p;
  p.length = 150.0, p.beam = 24.0, p.draft = 8.0;
  p.speed = 6.0;
  p.track_y = -150.0;
  p.direction_deg = 0.0;
  p.abeam_time = 100.0;
  return p;
}

TEST(Synthesize, FrequencyDependentHeadingTurnsEachComponentToItsKelvinAngle) {
  // One component at 1 rad/s and a ship at 12 m/s: cos theta = g / (U w) (deep water).
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  spec.passing_ship = passing_ship();
  spec.waves.kind = SyntheticWaveKind::WaveGroups;
  spec.waves.group_omega = 1.0;
  spec.waves.group_components = 1;
  spec.waves.significant_height = 2.0;
  spec.hidden = {{Cause::FrequencyDependentHeading, {{"speed_m_s", 12.0}}}};
  const OutputFolder kelvin_folder("kelvin"), plain_folder("plain");
  const Experiment kelvin = synthesized(spec, kelvin_folder);
  spec.hidden.clear();
  spec.waves.spectrum.heading_deg = std::acos(9.80665 / 12.0) / kDegree;  // gamma = 0, port side: +theta
  const Experiment plain = synthesized(spec, plain_folder);
  EXPECT_DOUBLE_EQ(*kelvin.runs[0].heading_deg, 150.0);  // the nominal heading is still stated
  const double scale = plain.runs[0].record.gauge("S1").cwiseAbs().maxCoeff();
  EXPECT_LT((kelvin.runs[0].record.gauge("S1") - plain.runs[0].record.gauge("S1")).cwiseAbs().maxCoeff(), 1e-8 * scale);
  for (Mode mode : {Mode::Sway, Mode::Heave, Mode::Roll, Mode::Pitch}) {
    const Eigen::VectorXd a = kelvin.runs[0].record.motion(mode), b = plain.runs[0].record.motion(mode);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7 * b.cwiseAbs().maxCoeff()) << to_string(mode);
  }
}

TEST(Synthesize, PassingShipSuctionActsLinearlyInItsGain) {
  // No quadratic damping: the motions are those of the waves plus gain times those of the suction.
  SynthesisSpec spec = fpso_spec();
  spec.repeats = 1;
  spec.duration = 200.0;
  spec.passing_ship = passing_ship();
  spec.ship_length = 200.0, spec.ship_beam = 44.0, spec.ship_draft = 12.0;
  std::vector<Eigen::MatrixXd> motions;
  for (double gain : {0.0, 1.0, 2.0}) {
    spec.hidden = {{Cause::PassingShipSuction, {{"suction_gain", gain}}}};
    const OutputFolder folder("gain" + std::to_string(static_cast<int>(gain)));
    const Experiment e = synthesized(spec, folder);
    Eigen::MatrixXd m(e.runs[0].record.samples, 3);
    m << e.runs[0].record.motion(Mode::Surge), e.runs[0].record.motion(Mode::Sway), e.runs[0].record.motion(Mode::Yaw);
    motions.push_back(m);
  }
  const Eigen::MatrixXd once = motions[1] - motions[0], twice = motions[2] - motions[0];
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(once.col(c).cwiseAbs().maxCoeff(), 1e-3 * motions[0].col(c).cwiseAbs().maxCoeff()) << c;
    EXPECT_LT((twice.col(c) - 2.0 * once.col(c)).cwiseAbs().maxCoeff(), 1e-5 * twice.col(c).cwiseAbs().maxCoeff()) << c;
  }
  spec.ship_length.reset();
  const OutputFolder folder("no_length");
  EXPECT_EQ(testing::input_error_of([&] { synthesize_experiment(spec, folder.path()); }).field(), "ship.length_m");
}

// The decomposition leaves out the record's share below the slowest free wave (wake/passing_track.hpp).
constexpr double kWakeDecomposition = 0.12;

TEST(Synthesize, PassingShipWavesAreTheKelvinWakeAtTheShipAndScatterPerRepeatWhenAsked) {
  SynthesisSpec spec = fpso_spec();
  spec.duration = 300.0;
  spec.sample_rate = 4.0;
  spec.passing_ship = passing_ship();
  spec.gauges = {{"O", 0.0, 0.0}};
  spec.waves.kind = SyntheticWaveKind::PassingShip;
  const OutputFolder steady_folder("steady"), scatter_folder("scatter");
  const Experiment steady = synthesized(spec, steady_folder);
  ASSERT_TRUE(steady.passing_ship.has_value());
  EXPECT_DOUBLE_EQ(steady.passing_ship->speed, 6.0);
  // No spread: the wake is deterministic, both repeats see the same waves.
  const Eigen::VectorXd eta = steady.runs[0].record.gauge("O");
  EXPECT_LT((steady.runs[1].record.gauge("O") - eta).cwiseAbs().maxCoeff(), 1e-12);
  // The wake's own elevation at the ship (the same pattern: waves up to the table's last
  // frequency), against the written record made from its directional components.
  wake::PassingTrack track;
  track.speed = 6.0, track.track_y = -150.0, track.abeam_time = 100.0;
  wake::TimeGrid grid;
  grid.step = 0.25, grid.count = static_cast<int>(eta.size());
  wake::WakeOptions options;
  options.max_x = 1200.0, options.max_y = 150.0;
  options.max_angle_deg = wake::steady_wave_angle(spec.ship.hydrodynamics->excitation->omega_max(), 6.0, 9.80665, spec.depth) / kDegree;
  const wake::KelvinWake pattern(wake::hull_from_block_coefficient(150.0, 24.0, 8.0, 4.0 / 9.0), 6.0, 9.80665, spec.depth, options);
  const std::vector<double> direct = wake::elevation_series(pattern, track, 0.0, 0.0, grid);
  const Eigen::VectorXd expected = Eigen::Map<const Eigen::VectorXd>(direct.data(), static_cast<Eigen::Index>(direct.size()));
  const Misfit m = compare_motion(expected.array() - expected.mean(), eta, 0.25, MisfitOptions{false, {}, 0.0});
  EXPECT_LT(m.nrmse, kWakeDecomposition) << "head " << expected.head(300).cwiseAbs().maxCoeff() << " " << eta.head(300).cwiseAbs().maxCoeff()
                                          << " tail " << expected.tail(300).cwiseAbs().maxCoeff() << " " << eta.tail(300).cwiseAbs().maxCoeff();
  EXPECT_GT(rms(steady.runs[0].record.motion(Mode::Roll)), 0.0);
  spec.speed_spread = 0.3;
  spec.track_spread = 10.0;
  const Experiment scattered = synthesized(spec, scatter_folder);
  EXPECT_GT(rms(scattered.runs[1].record.gauge("O") - scattered.runs[0].record.gauge("O")), 0.1 * rms(eta));
  EXPECT_DOUBLE_EQ(scattered.passing_ship->speed, 6.0);  // the nominal speed is stated
}

// ---- The synthesis file ----

std::string synthesis_toml() {
  return "name = \"fpso-from-file\"\n"
         "[model]\n"
         "tables = \"" + testing::kFpsoTables.string() + "\"\n"
         "water_depth_m = \"infinite\"\n"
         "density_kg_m3 = 1025.0\n"
         "gravity_m_s2 = 9.80665\n"
         "mass_kg = 9.2e7\n"
         "cog_m = [0.0, 0.0, -1.0]\n"
         "gyration_radii_m = [16.3, 54.0, 54.0]\n"
         "[[gauges]]\n"
         "name = \"S1\"\n"
         "x_m = 0.0\n"
         "y_m = -80.0\n"
         "[waves]\n"
         "kind = \"spectrum\"\n"
         "heading_deg = 150.0\n"
         "significant_height_m = 3.0\n"
         "peak_period_s = 11.0\n"
         "component_count = 60\n"
         "[[effects]]\n"
         "cause = \"viscous_roll_damping\"\n"
         "b44_quadratic = 2.0e10\n"
         "[noise]\n"
         "motion_fraction = 0.02\n"
         "[output]\n"
         "folder = \"out\"\n"
         "repeats = 1\n"
         "duration_s = 100.0\n"
         "sample_rate_hz = 2.0\n"
         "seed = 4\n";
}

class SynthesisFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() / ("hydrobem_synthesis_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path write(const std::string& text) const {
    std::ofstream(root_ / "spec.toml") << text;
    return root_ / "spec.toml";
  }
  std::filesystem::path root_;
};

TEST_F(SynthesisFileTest, ReadsEverySectionAndWritesTheExperimentItDescribes) {
  const SynthesisFile file = read_synthesis_file(write(synthesis_toml()));
  const SynthesisSpec& spec = file.spec;
  EXPECT_EQ(spec.name, "fpso-from-file");
  EXPECT_EQ(file.output_folder, (root_ / "out").lexically_normal());
  EXPECT_TRUE(std::isinf(spec.depth));
  EXPECT_DOUBLE_EQ(spec.ship.mass.mass, 9.2e7);
  EXPECT_DOUBLE_EQ(spec.waves.spectrum.peak_period, 11.0);
  EXPECT_EQ(spec.waves.spectrum.component_count, 60);
  ASSERT_EQ(spec.hidden.size(), 1u);
  EXPECT_EQ(spec.hidden[0].cause, Cause::ViscousRollDamping);
  EXPECT_DOUBLE_EQ(spec.hidden[0].parameter("b44_quadratic"), 2.0e10);
  EXPECT_DOUBLE_EQ(spec.noise.motion_fraction, 0.02);
  EXPECT_EQ(spec.seed, 4u);
  synthesize_experiment(file);
  const Experiment e = load_experiment(file.output_folder);
  EXPECT_EQ(e.runs.size(), 1u);
  EXPECT_EQ(e.runs[0].record.samples, 201u);

  // An error found while synthesizing is located at its key in the file.
  SynthesisFile turned = file;
  turned.spec.waves.spectrum.heading_deg = 200.0;  // outside the table's 0 .. 180 deg
  const InputError error = testing::input_error_of([&] { synthesize_experiment(turned); });
  EXPECT_EQ(error.file(), file.source.string());
  EXPECT_EQ(error.field(), "waves.heading_deg");
  EXPECT_EQ(error.line(), 16);
}

TEST_F(SynthesisFileTest, RefusesUnknownKeysAndBadValuesNamingFileLineAndKey) {
  std::string text = synthesis_toml();
  text.replace(text.find("peak_period_s = 11.0"), 20, "peak_period_s = -1.0");
  InputError error = testing::input_error_of([&] { read_synthesis_file(write(text)); });
  EXPECT_EQ(error.field(), "waves.peak_period_s");
  EXPECT_EQ(error.line(), 18);
  EXPECT_EQ(error.file(), (root_ / "spec.toml").string());

  text = synthesis_toml();
  text.replace(text.find("b44_quadratic"), 13, "b44_quadratik");
  error = testing::input_error_of([&] { read_synthesis_file(write(text)); });
  EXPECT_EQ(error.field(), "effects.b44_quadratik");
  EXPECT_NE(error.message().find("b44_quadratic"), std::string::npos) << error.message();

  text = synthesis_toml() + "[outputs]\nfolder = \"x\"\n";
  EXPECT_EQ(testing::input_error_of([&] { read_synthesis_file(write(text)); }).field(), "outputs");

  text = synthesis_toml();
  text.replace(text.find("cause = \"viscous_roll_damping\""), 30, "cause = \"viscous_yaw_damping\"");
  EXPECT_EQ(testing::input_error_of([&] { read_synthesis_file(write(text)); }).field(), "effects.cause");
}

}  // namespace
}  // namespace hydrobem::diagnosis
