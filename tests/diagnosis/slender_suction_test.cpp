// The exact synthesizer's passing-ship suction (diagnosis/slender_suction.hpp) against the
// slender-body theory's identities: the far-field limit of the sway force, the symmetries of
// fore-aft symmetric hulls, the sign (attraction abeam), the U^2 scaling, and the bottom's images
// (finite depth pulls harder than deep water); and beside wake/suction_force.hpp (the
// diagnosis's model, the same theory on Wigley-family hulls), what a hidden gain of 1 looks like.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "diagnosis/slender_suction.hpp"
#include "wake/hull_form.hpp"
#include "wake/suction_force.hpp"

namespace hydrobem::diagnosis {
namespace {

constexpr double kRho = 1025.0;
const SlenderHull kPassing{250.0, 0.6 * 250.0 * 40.0 * 12.0}, kAtRest{200.0, 0.85 * 200.0 * 44.0 * 12.0};

// F_y(abeam) -> 3 rho U^2 V1 V2 / (2 pi eta^4) for eta >> L (two integrations by parts of the
// double integral, then the Taylor expansion of eta / r^3 about x = x_1): within 1 % at eta = 40 L
// (the next term is O((L / eta)^2) ~ 1e-3).
TEST(SlenderSuction, SwayForceFarFromTheTrackTendsToThePointSourceLimit) {
  const SlenderSuction model(kPassing, kAtRest, kRho, std::numeric_limits<double>::infinity());
  const double eta = 40.0 * kPassing.length, u = 10.0;
  const double limit = 3.0 * kRho * u * u * kPassing.volume * kAtRest.volume / (2.0 * std::numbers::pi * std::pow(eta, 4));
  EXPECT_NEAR(model.at(0.0, eta, u).sway, limit, 0.01 * limit);
  EXPECT_NEAR(model.at(0.0, -eta, -u).sway, -limit, 0.01 * limit);  // the other side, the other way
}

// Fore-aft symmetric hulls: F_y even in the stagger, F_x and N_z odd; attraction toward the track
// abeam (F_y has the sign of eta); every component scales as U^2.
TEST(SlenderSuction, SymmetricHullsGiveAnEvenSwayPulseAnOddSurgeAndYawAndAttractAbeam) {
  const SlenderSuction model(kPassing, kAtRest, kRho, std::numeric_limits<double>::infinity());
  const double eta = -300.0, u = 12.0;
  const SuctionLoad abeam = model.at(0.0, eta, u);
  EXPECT_LT(abeam.sway, 0.0);  // track at y < 0: pulled toward -y
  EXPECT_NEAR(abeam.surge, 0.0, 1e-9 * std::abs(abeam.sway));
  EXPECT_NEAR(abeam.yaw, 0.0, 1e-9 * std::abs(abeam.sway) * kAtRest.length);
  for (double stagger : {50.0, 150.0, 400.0}) {
    const SuctionLoad ahead = model.at(stagger, eta, u), behind = model.at(-stagger, eta, u);
    EXPECT_NEAR(ahead.sway, behind.sway, 1e-9 * std::abs(abeam.sway));
    EXPECT_NEAR(ahead.surge, -behind.surge, 1e-9 * std::abs(abeam.sway));
    EXPECT_NEAR(ahead.yaw, -behind.yaw, 1e-9 * std::abs(abeam.sway) * kAtRest.length);
    EXPECT_GT(std::abs(ahead.surge), 1e-3 * std::abs(abeam.sway));
    const SuctionLoad faster = model.at(stagger, eta, 2.0 * u);
    EXPECT_NEAR(faster.sway, 4.0 * ahead.sway, 1e-9 * std::abs(abeam.sway));
  }
}

// The pulse carries no net sway impulse: int F_y d(stagger) = 0 (int S_1' = 0). Checked by the
// trapezoidal rule over +-40 L at 1 m.
TEST(SlenderSuction, SwayPulseHasNoNetImpulse) {
  const SlenderSuction model(kPassing, kAtRest, kRho, std::numeric_limits<double>::infinity());
  double sum = 0.0, peak = 0.0;
  for (double s = -10000.0; s <= 10000.0; s += 1.0) {
    const double f = model.at(s, -300.0, 12.0).sway;
    sum += f;
    peak = std::max(peak, std::abs(f));
  }
  EXPECT_LT(std::abs(sum), 1e-3 * peak * kPassing.length);
}

// A bottom (images at +-2 n h) strengthens the pulse; at a depth far below both hulls it is the
// deep-water one.
TEST(SlenderSuction, FiniteDepthPullsHarderAndDeepWaterIsItsLimit) {
  const double inf = std::numeric_limits<double>::infinity();
  const double deep = SlenderSuction(kPassing, kAtRest, kRho, inf).at(0.0, -300.0, 12.0).sway;
  const double shallow = SlenderSuction(kPassing, kAtRest, kRho, 30.0).at(0.0, -300.0, 12.0).sway;
  const double far = SlenderSuction(kPassing, kAtRest, kRho, 1e5).at(0.0, -300.0, 12.0).sway;
  EXPECT_GT(std::abs(shallow), 2.0 * std::abs(deep));
  EXPECT_NEAR(far, deep, 1e-6 * std::abs(deep));
}

// The same theory, other hull forms: wake/suction_force.hpp's Wigley-family hulls (the passing
// one Cb 4/9, the FPSO's block coefficient from its mass, 0.85) against this file's parabolic
// area curves of the same volumes, for the detection tests' passage (250 m at 12 m/s, 300 m off).
// Measured: sway within 6 % (abeam -29.1 kN here, -27.6 kN there), surge within 7 % where it is
// large (stagger 100-200 m); the yaw moment about 30 % smaller here (the fuller Wigley-family
// ends put more area slope far from midship). So a gain fitted with the diagnosis's model to
// this synthesizer's suction of gain 1 is about 1.05 in sway and 0.7 in yaw: near 1, not 1.
TEST(SlenderSuction, AgreesWithTheWakeFoldersSuctionInSwayAndSurgeForOtherHullForms) {
  const double inf = std::numeric_limits<double>::infinity(), mass = kRho * kAtRest.volume;
  const SlenderSuction ours(SlenderHull{250.0, 4.0 / 9.0 * 250.0 * 40.0 * 12.0}, kAtRest, kRho, inf);
  const wake::SuctionModel theirs(wake::hull_from_block_coefficient(250.0, 40.0, 12.0, 4.0 / 9.0),
                                  wake::hull_from_block_coefficient(200.0, 44.0, 12.0, wake::block_coefficient_from_mass(mass, kRho, 200.0, 44.0, 12.0)),
                                  kRho, inf);
  const double abeam = std::abs(theirs.at(0.0, -300.0, 12.0).sway);
  for (double stagger : {0.0, 100.0, 200.0, 400.0}) {
    const SuctionLoad a = ours.at(stagger, -300.0, 12.0);
    const wake::SuctionForce b = theirs.at(stagger, -300.0, 12.0);
    EXPECT_NEAR(a.sway, b.sway, 0.1 * abeam) << stagger;
    EXPECT_NEAR(a.surge, b.surge, 0.1 * abeam) << stagger;
    EXPECT_NEAR(a.yaw, b.yaw, 0.4 * std::max(std::abs(b.yaw), 0.01 * abeam * kAtRest.length)) << stagger;
  }
}

}  // namespace
}  // namespace hydrobem::diagnosis
