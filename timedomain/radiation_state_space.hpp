#pragma once
// The radiation convolution  mu(t) = int_0^t K(t - tau) xdot(tau) dtau  replaced by a state-space
// model that is passive by construction (docs/timedomain.md, "A passive radiation model").
//
// Its transfer function H(s) (H(iw) = int_0^inf K(t) e^{-iwt} dt = B(w) + i w (A(w) - A_inf)) is a
// sum of second-order band-pass terms with positive semi-definite matrix weights,
//
//   H(s) = sum_r R_r phi_r(s),   phi_r(s) = 2 zeta w_r s / (s^2 + 2 zeta w_r s + w_r^2),   R_r >= 0,
//
// on each group of modes that the table couples (surge-heave-pitch and sway-roll-yaw of a ship).
// Re phi_r(iw) = (2 zeta w_r w)^2 / ((w_r^2 - w^2)^2 + (2 zeta w_r w)^2) >= 0 for every w (phi_r is
// the admittance of a series RLC circuit), so B_fit(w) = Re H(iw) = sum_r R_r Re phi_r(iw) is
// positive semi-definite at every frequency, inside and outside the table, and the radiation force
// can only take energy out of the body (the positive-real lemma; Anderson & Vongpanitlerd,
// "Network Analysis and Synthesis", 1973, ch. 5). phi_r(0) = 0 gives B_fit(0) = 0, as the table
// (B(w) -> 0 as w -> 0 for a 3D body), so no velocity is damped or driven at zero frequency.
// This is a constrained fit in the sense of Perez & Fossen (2008, Modeling, Identification and
// Control 29(1) 1-19, "Time- vs. frequency-domain identification of parametric radiation force
// models for marine structures at zero speed", sec. 6: passivity imposed in the parametrisation)
// with the fixed-pole, positive-residue structure of Gustavsen & Semlyen's vector fitting
// (1999, IEEE Trans. Power Delivery 14(3) 1052-1061) made passive by the sign of its residues.
//
// The fit (frequency-domain identification, Perez & Fossen 2009, MIC 30(1) 1-15, eq. 20): with the
// poles fixed (w_r on a geometric grid over the table, one damping ratio zeta), find R_r >= 0 and
// A_inf minimising
//
//   sum_k sum_ij W_kij |sum_r R_r,ij phi_r(iw_k) + i w_k A_inf,ij - (B_k,ij + i w_k A_k,ij)|^2
//
// over the table's frequencies w_k, a convex least-squares problem on a cone, solved by ADMM
// (Boyd et al. 2011, Found. Trends Mach. Learn. 3(1), sec. 5.2: the least-squares step per matrix
// entry, the projection of each R_r on the semi-definite cone by its eigen-decomposition, Higham
// 1988). W_kij = (1 + min(e_kij^2, 1e4)) / (beta_i beta_j) with beta_i = max_w |B_ii| (so errors are
// relative to the diagonal) and e_kij the sensitivity of the body's response to an error in H_ij
// at w_k (FitBody below; with no excitation e_kij^2 = s_ki s_kj, s_ki = beta_i w_k / |Z_ii(w_k)|, as
// |delta xi / xi| ~ w |delta H| / |Z| with the impedance Z = C - w^2 (M + A) + i w B of the body;
// rao/equations_of_motion.hpp): large at the natural frequencies, where a 1 % error in B is a
// 1 % error in the response. Without a body the
// weights are uniform (s = 0). A_inf is fitted with the weights (the table's A_inf, or Ogilvie's,
// is reported beside it): the table's A and B are only approximately Kramers-Kronig consistent,
// and a free A_inf lets the model match both where the weights ask for it.
//
// Realisation: per term r and per eigenvector u of R_r (R_r = sum lambda u u^T) one complex state,
//   dz/dt = p_r z + u . xdot,   mu += lambda u Re(c_r z),
// with p_r = w_r (-zeta + i sqrt(1 - zeta^2)) and c_r = 4 zeta w_r p_r / (p_r - conj(p_r)), so that
// (c_r / (s - p_r) + conj(c_r) / (s - conj(p_r))) / 2 = phi_r(s). Terms whose R_r is zero are dropped.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timedomain/retardation.hpp"

