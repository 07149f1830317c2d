// The slender-body suction of a passing ship (wake/suction_force.hpp): symmetries in time about
// the abeam instant, scaling with U^2, the far-offset law, and the bottom images.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "wake/suction_force.hpp"

namespace hydrobem::wake {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deep = std::numeric_limits<double>::infinity();
constexpr double rho = 1000.0;
constexpr double symmetry_tolerance = 1e-12;  // relative to the peak: round-off of the same sums

const HullForm aurora = hull_from_block_coefficient(2.59, 0.43, 0.105, 0.72);
const HullForm esso_osaka = hull_from_block_coefficient(3.45, 0.54, 0.1385, 0.83);

TEST(SuctionForce, SwayIsEvenAndSurgeAndYawOddAboutTheAbeamInstant) {
  const SuctionModel model(aurora, esso_osaka, rho, 0.82);
  const double peak = std::abs(model.at(0.0, 1.055, 0.8).sway);
  for (double stagger : {0.5, 1.7, 3.0, 6.0}) {
    const SuctionForce ahead = model.at(stagger, 1.055, 0.8), behind = model.at(-stagger, 1.055, 0.8);
    EXPECT_NEAR(ahead.sway, behind.sway, symmetry_tolerance * peak) << stagger;
    EXPECT_NEAR(ahead.surge, -behind.surge, symmetry_tolerance * peak) << stagger;
    EXPECT_NEAR(ahead.yaw, -behind.yaw, symmetry_tolerance * peak * esso_osaka.length) << stagger;
  }
  EXPECT_NEAR(model.at(0.0, 1.055, 0.8).surge, 0.0, symmetry_tolerance * peak);
  EXPECT_NEAR(model.at(0.0, 1.055, 0.8).yaw, 0.0, symmetry_tolerance * peak * esso_osaka.length);
}

TEST(SuctionForce, AbeamShipIsPulledTowardThePassingShip) {
  const SuctionModel model(aurora, esso_osaka, rho, deep);
  EXPECT_GT(model.at(0.0, 1.055, 0.8).sway, 0.0);
  EXPECT_LT(model.at(0.0, -1.055, 0.8).sway, 0.0);
}

TEST(SuctionForce, ScalesWithTheSquareOfTheSpeed) {
  const SuctionModel model(aurora, esso_osaka, rho, 0.82);
  const SuctionForce slow = model.at(1.2, 1.055, 0.4), fast = model.at(1.2, 1.055, 1.2);
  EXPECT_NEAR(fast.sway / slow.sway, 9.0, 1e-12);
  EXPECT_NEAR(fast.surge / slow.surge, 9.0, 1e-12);
  EXPECT_NEAR(fast.yaw / slow.yaw, 9.0, 1e-12);
}

TEST(SuctionForce, AbeamSwayDecaysAsTheInverseFourthPowerOfTheOffset) {
  // Far off (eta >> L) the double integral tends to -K''(0) (int x S1')(int x S2') with
  // K = eta / (x^2 + eta^2)^{3/2}: F_y -> 3 rho U^2 V1 V2 / (2 pi eta^4); the next term is
  // O((L / eta)^2), 0.3 % at eta = 20 L.
  const SuctionModel model(aurora, esso_osaka, rho, deep);
  const double u = 0.8;
  for (double eta : {20.0 * esso_osaka.length, 40.0 * esso_osaka.length}) {
    const double law = 3.0 * rho * u * u * aurora.volume() * esso_osaka.volume() / (2.0 * pi * std::pow(eta, 4));
    EXPECT_NEAR(model.at(0.0, eta, u).sway, law, 0.005 * law) << eta;
  }
  const double near = model.at(0.0, 2.0, u).sway, far = model.at(0.0, 4.0, u).sway;
  EXPECT_GT(near / far, 4.0) << "decays faster than 1/eta^2 already at a ship length";
}

TEST(SuctionForce, YawMomentFarOffDecaysAsTheFifthPowerOfTheOffsetAtAFixedBearing) {
  // Far off, expand K(u) = eta / (u^2 + eta^2)^{3/2} in the moment integral about u = -stagger
  // in powers of (x - s) (x1 = stagger + s). With both hulls fore-aft symmetric and closed,
  // int S1' = 0, int (S2 + x S2') = 0 and int x S2 = 0 remove the terms up to second order (and
  // the fourth); the third leaves N_z -> (rho U^2 / 2 pi) V1 I2 K'''(stagger) with
  // I2 = int x^2 S2 dx and K'''(u) = eta^-5 f'''(u / eta), f'''(v) = 15 v (3 - 4 v^2) (1 + v^2)^{-9/2}
  // (f = (1 + v^2)^{-3/2}): at a fixed bearing stagger / eta the yaw moment falls as eta^-5. The
  // next term is O((L / eta)^2) smaller, as in the sway law above: 0.2 % at 20 L, 0.05 % at 40 L.
  const SuctionModel model(aurora, esso_osaka, rho, deep);
  const double u = 0.8, p = esso_osaka.waterline_exponent, q = esso_osaka.section_exponent;
  // S2 = B T q / (q + 1) [1 - |2x / L|^p]: int x^2 S2 dx = B T q / (q + 1) L^3 p / (12 (p + 3)).
  const double second_moment = esso_osaka.beam * esso_osaka.draft * q / (q + 1.0) * std::pow(esso_osaka.length, 3) * p / (12.0 * (p + 3.0));
  const auto f3 = [](double v) { return 15.0 * v * (3.0 - 4.0 * v * v) * std::pow(1.0 + v * v, -4.5); };
  for (double eta : {20.0 * esso_osaka.length, 40.0 * esso_osaka.length})
    for (double bearing : {-0.5, 0.3}) {
      const double law = rho * u * u / (2.0 * pi) * aurora.volume() * second_moment * std::pow(eta, -5) * f3(bearing);
      EXPECT_NEAR(model.at(bearing * eta, eta, u).yaw, law, 0.005 * std::abs(law)) << eta << " " << bearing;
    }
}

TEST(SuctionForce, BottomImagesAmplifyTheForceAndVanishInDeepWater) {
  const SuctionModel deep_model(aurora, esso_osaka, rho, deep);
  const SuctionModel tank(aurora, esso_osaka, rho, 0.82), shallow(aurora, esso_osaka, rho, 0.2);
  const SuctionModel very_deep(aurora, esso_osaka, rho, 200.0);
  const double reference = deep_model.at(0.0, 1.055, 0.8).sway;
  EXPECT_GT(tank.at(0.0, 1.055, 0.8).sway, reference);
  EXPECT_GT(shallow.at(0.0, 1.055, 0.8).sway, tank.at(0.0, 1.055, 0.8).sway);
  EXPECT_NEAR(very_deep.at(0.0, 1.055, 0.8).sway, reference, 1e-6 * reference);
}

TEST(SuctionForce, SeriesFollowsTheMidshipAlongAParallelTrack) {
  const SuctionModel model(aurora, esso_osaka, rho, 0.82);
  const PassingTrack track{0.8, 180.0, 0.0, 1.055, 10.0};
  const TimeGrid grid{6.0, 1.0, 9};
  const std::vector<SuctionForce> series = suction_series(model, track, grid);
  for (int i = 0; i < grid.count; ++i) {
    const double stagger = -0.8 * (grid.time(i) - 10.0);
    const double expected = model.at(stagger, 1.055, 0.8).sway;
    EXPECT_NEAR(series[i].sway, expected, 1e-12 * std::abs(expected));
  }
  EXPECT_THROW(suction_series(model, PassingTrack{0.8, 90.0, 0.0, 1.055, 10.0}, grid), InputError);
}

TEST(SuctionForce, RejectsOverlappingHulls) {
  const SuctionModel model(aurora, esso_osaka, rho, deep);
  EXPECT_THROW(model.at(0.0, 0.4, 0.8), InputError);  // half-beams 0.215 + 0.27 m
}

}  // namespace
}  // namespace hydrobem::wake
