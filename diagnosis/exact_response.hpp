#pragma once
// The true ship of the exact synthesizer (diagnosis/exact_synthesis.hpp): its WAMIT-format tables
// interpolated in frequency and heading, its rigid-body mass matrix, and the linear response to a
// harmonic force. Written apart from the diagnosis's forward model (experiments/ship_model.hpp,
// timedomain/): nothing here calls it, so that data made with this code tests that model.
//
// Conventions (DESIGN.md): SI, e^{iwt}, physical value Re{X e^{iwt}}, modes surge..yaw about the
// table's origin, rotations in rad, heading = propagation direction CCW from +x (deg).
//
// Interpolation of the table (rao::HydroDatabase as rao/wamit_reader.hpp reads it):
//   A(w), B(w)   linear in w between the table's frequencies. Below the first frequency w_1
//                (only the passing ship's slow suction pulse gets there: wave components outside
//                the table are refused): A linear from A(0) at w = 0 when the table has A(0),
//                else held at A(w_1); B linear from 0 at w = 0 (radiation damping vanishes in
//                the zero-frequency limit, Newman 1977, Marine Hydrodynamics, sec. 6.16). Above
//                the last frequency: refused.
//   X(w, beta)   linear in (Re, Im) in w and in beta (bilinear on the table's grid); a heading is
//                first moved by whole turns into the table's heading range, and refused when it
//                lies outside it (never extrapolated).
// Equation of motion per frequency (WAMIT manual v7.4, eq. 3.15):
//   [ -w^2 (M + A(w)) + i w (B(w) + B_lin + B_eq) + C ] xi = F
// solved by Eigen's full-pivot LU; xi = RAO when F = X(w, beta) (per unit wave amplitude at the
// origin).
#include <complex>

#include <Eigen/Core>

#include "experiments/ship_model.hpp"
#include "rao/hydro_database.hpp"

namespace hydrobem::diagnosis {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;
using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

class TableInterpolation {
 public:
  // Throws InputError naming `source` when the table lacks 6 modes, two frequencies, damping,
  // excitation or restoring, or its frequencies are not ascending.
  TableInterpolation(rao::HydroDatabase table, std::string source);

  const rao::HydroDatabase& table() const { return table_; }
  double omega_min() const { return table_.omega.front(); }
  double omega_max() const { return table_.omega.back(); }
  Matrix6d added_mass(double omega) const;
  Matrix6d damping(double omega) const;
  // InputError naming `field` when omega or the heading lies outside the table.
  Vector6cd excitation(double omega, double heading_deg, const std::string& field = "heading_deg") const;
  // The heading moved by whole turns into the table's range, or InputError naming `field`.
  double heading_in_range(double heading_deg, const std::string& field) const;

 private:
  rao::HydroDatabase table_;
  std::string source_;
  std::vector<Eigen::Index> heading_order_;  // table columns by ascending heading
  std::vector<double> sorted_headings_;      // deg, ascending
};

// The mass matrix about the origin from mass, COG and radii of gyration about the COG:
// [[m I, -m S(x_g)], [m S(x_g), I_g + m (|x_g|^2 I - x_g x_g^T)]] with S(a) b = a x b
// (Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion Control, eqs. 3.37 and 3.44;
// the parallel-axis theorem), I_g = m diag(r_44^2, r_55^2, r_66^2).
Matrix6d mass_matrix(const experiments::MassProperties& mass);

// The rigid body the waves move: mass, restoring (hydrostatic + gravitational + springs), linear
// viscous damping B_lin and quadratic damping B_2 per mode (moment -B_2 x'|x'|).
struct RigidBody {
  Matrix6d mass = Matrix6d::Zero();
  Matrix6d restoring = Matrix6d::Zero();
  Vector6d linear_damping = Vector6d::Zero();
  Vector6d quadratic_damping = Vector6d::Zero();
};

// xi = Z^{-1} F with Z above, B_eq = `equivalent` (per mode). NumericalError when Z is singular.
Vector6cd response(const TableInterpolation& table, const RigidBody& body, double omega, const Vector6cd& force,
                   const Vector6d& equivalent = Vector6d::Zero());

// The RAO per unit wave amplitude at the origin: response to X(omega, heading).
Vector6cd exact_rao(const TableInterpolation& table, const RigidBody& body, double omega, double heading_deg,
                    const Vector6d& equivalent = Vector6d::Zero());

}  // namespace hydrobem::diagnosis
