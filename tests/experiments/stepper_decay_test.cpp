// Free decay of the time-domain stepper (timedomain/, with its passive state-space radiation model
// or the direct convolution of K(t)) against the natural period and damping ratio the tables imply
// (timedomain/natural_modes.hpp), measured on the stepper's record by the decay analysis of the
// experiments (experiments/decay_analysis.hpp: whole-record fit of a linear oscillator after the
// first cycle), on the shared WAMIT tables of tests/data/wamit.
//
// With the defaults of `simulate` (the automatic choice of the radiation model, asserted).
// Lightly damped modes (zeta < 0.02: FPSO and tanker roll, cylinder heave, semi heave and pitch) are held against the root of
// det(C - w^2 (M + A(w))) = 0 and the modal B(w_n): period within 0.5 %, damping ratio within 10 %
// (the semi's 15 %, below).
// Heavily damped ones (ship heave and pitch, zeta ~ 0.1) decay at the first-order root of the
// impedance continued off the real axis (natural_modes.hpp, decay_root): the undamped root is 3-5 %
// too long for the FPSO's heave and pitch and B(w_n) 10-25 % off there, the continued root 0.2-2.2 %
// and 1-10 % (measured 23 Dec 2026); tolerances 3 % and 15 % (the rest is of second order in the
// damping's frequency dependence, and the decay is not exactly that of one oscillator).
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "experiments/decay_analysis.hpp"
#include "rao/rigid_body_mass.hpp"
#include "rao/wamit_reader.hpp"
#include "timedomain/cummins_stepper.hpp"
#include "timedomain/natural_modes.hpp"
#include "timedomain/radiation_model_choice.hpp"

