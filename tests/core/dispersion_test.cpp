// The linear dispersion relation omega^2 = g k tanh(k h) (core/dispersion.hpp): the identity over
// kh from 1e-4 to 100, the deep- and shallow-water limits, zero frequency, and bad arguments.
#include "core/dispersion.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/core/input_error_of.hpp"

namespace hydrobem::core {
namespace {

constexpr double g = 9.80665;
constexpr double infinite_depth = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The Newton iteration runs to round-off: the residual of omega^2 = g k tanh(kh) is a few ulps.
constexpr double identity_tolerance = 1e-15;  // relative to omega^2
// The green function's frequencies and depths (the bound it asked of its own solver).
constexpr double machine_precision = 4e-16;

double relative_residual(double omega, double depth, double k) {
  return std::abs(g * k * std::tanh(k * depth) / (omega * omega) - 1.0);
}

TEST(Dispersion, SatisfiesTheRelationFromShallowToDeepWaterToRoundOff) {
  for (const double depth : {0.05, 0.82, 3.0, 200.0})
    for (double kh = 1e-4; kh <= 100.0; kh *= 1.25) {
      // omega of this kh from the relation itself, then k back from omega.
      const double k_exact = kh / depth, omega = std::sqrt(g * k_exact * std::tanh(kh));
      const double k = wave_number(omega, depth, g);
      EXPECT_LE(relative_residual(omega, depth, k), identity_tolerance) << "h = " << depth << ", kh = " << kh;
      EXPECT_NEAR(k, k_exact, 4.0 * identity_tolerance * k_exact) << "h = " << depth << ", kh = " << kh;
    }
}

TEST(Dispersion, SolvesTheGreenFunctionsFrequenciesToMachinePrecision) {
  for (const double depth : {0.82, 10.0, 200.0})
    for (const double omega : {0.05, 0.3, 1.0, 3.0, 10.0})
      EXPECT_LE(relative_residual(omega, depth, wave_number(omega, depth, g)), machine_precision)
          << "h = " << depth << ", omega = " << omega;
}

TEST(Dispersion, DeepWaterGivesOmegaSquaredOverG) {
  EXPECT_DOUBLE_EQ(wave_number(2.0, infinite_depth, g), 4.0 / g);
  EXPECT_DOUBLE_EQ(wave_number_from_deep(0.7, infinite_depth), 0.7);
  // Finite depth with kh > 40: tanh(kh) = 1 - 4e-35, so k = omega^2 / g to round-off.
  constexpr double deep_limit_tolerance = 1e-15;
  for (const double omega : {2.0, 5.0, 20.0}) {
    const double k_deep = omega * omega / g, depth = 41.0 / k_deep;
    EXPECT_NEAR(wave_number(omega, depth, g), k_deep, deep_limit_tolerance * k_deep) << "omega = " << omega;
  }
}

TEST(Dispersion, ShallowWaterTendsToOmegaOverTheLongWaveSpeed) {
  // k h -> 0: tanh(kh) = kh (1 - (kh)^2 / 3 + ...), so k = omega / sqrt(g h) (1 + (kh)^2 / 6 + ...):
  // 1.7e-5 apart at kh = 0.01, 1.7e-9 at kh = 1e-4.
  const double depth = 0.82;
  for (const auto& [kh, tolerance] : {std::pair{1e-2, 1e-4}, std::pair{1e-4, 1e-8}}) {
    const double k_exact = kh / depth, omega = std::sqrt(g * k_exact * std::tanh(kh));
    const double k_shallow = omega / std::sqrt(g * depth);
    EXPECT_NEAR(wave_number(omega, depth, g) / k_shallow, 1.0, tolerance) << "kh = " << kh;
  }
}

TEST(Dispersion, FromTheDeepWaterWaveNumberAgreesWithFromTheFrequency) {
  for (const double depth : {0.3, 3.0, 30.0})
    for (const double omega : {0.2, 1.0, 6.0})
      EXPECT_DOUBLE_EQ(wave_number_from_deep(omega * omega / g, depth), wave_number(omega, depth, g));
}

TEST(Dispersion, ZeroFrequencyHasZeroWaveNumber) {
  EXPECT_EQ(wave_number(0.0, 3.0, g), 0.0);
  EXPECT_EQ(wave_number(0.0, infinite_depth, g), 0.0);
  EXPECT_EQ(wave_number_from_deep(0.0, 3.0), 0.0);
}

TEST(Dispersion, BadArgumentsThrowNamingTheArgument) {
  using test::input_error_of;
  for (const double omega : {-1.0, nan, std::numeric_limits<double>::infinity()})
    EXPECT_EQ(input_error_of([&] { wave_number(omega, 3.0, g); }).field(), "omega") << omega;
  for (const double depth : {-3.0, 0.0, nan})
    EXPECT_EQ(input_error_of([&] { wave_number(1.0, depth, g); }).field(), "depth") << depth;
  for (const double gravity : {-g, 0.0, nan, std::numeric_limits<double>::infinity()})
    EXPECT_EQ(input_error_of([&] { wave_number(1.0, 3.0, gravity); }).field(), "g") << gravity;
  for (const double K : {-0.5, nan})
    EXPECT_EQ(input_error_of([&] { wave_number_from_deep(K, 3.0); }).field(), "K") << K;
  EXPECT_EQ(input_error_of([&] { wave_number_from_deep(0.5, -1.0); }).field(), "depth");
}

}  // namespace
}  // namespace hydrobem::core
