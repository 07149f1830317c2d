#pragma once
// The incident regular wave of unit amplitude (DESIGN.md conventions):
//   eta = Re{ A e^{i(wt - k(x cos b + y sin b))} },  time factor e^{iwt},
//   phi_I = (i g A / w) Z(z) e^{-ik(x cos b + y sin b)},
//   Z = e^{kz} (deep water) or cosh k(z+h) / cosh kh (depth h), w^2 = g k tanh kh.
// From the linear dynamic free-surface condition eta = -(1/g) dPhi/dt = -(i w / g) phi at z = 0,
// so eta = A at the origin: phases are relative to the incident elevation there.
// (Newman 1977, "Marine Hydrodynamics", sec. 6.2, with the e^{iwt} convention of WAMIT's manual.)
#include <complex>
#include <limits>

#include <Eigen/Core>

namespace hydrobem::panel {

struct IncidentWave {
  double omega = 1.0;        // rad/s
  double wavenumber = 0.0;   // k (rad/m), from the dispersion relation
  double heading_deg = 0.0;  // direction of propagation, CCW from +x
  double depth = std::numeric_limits<double>::infinity();  // h (m)
  double g = 9.80665;

  // Builds the wave, solving w^2 = g k tanh(k h) for k (Newton, to round-off).
  static IncidentWave make(double omega, double heading_deg, double depth, double g);

  std::complex<double> potential(const Eigen::Vector3d& x) const;
  Eigen::Vector3cd gradient(const Eigen::Vector3d& x) const;
  std::complex<double> elevation(double x, double y) const;  // eta per unit amplitude
};

}  // namespace hydrobem::panel
