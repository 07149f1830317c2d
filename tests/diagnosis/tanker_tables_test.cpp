// The tanker of tests/data/tanker (our solver's tables, README.md there): the properties its
// README states, checked on the committed files, and the exact synthesizer's RAO on them against
// rao/equations_of_motion.hpp (the solver's own RAO path) with the same mass.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rao/equations_of_motion.hpp"
#include "tests/diagnosis/exact_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::Ship;

// The free ship's roll resonance in beam seas (roll coupled with sway and yaw), by a scan of
// the roll RAO at 1e-4 rad/s, and its half-power width as a damping ratio (w2 - w1) / (2 w_r).
struct Resonance {
  double omega = 0.0, peak = 0.0, damping_ratio = 0.0;
};
Resonance roll_resonance(const TableInterpolation& table, const RigidBody& body) {
  const auto roll = [&](double w) { return std::abs(exact_rao(table, body, w, 90.0)[3]); };
  Resonance r;
  for (double w = 0.3; w < 0.8; w += 1e-4)
    if (roll(w) > r.peak) r.peak = roll(w), r.omega = w;
  double low = r.omega, high = r.omega;
  while (roll(low) > r.peak / std::sqrt(2.0)) low -= 1e-5;
  while (roll(high) > r.peak / std::sqrt(2.0)) high += 1e-5;
  r.damping_ratio = (high - low) / (2.0 * r.omega);
  return r;
}

TEST(TankerTables, HaveTheStatedGridGmAndASharpLightlyDampedRollResonance) {
  const rao::HydroDatabase& db = testing::table_of(Ship::Tanker);
  EXPECT_EQ(db.omega.size(), 49u);
  EXPECT_NEAR(db.omega.front(), 0.2, 1e-6);
  EXPECT_NEAR(db.omega.back(), 1.4, 1e-6);
  EXPECT_EQ(db.heading_deg.size(), 37u);
  EXPECT_TRUE(db.added_mass_zero.has_value());
  const TableInterpolation table(db, testing::kTankerTables.string());
  RigidBody body;
  body.mass = mass_matrix(testing::stated_mass(Ship::Tanker));
  body.restoring = db.restoring->topLeftCorner(6, 6);
  // GM = C44 / (m g) (the .hst holds rho g V GM for the COG of the run file).
  EXPECT_NEAR(body.restoring(3, 3) / (testing::kTankerMass * testing::kG), 3.00, 0.01);
  // README: the roll resonance at 12.7 s, 0.24 % of critical from the radiation alone, 1.3 %
  // with the detection tests' stated 1 % (kTankerRollDamping); 85 wave slopes at its peak.
  const Resonance free = roll_resonance(table, body);
  EXPECT_NEAR(2.0 * std::numbers::pi / free.omega, 12.7, 0.1);
  EXPECT_GT(free.damping_ratio, 0.001);
  EXPECT_LT(free.damping_ratio, 0.005);
  EXPECT_GT(free.peak / (free.omega * free.omega / testing::kG), 50.0);
  body.linear_damping[3] = testing::kTankerRollDamping;
  EXPECT_NEAR(roll_resonance(table, body).damping_ratio, 0.013, 0.002);
  for (std::size_t k = 0; k < db.omega.size(); ++k)
    for (int i = 0; i < 6; ++i) EXPECT_GE(db.damping[k](i, i), 0.0) << "B" << i + 1 << i + 1 << " at " << db.omega[k];
}

TEST(TankerTables, ExactRaoEqualsTheSolversEquationOfMotion) {
  rao::HydroDatabase db = testing::table_of(Ship::Tanker);
  const TableInterpolation table(db, testing::kTankerTables.string());
  rao::MotionModel model;
  model.mass = mass_matrix(testing::stated_mass(Ship::Tanker));
  RigidBody body;
  body.mass = model.mass;
  body.restoring = db.restoring->topLeftCorner(6, 6);
  ASSERT_TRUE(rao::compute_raos(db, model).all_converged());
  for (int j = 0; j < 6; ++j) {
    double peak = 0.0, worst = 0.0;
    for (const auto& xi : db.rao) peak = std::max(peak, xi.row(j).cwiseAbs().maxCoeff());
    for (std::size_t k = 0; k < db.omega.size(); ++k)
      for (std::size_t h = 0; h < db.heading_deg.size(); ++h)
        worst = std::max(worst, std::abs(exact_rao(table, body, db.omega[k], db.heading_deg[h])[j] - db.rao[k](j, static_cast<Eigen::Index>(h))) / peak);
    EXPECT_LT(worst, 1e-9) << "mode " << j + 1;
  }
}

}  // namespace
}  // namespace hydrobem::diagnosis
