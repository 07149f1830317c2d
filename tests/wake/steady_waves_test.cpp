// The dispersion relation of steady ship waves and the wedge they fill (wake/steady_waves.hpp).
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "wake/steady_waves.hpp"

namespace hydrobem::wake {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deep = std::numeric_limits<double>::infinity();
constexpr double g = 9.81;
constexpr double root_tolerance = 1e-12;  // relative: the Newton iterations run to round-off

TEST(SteadyWaves, DeepWaterWaveNumberIsKelvinsSecantSquaredLaw) {
  const double speed = 0.8;
  for (double theta_deg : {0.0, 20.0, 35.26, 60.0, 80.0}) {
    const double theta = theta_deg * pi / 180.0;
    const double expected = g / (speed * speed * std::cos(theta) * std::cos(theta));
    EXPECT_NEAR(steady_wave_number(theta, speed, g, deep), expected, root_tolerance * expected) << theta_deg;
  }
}

TEST(SteadyWaves, FiniteDepthWaveKeepsStationWithTheShip) {
  const double speed = 0.8, depth = 0.12;  // F_h = 0.74
  for (double theta_deg : {0.0, 30.0, 70.0}) {
    const double theta = theta_deg * pi / 180.0;
    const double k = steady_wave_number(theta, speed, g, depth);
    const double omega = k * speed * std::cos(theta);  // its frequency in the earth frame
    EXPECT_NEAR(omega * omega, g * k * std::tanh(k * depth), root_tolerance * omega * omega) << theta_deg;
    EXPECT_LT(k, steady_wave_number(theta, speed, g, deep)) << "shallow water lengthens the steady waves";
  }
}

TEST(SteadyWaves, AngleOfAFrequencyInvertsTheEarthFrameFrequency) {
  const double speed = 0.8;
  for (double depth : {deep, 0.2}) {
    for (double theta_deg : {5.0, 35.0, 75.0}) {
      const double theta = theta_deg * pi / 180.0;
      const double omega = steady_wave_number(theta, speed, g, depth) * speed * std::cos(theta);
      EXPECT_NEAR(steady_wave_angle(omega, speed, g, depth), theta, 1e-9);
    }
  }
  EXPECT_THROW(steady_wave_angle(0.9 * g / speed, speed, g, deep), InputError);  // below g / U
}

TEST(SteadyWaves, DeepWaterWedgeIsKelvinsNineteenPointFourSevenDegrees) {
  EXPECT_NEAR(wedge_half_angle(0.0) * 180.0 / pi, 19.4712, 1e-4);
  // The finite-depth maximisation tends to the same angle as F_h -> 0.
  EXPECT_NEAR(wedge_half_angle(0.05), std::asin(1.0 / 3.0), 1e-6);
}

TEST(SteadyWaves, WedgeWidensTowardNinetyDegreesAsTheDepthFroudeNumberApproachesOne) {
  double previous = wedge_half_angle(0.0);
  for (double froude : {0.5, 0.7, 0.9, 0.99}) {
    const double angle = wedge_half_angle(froude);
    EXPECT_GE(angle, previous) << froude;
    previous = angle;
  }
  EXPECT_GT(wedge_half_angle(0.99) * 180.0 / pi, 60.0);
  EXPECT_THROW(wedge_half_angle(1.0), InputError);
}

TEST(SteadyWaves, SupercriticalSpeedHasNoTransverseWave) {
  const double depth = 0.05, speed = 1.1 * std::sqrt(g * depth);
  EXPECT_THROW(steady_wave_number(0.0, speed, g, depth), InputError);
  // Divergent waves with F_h cos(theta) < 1 still exist.
  EXPECT_GT(steady_wave_number(60.0 * pi / 180.0, speed, g, depth), 0.0);
}

}  // namespace
}  // namespace hydrobem::wake
