#include "panel/incident_wave.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace hydrobem::panel {
namespace {
constexpr double kG = 9.81;
}

TEST(IncidentWave, ElevationAtOriginIsTheUnitAmplitudeAndSatisfiesTheFreeSurfaceCondition) {
  const auto wave = IncidentWave::make(1.3, 30.0, 5.0, kG);
  // eta = -(i w / g) phi on z = 0 and the kinematic/dynamic combination dphi/dz = (w^2/g) phi.
  const Eigen::Vector3d p(0.7, -1.1, 0.0);
  const std::complex<double> i(0.0, 1.0);
  EXPECT_LT(std::abs(-i * wave.omega / kG * wave.potential(p) - wave.elevation(p.x(), p.y())), 1e-14);
  EXPECT_LT(std::abs(wave.elevation(0, 0) - 1.0), 1e-15);
  EXPECT_LT(std::abs(wave.gradient(p).z() - wave.omega * wave.omega / kG * wave.potential(p)),
            1e-12 * std::abs(wave.potential(p)));
}

TEST(IncidentWave, GradientMatchesFiniteDifferencesAndBottomIsImpermeable) {
  const auto wave = IncidentWave::make(0.9, 250.0, 3.0, kG);
  const Eigen::Vector3d p(0.3, 0.2, -0.8);
  const double step = 1e-6;
  for (int d = 0; d < 3; ++d) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[d] = step;
    const auto fd = (wave.potential(p + e) - wave.potential(p - e)) / (2 * step);
    EXPECT_LT(std::abs(fd - wave.gradient(p)[d]), 1e-7 * std::abs(wave.potential(p))) << d;
  }
  EXPECT_LT(std::abs(wave.gradient(Eigen::Vector3d(0.3, 0.2, -3.0)).z()), 1e-14);
}

TEST(IncidentWave, PropagatesAlongItsHeading) {
  // A crest moves toward +x cos b + y sin b: the phase falls by k*d along the heading.
  const auto wave = IncidentWave::make(1.0, 90.0, INFINITY, kG);
  const double k = wave.wavenumber;
  EXPECT_NEAR(std::arg(wave.elevation(0.0, 0.5 / k)), -0.5, 1e-14);
  EXPECT_NEAR(std::arg(wave.elevation(0.5 / k, 0.0)), 0.0, 1e-14);
}

TEST(IncidentWave, TakesItsWaveNumberFromTheDispersionRelationAndRefusesZeroFrequency) {
  const auto wave = IncidentWave::make(1.3, 30.0, 5.0, kG);
  EXPECT_NEAR(wave.wavenumber * std::tanh(wave.wavenumber * 5.0), 1.3 * 1.3 / kG, 1e-15);
  EXPECT_THROW(IncidentWave::make(0.0, 30.0, 5.0, kG), Error);
}

}  // namespace hydrobem::panel
