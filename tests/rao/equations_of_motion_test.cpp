// Equations of motion on one-mode systems worked by hand: the linear solve with external damping
// and stiffness, and the equivalent linearisation of quadratic damping (closed form at resonance).
#include "rao/equations_of_motion.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

constexpr double kSolveTolerance = 1e-12;  // relative: one 1x1 complex division
constexpr double kLinearisationTolerance = 1e-8;  // relative, from the 1e-10 fixed-point stop

// One heave-like mode: m = 2e5 kg, A = 5e4 kg, B = b, C = 2.5e5 N/m at omega = 1 rad/s, so the
// undamped resonance -omega^2 (m + A) + C = 0 falls exactly on this frequency.
HydroDatabase one_mode(double b, std::complex<double> x) {
  HydroDatabase db;
  db.modes = 1;
  db.omega = {1.0};
  db.heading_deg = {0.0};
  db.added_mass = {Eigen::MatrixXd::Constant(1, 1, 5e4)};
  db.damping = {Eigen::MatrixXd::Constant(1, 1, b)};
  db.excitation = {Eigen::MatrixXcd::Constant(1, 1, x)};
  db.restoring = Eigen::MatrixXd::Constant(1, 1, 2.5e5);
  return db;
}

MotionModel model_with_mass(double m) {
  MotionModel model;
  model.mass = Eigen::MatrixXd::Constant(1, 1, m);
  return model;
}

TEST(EquationsOfMotion, LinearResponseAddsExternalDampingAndStiffness) {
  const std::complex<double> x(3e4, -1e4);
  const HydroDatabase db = one_mode(1e4, x);
  MotionModel model = model_with_mass(2e5);
  model.external_damping = Eigen::MatrixXd::Constant(1, 1, 2e4);
  model.external_stiffness = Eigen::MatrixXd::Constant(1, 1, 5e4);
  const std::complex<double> z(-1.0 * (2e5 + 5e4) + 2.5e5 + 5e4, 1.0 * (1e4 + 2e4));
  const std::complex<double> expected = x / z;
  const std::complex<double> xi = solve_rao(db, 0, model)(0, 0);
  EXPECT_NEAR(std::abs(xi - expected), 0.0, kSolveTolerance * std::abs(expected));
}

TEST(EquationsOfMotion, QuadraticDampingAtUndampedResonanceMatchesTheClosedForm) {
  // At resonance with no linear damping, xi = X / (i omega B_eq) and B_eq = 8/(3 pi) omega a
  // |xi| Bq, so |xi|^2 = 3 pi |X| / (8 omega^2 a Bq) and arg xi = arg X - 90 deg.
  const std::complex<double> x(4e4, 3e4);  // |X| = 5e4 N/m
  const HydroDatabase db = one_mode(0.0, x);
  MotionModel model = model_with_mass(2e5);
  model.quadratic_damping = Eigen::VectorXd::Constant(1, 1e5);
  model.wave_amplitude = 2.0;
  const RaoAtFrequency result = solve_rao_with_report(db, 0, model);
  const double expected = std::sqrt(3.0 * std::numbers::pi * 5e4 / (8.0 * 1.0 * 2.0 * 1e5));
  const std::complex<double> xi = result.rao(0, 0);
  EXPECT_NEAR(std::abs(xi), expected, kLinearisationTolerance * expected);
  EXPECT_NEAR(std::arg(xi / x), -std::numbers::pi / 2.0, kLinearisationTolerance);
  ASSERT_EQ(result.headings.size(), 1u);
  EXPECT_TRUE(result.headings[0].converged);
  EXPECT_GT(result.headings[0].iterations, 1);
  EXPECT_NEAR(result.headings[0].equivalent_damping(0),
              8.0 / (3.0 * std::numbers::pi) * 2.0 * expected * 1e5, 1e-6 * 1e5);
}

TEST(EquationsOfMotion, LinearisedResponseSatisfiesItsOwnEquationOffResonance) {
  const std::complex<double> x(2e4, 0.0);
  const HydroDatabase db = one_mode(5e3, x);
  MotionModel model = model_with_mass(1.5e5);  // off resonance: C - omega^2 (m + A) = 5e4
  model.quadratic_damping = Eigen::VectorXd::Constant(1, 3e5);
  const std::complex<double> xi = solve_rao(db, 0, model)(0, 0);
  const double beq = 8.0 / (3.0 * std::numbers::pi) * 1.0 * 1.0 * std::abs(xi) * 3e5;
  const std::complex<double> residual =
      std::complex<double>(-(1.5e5 + 5e4) + 2.5e5, 5e3 + beq) * xi - x;
  EXPECT_NEAR(std::abs(residual), 0.0, kLinearisationTolerance * std::abs(x));
}

TEST(EquationsOfMotion, UnconvergedLinearisationIsAnErrorAndASweepRecordsIt) {
  HydroDatabase db = one_mode(0.0, {5e4, 0.0});
  MotionModel model = model_with_mass(2e5);
  model.quadratic_damping = Eigen::VectorXd::Constant(1, 1e5);
  model.linearisation.max_iterations = 2;
  EXPECT_THROW(solve_rao(db, 0, model), NumericalError);
  const RaoSweepSummary summary = compute_raos(db, model);
  ASSERT_EQ(summary.failures.size(), 1u);
  EXPECT_FALSE(summary.all_converged());
  EXPECT_TRUE(std::isnan(db.rao[0](0, 0).real()));
}

TEST(EquationsOfMotion, SingularSystemIsANumericalErrorNamingOmega) {
  const HydroDatabase db = one_mode(0.0, {1.0, 0.0});
  try {
    solve_rao(db, 0, model_with_mass(2e5));  // undamped resonance, no quadratic damping
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("omega = 1"), std::string::npos) << e.what();
  }
}

TEST(EquationsOfMotion, AFrequencyThatFailsAsAWholeIsReportedForEveryHeadingNotANanOne) {
  HydroDatabase db = one_mode(0.0, {1.0, 0.0});
  db.heading_deg = {0.0, 30.0};
  db.excitation = {Eigen::MatrixXcd::Constant(1, 2, 1.0)};
  const RaoSweepSummary summary = compute_raos(db, model_with_mass(2e5));  // singular at resonance
  ASSERT_EQ(summary.failures.size(), 1u);
  EXPECT_FALSE(summary.failures[0].heading_deg.has_value());
  const std::string text = summary.failures[0].describe();
  EXPECT_NE(text.find("omega = 1 rad/s, every heading: "), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  // A failure at one heading names it.
  const RaoFailure one{0.5, 30.0, "linearisation not converged"};
  EXPECT_EQ(one.describe(), "omega = 0.5 rad/s, heading 30 deg: linearisation not converged");
}

TEST(EquationsOfMotion, ModelOfTheWrongSizeIsAnInputErrorNamingTheField) {
  const HydroDatabase db = one_mode(0.0, {1.0, 0.0});
  MotionModel model = model_with_mass(2e5);
  model.external_damping = Eigen::MatrixXd::Zero(6, 6);
  try {
    solve_rao(db, 0, model);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "external_damping");
  }
}

}  // namespace
}  // namespace hydrobem::rao