namespace hydrobem {
namespace {

const std::filesystem::path kData = HYDROBEM_TEST_DATA;

struct DecayCase {
  const char* name;
  const char* prefix;
  double rho, mass, zg;
  Eigen::Vector3d radii;  // m, of gyration about the origin (WAMIT's XPRDCT, rao/rigid_body_mass.hpp)
  bool hst_at_vcg_zero;   // the table's .hst was made with VCG = 0 (then -m g z_g is added to C44, C55)
  int mode;               // 2 heave, 3 roll, 4 pitch
  double release;         // initial amplitude of the leading mode (m or rad)
  double periods;         // length of the run in natural periods
  double period_tolerance;   // relative
  double damping_tolerance;  // relative, of the damping ratio
  bool heavily_damped;       // compared with the continued root, else with w_n and B(w_n)
  timedomain::RadiationModelKind chosen;  // the model the automatic choice takes for this body
  double g = 9.81;           // m/s^2, of the tables' non-dimensionalisation
};

class StepperDecay : public ::testing::TestWithParam<DecayCase> {};

TEST_P(StepperDecay, GivesTheNaturalPeriodAndDampingTheTablesImply) {
  const DecayCase& dc = GetParam();
  const rao::HydroDatabase table = rao::read_wamit_tables(kData / dc.prefix, {dc.rho, dc.g, 1.0});
  timedomain::BodyModel body;
  body.mass = rao::rigid_body_mass_matrix(dc.mass, Eigen::Vector3d(0.0, 0.0, dc.zg), Eigen::Matrix3d(dc.radii.asDiagonal()));
  body.restoring = table.restoring->topLeftCorner(6, 6);
  if (dc.hst_at_vcg_zero) {
    body.restoring(3, 3) -= dc.mass * dc.g * dc.zg;
    body.restoring(4, 4) -= dc.mass * dc.g * dc.zg;
  }
  const timedomain::RetardationFunctions memory = timedomain::compute_retardation(table, {});
  const timedomain::NaturalMode expected = timedomain::natural_mode(memory, body.mass, body.restoring, dc.mode);
  timedomain::StepperOptions options;
  options.time_step = expected.period / 100.0;
  // The defaults of `simulate`: the automatic choice of the radiation model for this body.
  timedomain::RadiationModels models;
  const timedomain::RadiationChoice choice =
      timedomain::choose_radiation_model(memory, timedomain::FitBody{body.mass, body.restoring, Eigen::MatrixXd::Zero(6, 6), table.excitation},
                                         timedomain::RadiationModelKind::Automatic, {}, options.time_step, models);
  EXPECT_EQ(choice.used, dc.chosen) << choice.reason;
  if (choice.used == timedomain::RadiationModelKind::Convolution) {
    body.convolution = models.convolution;
    body.added_mass_infinite = body.convolution.added_mass_infinite;
  } else {
    body.radiation = models.state_space;
    body.added_mass_infinite = body.radiation.added_mass_infinite;
  }
  options.duration = dc.periods * expected.period;
  options.initial_position = dc.release * expected.shape;  // released in the coupled mode shape
  const timedomain::SimulationResult result = timedomain::simulate(body, timedomain::ExternalForces{}, nullptr, options);
  Eigen::VectorXd signal(static_cast<Eigen::Index>(result.position.size()));
  for (std::size_t k = 0; k < result.position.size(); ++k) signal[static_cast<Eigen::Index>(k)] = result.position[k][dc.mode];

  experiments::DecayOptions analysis;
  analysis.quadratic = false;
  analysis.skip_cycles = 1;  // the release transient of the radiation memory
  analysis.min_half_swings = 4;
  analysis.end_amplitude_fraction = 0.05;
  const experiments::DecayAnalysis decay = experiments::analyse_decay(signal, options.time_step, 0.0, analysis);
  const double period = dc.heavily_damped ? 2.0 * std::numbers::pi / expected.decay_omega : expected.period;
  const double zeta = dc.heavily_damped ? expected.decay_damping_ratio : expected.damping_ratio;
  EXPECT_NEAR(decay.natural_period_fit.value / period, 1.0, dc.period_tolerance) << dc.name << ": " << decay.natural_period_fit.value << " s";
  EXPECT_NEAR(decay.damping_ratio_fit.value / zeta, 1.0, dc.damping_tolerance) << dc.name << ": " << decay.damping_ratio_fit.value;
}

constexpr auto kStateSpace = timedomain::RadiationModelKind::StateSpace;
constexpr auto kConvolution = timedomain::RadiationModelKind::Convolution;
INSTANTIATE_TEST_SUITE_P(
    Wamit, StepperDecay,
    ::testing::Values(
        // FPSO (tests/data/wamit/07), its .frc mass (rho V, VCG -1 m, radii 16.3, 54, 54 m; the .hst is for that VCG).
        DecayCase{"fpso_heave", "wamit/07_fpso_ship_higherorder_deep/fpso", 1025.0, 1025.0 * 97961.0, -1.0, {16.3, 54.0, 54.0}, false, 2, 1.0, 8.0, 0.03, 0.15, true, kStateSpace},
        DecayCase{"fpso_roll", "wamit/07_fpso_ship_higherorder_deep/fpso", 1025.0, 1025.0 * 97961.0, -1.0, {16.3, 54.0, 54.0}, false, 3, 0.1, 40.0, 0.005, 0.1, false, kStateSpace},
        DecayCase{"fpso_pitch", "wamit/07_fpso_ship_higherorder_deep/fpso", 1025.0, 1025.0 * 97961.0, -1.0, {16.3, 54.0, 54.0}, false, 4, 0.01, 8.0, 0.03, 0.15, true, kStateSpace},
        // R = 1 m hemisphere, mass rho V, COG 0.2 m down (zeta ~ 0.09).
        DecayCase{"hemisphere_heave", "wamit/01_hemisphere_R1_deep_quarter/sphere", 1025.0, 1025.0 * 2.07293, -0.2, {0.4, 0.4, 0.4}, true, 2, 0.1, 8.0, 0.03, 0.15, true, kConvolution},
        // The 0.35 m cylinder in 3 m of water, mass rho V, COG 0.4 m down (zeta ~ 0.016).
        DecayCase{"cylinder_heave", "wamit/03_cylinder_R0.35_T0.63_h3/cyl", 1000.0, 1000.0 * std::numbers::pi * 0.35 * 0.35 * 0.63, -0.4, {0.5, 0.5, 0.25}, true, 2, 0.05, 40.0, 0.005, 0.1, false, kStateSpace},
        // VolturnUS-S semi, mass rho V, COG 5 m down: zeta ~ 1e-4 from radiation alone, which the
        // state-space fit does not reach (its B at 0.3 rad/s is an absolute error of the fit, zeta
        // 0.0024 and 0.0013 measured, 15x the table's): the direct convolution, as `simulate`
        // chooses for this body (tests/timedomain/radiation_model_choice_test.cpp). B(w_n) is ~1e-3
        // of B's largest value here, the order of the kernel's truncation (63 s, the longest memory
        // the table's 0.05 rad/s step resolves): damping within 15 %.
        DecayCase{"semi_heave", "wamit/09_IEA15MW_VolturnUS-S_semi_h200/IEA-15-240-RWT-UMaineSemi", 1025.0, 1025.0 * 20206.0, -5.0, {30.0, 30.0, 35.0}, true, 2, 1.0, 30.0, 0.005, 0.15, false, kConvolution},
        DecayCase{"semi_pitch", "wamit/09_IEA15MW_VolturnUS-S_semi_h200/IEA-15-240-RWT-UMaineSemi", 1025.0, 1025.0 * 20206.0, -5.0, {30.0, 30.0, 35.0}, true, 4, 0.05, 30.0, 0.005, 0.15, false, kConvolution},
        // Our 246 m tanker (tests/data/tanker: mass rho V, COG 2.4 m down, its .hst for that COG):
        // roll at 12.7 s with 0.24 % of critical, heave at 9.5 s with 11 %.
        DecayCase{"tanker_roll", "tanker/tanker", 1025.0, 7.771011e7, -2.4, {9.6, 61.5, 61.5}, false, 3, 0.05, 40.0, 0.005, 0.1, false, kConvolution, 9.80665},
        DecayCase{"tanker_heave", "tanker/tanker", 1025.0, 7.771011e7, -2.4, {9.6, 61.5, 61.5}, false, 2, 1.0, 8.0, 0.03, 0.15, true, kConvolution, 9.80665}),
    [](const ::testing::TestParamInfo<DecayCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hydrobem
