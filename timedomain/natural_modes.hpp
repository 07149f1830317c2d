#pragma once
// The natural frequency and damping ratio a body's tables imply, for decay tests
// (tests/experiments/stepper_decay_test.cpp; docs/timedomain.md, "Decay tests").
//
// Natural frequency: the root w_n of det(C - w^2 (M + A(w))) = 0 whose mode shape is led by the
// mode asked for, found by the fixed point w_{k+1}^2 = lambda(w_k), lambda the generalised
// eigenvalue of (C, M + A(w_k)) whose eigenvector phi has the largest share of kinetic energy in
// that mode (phi_m ((M + A) phi)_m / phi' (M + A) phi); A(w) linear between the table's samples.
// The coupled modes are kept (roll with sway, pitch with surge and heave of a free ship): in 1
// DOF it is the root of C_mm = w^2 (M_mm + A_mm(w)).
// Damping ratio: zeta = phi' B(w_n) phi / (2 w_n phi' (M + A(w_n)) phi), the modal damping of the
// undamped mode at its frequency (first order in the damping; Thomson & Dahleh, Theory of
// Vibration, sec. 6.9, with the table's B at w_n).
//
// Free-decay root (for modes whose damping is not light, where the radiation force's frequency
// dependence moves the decay away from w_n and zeta above): the root lambda = sigma + i w_d of the
// mode's impedance continued off the real axis to first order,
//   lambda^2 m_inf + lambda (h(w_d) - i sigma h'(w_d)) + c = 0,
// m_inf = phi' (M + A_inf) phi, c = phi' C phi, h(w) = phi' (B(w) + i w (A(w) - A_inf)) phi the
// modal H(iw) of the table (Cummins 1962: H(s) = int K e^{-st} dt, so H(sigma + iw) = H(iw) - i
// sigma dH/dw + O(sigma^2)), h' its slope between the table's samples, A_inf that of the
// retardation functions; solved by fixed point from lambda = i w_n. A free decay x ~ e^{lambda t}
// has the natural frequency |lambda| and the damping ratio -sigma / |lambda| of an oscillator.
#include <complex>

#include <Eigen/Core>

#include "timedomain/retardation.hpp"

namespace hydrobem::timedomain {

struct NaturalMode {
  int mode = 0;          // 0..5: the mode that leads the shape
  double omega = 0.0;    // rad/s
  double period = 0.0;   // s
  double damping_ratio = 0.0;
  Eigen::VectorXd shape;  // phi (6), its leading mode scaled to 1
  int iterations = 0;
  std::complex<double> decay_root;  // lambda (1/s), above
  double decay_omega = 0.0;          // |lambda| (rad/s)
  double decay_damping_ratio = 0.0;  // -Re(lambda) / |lambda|
};

// M and C 6x6 about the origin (C with springs if any). Throws NumericalError when the fixed point
// leaves the table or does not converge to 1e-10 in 100 iterations, InputError for a mode outside 0..5.
NaturalMode natural_mode(const RetardationFunctions& memory, const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, int mode);

}  // namespace hydrobem::timedomain
