#pragma once
// The radiation convolution  mu(t) = int_0^t K(t - tau) xdot(tau) dtau  summed directly from the
// table's retardation function: the stepper's fallback where the state-space model
// (radiation_state_space.hpp) does not reach the accuracy asked (radiation_model_choice.hpp).
//
// The kernel (stated so that a user can judge it):
// - K(t) = (2/pi) int_0^inf B(w) cos(wt) dw (Cummins 1962; Ogilvie 1964) of the table's B(w),
//   linear between its samples, with B(0) = 0 and the power-law tail of retardation.hpp, by the
//   exact (Filon-type) transform of that interpolant: no FFT grid, no aliasing in K itself.
// - Before the transform B is projected on the positive semi-definite cone at each table frequency
//   (Higham 1988, Linear Algebra Appl. 103, 103-118): where the table is not passive (irregular
//   frequencies, numerical noise) a kernel that followed it would feed energy into the body.
//   Inside the table the interpolant, a convex combination of semi-definite matrices, is then
//   semi-definite; `passivity_margin` reports the check on a dense grid (the tail included).
// - B is cut above the step grid's Nyquist frequency pi / dt, so that the samples K(m dt) do not
//   fold the tail above it onto the frequencies below (aliasing).
// - A_inf in the mass matrix: that of the retardation functions (the table's w = inf row, or
//   Ogilvie's estimate; RetardationOptions::infinite_added_mass), symmetrised; or, as the
//   automatic choice tries it, fitted at the body's natural frequencies (fitted_added_mass_infinite).
// - Truncation: K is taken as zero after the memory duration T of the retardation functions (where
//   every |K_ij| has stayed below memory_tolerance of its diagonals' peaks).
// - Time step: the stepper's dt. K is sampled every dt/2 (RK4's stages sit at t_n, t_n + dt/2 and
//   t_n + dt) and the integral is the trapezoidal rule on the step grid t_k = k dt, with the last
//   piece [t_n, t_n + c dt] a trapezoid between the step's velocity and the stage's:
//     mu(t_n + c dt) = dt sum_{k=0}^{n} w_k K((n + c - k) dt) xdot_k + (c dt / 2) (K(c dt) xdot_n + K(0) xdot_stage),
//   w_0 = w_n = 1/2, the others 1 (none for n = 0). Its error is O(dt^2): in steady state it
//   realises exactly the discrete transfer function `transfer` below, whose difference from the
//   continuous one is the trapezoid's, an added mass of dt^2 K(0) / 12 (Euler-Maclaurin) and the
//   aliases B(w + 2 pi m / dt).
// Cost per step: two sums over the memory (T / dt lags x the coupled pairs), O(pairs x T / dt).
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "timedomain/retardation.hpp"

namespace hydrobem::timedomain {

struct RadiationConvolution {
  double time_step = 0.0;  // s: the stepper's dt
  int modes = 6;           // the memory's (6 per body)
  std::vector<ModePair> pairs;  // the coupled (i, j), as in the retardation functions
  // K_ij(m dt / 2), m = 0 .. 2 lags (rows), one column per pair; zero past the memory duration.
  Eigen::MatrixXd kernel;
  Eigen::Index lags = 0;    // the memory in steps: K((lags + 1) dt) = 0
  Eigen::MatrixXd added_mass_infinite = Eigen::MatrixXd::Zero(6, 6);
  double memory_duration = 0.0;  // s
  // Smallest eigenvalue of S B_conv(w) S, S = diag(1 / sqrt(max_w B_ii)), on a dense grid from the
  // first table frequency to the Nyquist frequency pi / dt (>= 0: the kernel takes energy out).
  double passivity_margin = 0.0;
  int projected_frequencies = 0;  // table frequencies whose B was not semi-definite (projected)

  bool empty() const { return pairs.empty(); }
  // The discrete convolution's H(iw) = dt sum_m w_m K(m dt) e^{-i w m dt} (w_0 = 1/2),
  // B_conv(w) = Re H, A_conv(w) = A_inf + Im H / w; what the stepper realises in steady state.
  // modes x modes.
  Eigen::MatrixXcd transfer(double omega) const;
};

// The largest step of the direct convolution: the step grid's Nyquist frequency pi / dt must not
// lie below the table's last frequency w_N (else B(w) within the table aliases): dt <= pi / w_N.
double largest_convolution_step(const RetardationFunctions& memory);

// Throws InputError("simulation.time_step") unless 0 < time_step <= largest_convolution_step, and
// NumericalError when the retardation functions carry no table.
RadiationConvolution radiation_convolution(const RetardationFunctions& memory, double time_step);

// A_inf fitted to the table's A(w) with the convolution's own H(iw): per coupled entry ij the
// weighted mean over the table's frequencies w_k >= 2 pi / memory_duration of Ogilvie's relation
// A(w_k) - Im H_ij(iw_k) / w_k, with the state-space fit's weights (radiation_state_space.hpp,
// fit_weights: the sensitivity of the body's RAO to H_ij, largest at its natural frequencies).
// It is the least-squares A_inf of sum_k W_kij |A_model,ij(w_k) - A_ij(w_k)|^2 (as the state-space
// fit's, Perez & Fossen 2009, with H fixed), so that the model's added mass equals the table's
// where the response depends on it, whatever the table's own w = inf row (a table whose A(w) and
// B(w) imply another A_inf: docs/timedomain.md). Entries without damping keep model's A_inf.
Eigen::MatrixXd fitted_added_mass_infinite(const RadiationConvolution& model, const RetardationFunctions& memory,
                                           const std::vector<Eigen::MatrixXd>& weights);

// The sums of the header over a ring buffer of past velocities, step by step.
class ConvolutionMemory {
 public:
  explicit ConvolutionMemory(const RadiationConvolution& model);
  // Starts step n (t_n = n dt) from its velocity xdot_n (the sums over k <= n - 1 are formed).
  void begin_step(const Eigen::Ref<const Eigen::VectorXd>& velocity);
  // mu(t_n + c dt) for c = 0, 1/2 or 1 with the stage's velocity, into `mu` (modes; no allocation).
  void force(int half_steps, const Eigen::Ref<const Eigen::VectorXd>& stage_velocity, Eigen::Ref<Eigen::VectorXd> mu) const;

 private:
  void lag_sum(int offset, Eigen::VectorXd& sum) const;  // sum_{l >= 1} w_l K((2 l + offset) dt / 2) xdot_{n-l}
  // out += scale K(m dt / 2) v
  void add_sample(Eigen::Index m, double scale, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out) const;

  const RadiationConvolution& model_;
  std::vector<int> rows_, cols_;
  // Per pair p and offset c = 1, 2: K((2 l + c) dt / 2) for l = 0 .. lags, contiguous in l, so that
  // each lag sum is one dot product per pair (vectorised) with the history below.
  std::vector<Eigen::VectorXd> shifted_[2];
  // Per mode j: its past velocities newest first, xdot_{n - l} at head_ + l, l = 0 .. lags, in a
  // buffer of twice that length written at head_ and head_ + lags + 1, so every window is contiguous.
  std::vector<Eigen::VectorXd> history_;
  Eigen::Index head_ = 0;
  long long step_ = -1;  // n
  Eigen::VectorXd velocity_;  // xdot_n
  Eigen::VectorXd sum_[3];    // P_c(n), c = 0, 1/2, 1 (sum over k <= n - 1)
};

}  // namespace hydrobem::timedomain
