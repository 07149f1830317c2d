#include "panel/incident_wave.hpp"

#include <cmath>

#include "core/dispersion.hpp"
#include "core/error.hpp"

namespace hydrobem::panel {
namespace {
constexpr std::complex<double> kI(0.0, 1.0);
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}  // namespace

IncidentWave IncidentWave::make(double omega, double heading_deg, double depth, double g) {
  IncidentWave w;
  w.omega = omega;
  w.heading_deg = heading_deg;
  w.depth = depth;
  w.g = g;
  // The incident potential divides by omega: a wave of zero frequency has none.
  HYDROBEM_VERIFY(omega > 0.0, "incident wave of omega " << omega << ": must be > 0");
  w.wavenumber = core::wave_number(omega, depth, g);
  return w;
}

std::complex<double> IncidentWave::elevation(double x, double y) const {
  const double b = heading_deg * kDegree;
  return std::exp(-kI * wavenumber * (x * std::cos(b) + y * std::sin(b)));
}

std::complex<double> IncidentWave::potential(const Eigen::Vector3d& x) const {
  const double k = wavenumber;
  const double z_factor = std::isfinite(depth) && k * depth <= 40.0
                              ? std::cosh(k * (x.z() + depth)) / std::cosh(k * depth)
                              : std::exp(k * x.z());
  return kI * g / omega * z_factor * elevation(x.x(), x.y());
}

Eigen::Vector3cd IncidentWave::gradient(const Eigen::Vector3d& x) const {
  const double k = wavenumber;
  const double b = heading_deg * kDegree;
  const bool finite = std::isfinite(depth) && k * depth <= 40.0;
  const double z_factor =
      finite ? std::cosh(k * (x.z() + depth)) / std::cosh(k * depth) : std::exp(k * x.z());
  const double dz_factor =
      finite ? k * std::sinh(k * (x.z() + depth)) / std::cosh(k * depth) : k * std::exp(k * x.z());
  const std::complex<double> horizontal = kI * g / omega * elevation(x.x(), x.y());
  Eigen::Vector3cd grad;
  grad.x() = -kI * k * std::cos(b) * z_factor * horizontal;
  grad.y() = -kI * k * std::sin(b) * z_factor * horizontal;
  grad.z() = dz_factor * horizontal;
  return grad;
}

}  // namespace hydrobem::panel