namespace hydrobem::timedomain {

struct StateSpaceOptions {
  int terms_per_decade = 40;          // band-pass terms per decade of frequency (geometric grid)
  double term_damping = 0.07;         // zeta of every term, in (0, 1)
  double lowest_rate_factor = 0.5;    // first term at this * the table's first frequency
  double max_rate_factor = 2.0;       // last term at this * the table's last frequency (bounds dt)
  int iterations = 5000;               // ADMM iterations at most
  double warn_damping_error = 0.02;   // warn when |B_fit - B| > this * sqrt(beta_i beta_j) (PSD table frequencies)
  double warn_added_mass_error = 0.02;  // warn when |A_fit - A| > this * sqrt(max|A_ii| max|A_jj|)
  void validate() const;  // throws InputError naming the field, its value and the rule
};

// The body (or the coupled bodies) the fit is weighted for (its natural frequencies); all
// modes x modes, each body's about its origin.
struct FitBody {
  Eigen::MatrixXd mass;       // M
  Eigen::MatrixXd stiffness;  // C + springs + mooring stiffness at rest
  Eigen::MatrixXd damping;    // linear external damping
  // The table's excitation X (modes x headings, N/m) at its frequencies; empty: weights from the
  // diagonal sensitivity alone. When given, the weight of entry ij at w_k is the first-order
  // sensitivity of the table's RAO (xi = Z^-1 X) to an error in H_ij, over the modes and headings
  // whose response is at least 5 % of that mode's largest:
  //   e_ij = max_{m, beta} w sqrt(beta_i beta_j) (|Z^-1_mi| |xi_j| + |Z^-1_mj| |xi_i|) / |xi_m|
  // (delta xi = -Z^-1 (i w delta H) xi), and W_kij = 1 + min(e_ij^2, kMaxSensitivity).
  std::vector<Eigen::MatrixXcd> excitation;
  // Names of the modes in messages (radiation_model_choice.hpp); empty: mode_names.hpp's.
  std::vector<std::string> mode_names;
};

struct PairFit {
  ModePair pair;
  double damping_error = 0.0;     // max_k |B_fit - B| / sqrt(beta_i beta_j), table frequencies where B is PSD
  double added_mass_error = 0.0;  // max_k |A_fit - A| / sqrt(max|A_ii| max|A_jj|)
};

struct RadiationTerm {
  std::complex<double> pole;   // p (1/s), Re < 0 < Im
  std::complex<double> gain;   // c (1/s)
  std::vector<int> modes;      // the group's modes (0 .. 6 x bodies - 1)
  Eigen::MatrixXd weights;     // R (modes x modes), symmetric positive semi-definite, kg/s (...)

  // R = sum_c strength_c u_c u_c^T over its eigenvalues with |strength| > kRankTolerance x the
  // largest (the realisation's states: one per direction u_c, input u_c . xdot, output
  // strength_c u_c Re(c z)); a passive fit's strengths are >= 0.
  struct Factor {
    Eigen::MatrixXd directions;  // modes x rank
    Eigen::VectorXd strengths;   // rank
  };
  Factor factor() const;
};
inline constexpr double kRankTolerance = 1e-9;

struct RadiationStateSpace {
  int modes = 6;  // the memory's (6 per body)
  std::vector<RadiationTerm> terms;
  Eigen::MatrixXd added_mass_infinite = Eigen::MatrixXd::Zero(6, 6);  // modes x modes, the fitted A_inf
  std::vector<std::vector<int>> groups;  // the coupled groups of modes
  std::vector<PairFit> fits;
  double worst_damping_error = 0.0;
  double worst_added_mass_error = 0.0;
  // Smallest eigenvalue of S B_fit(w) S, S = diag(1/sqrt(beta_i)), on a dense grid from 1e-3 x
  // the first to 1e3 x the last table frequency (>= 0 up to round-off: the check of the
  // construction); and of S B_table S over the table (< 0 where the table is not passive).
  double passivity_margin = 0.0;
  double table_passivity_margin = 0.0;
  std::vector<std::string> warnings;

  // Complex states (2 real each): the ranks of the terms' weights.
  std::size_t size() const;
  bool empty() const { return terms.empty(); }
  // H(iw) = B_fit(w) + i w (A_fit(w) - A_inf), modes x modes.
  Eigen::MatrixXcd transfer(double omega) const;
  // Largest |p| (1/s): bounds the explicit integrator's step.
  double fastest_pole() const;
  // "N states in G groups, B error <= ..., A error <= ..., passive"
  std::string brief_report() const;
};

// The fit's weights W_kij = 1 + min(e_kij^2, 1e4) of the header, 6x6 at each of the table's
// frequencies (all ones without a body): the sensitivity of the body's RAO to an error in H_ij.
// The direct convolution's A_inf is fitted with the same weights (radiation_convolution.hpp).
inline constexpr double kMaxSensitivity = 1e4;  // the fit's cap of e_ij^2 (header)
// A mode whose largest response over the table is below this share of the largest of all modes
// responds to numerical noise only (yaw of an axisymmetric body, ~1e-13 of heave in our tables):
// it weights nothing here and is not compared by radiation_model_choice.hpp.
inline constexpr double kNoiseResponse = 1e-6;
std::vector<Eigen::MatrixXd> fit_weights(const RetardationFunctions& memory, const std::optional<FitBody>& body,
                                         double cap = kMaxSensitivity);

// `body` weights the fit at its natural frequencies (absent: uniform weights). Throws InputError
// for bad options.
RadiationStateSpace fit_radiation_state_space(const RetardationFunctions& memory, const StateSpaceOptions& options,
                                              const std::optional<FitBody>& body = std::nullopt);

}  // namespace hydrobem::timedomain
