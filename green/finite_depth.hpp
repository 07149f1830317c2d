#pragma once
// The finite-depth free-surface Green function (conventions in green/wave_green.hpp), water of
// depth h, bottom z = −h, K = ω²/g, k0 the propagating wave number (K = k0 tanh k0h, solved by
// core/dispersion.hpp), k_n > 0 the evanescent ones (k_n tan k_n h = −K, (n − ½)π < k_n h < nπ):
//
//   G = 1/r + 1/r' + G_wave   (the same Rankine split as deep water; the bottom images are in
//                              G_wave, which is smooth in the fluid except at the free surface
//                              and, through 1/r₂ = 1/√(R² + (z + ζ + 2h)²), at the bottom).
//
// John's (1950) eigenfunction series (as in Newman 1985; conjugated for e^{iωt}, outgoing
// H0^(2)):
//   G = −2π C0 cosh k0(z+h) cosh k0(ζ+h) [Y0(k0R) + i J0(k0R)]
//       + 4 Σ_n C_n cos k_n(z+h) cos k_n(ζ+h) K0(k_n R),
//   C0 = (k0² − K²)/((k0² − K²)h + K),   C_n = (k_n² + K²)/((k_n² + K²)h − K);
// used where it converges quickly, R ≥ h/2 (terms fall like e^{−nπR/h}).
//
// Near field, R < h/2: John's (1950) integral form minus the deep-water one at the
// same K, which removes every slowly decaying part:
//   G_wave = G_wave^deep(K) + 1/r₂ + 2 PV∫_0^∞ [f_h(k) − f_∞(k)] J0(kR) dk − 2πi [C0 cosh cosh
//            J0(k0R) − K e^{Kv} J0(KR)],
//   f_h = (k + K) e^{−kh} cosh k(z+h) cosh k(ζ+h) / (k sinh kh − K cosh kh),
//   f_∞ = (k + K) e^{kv} / (2(k − K)),   v = z + ζ;
// f_h − f_∞ decays like e^{−kh}; its two poles (k0, K) are subtracted and integrated
// analytically, the rest by 20-point Gauss–Legendre on pieces k h ∈ [4i, 4i + 4] up to
// k h = 50 + 2 k0 h.
//
// The deep-water function is never substituted outright: the bottom images make G_h − G_∞
// fall only like h^{-3} at fixed K (4e-4 of G_wave at K h = 10, 1e-5 by K h ≈ 60, points 0.5/K
// deep), so the finite-depth methods above are used for every K h.
//
// THE FAST EVALUATION (wave_terms): the two methods above are accurate (1e-7) but cost
// 6–11 µs. wave_terms instead uses, for R < 4h, the deep-water function plus the bottom image
// 1/r₂ plus a smooth remainder tabulated once per (K, h) by Chebyshev series (the split and
// the tables: green/finite_depth_tables.hpp), with the imaginary part
// −2π C0 cosh k0(z+h) cosh k0(ζ+h) J0(k0R) in closed form; for R ≥ 4h John's series, whose
// evanescent terms fall below 1e-10/h after two or three, with Abramowitz & Stegun's
// polynomial Bessel functions (green/finite_depth_bessel.hpp). It agrees with the accurate
// methods to about 2e-7 of max(|G_wave|, min(h, 1/k0) |∇G_wave|) and costs ~0.2 µs (bench/
// finite_depth_bench.cpp); building the tables costs 3–7 ms per (K, h) up to K h ≈ 13 and
// ~50 ms at K h = 80.
#include <memory>
#include <vector>

#include "green/wave_green.hpp"

namespace hydrobem::green {

namespace detail {
class FiniteDepthRemainder;
}

// G_wave(R, z, ζ) with its derivatives with respect to R, to the field point's z and to the
// source point's ζ (by the symmetry G(x, ξ) = G(ξ, x), ∂G/∂ζ(R, z, ζ) = ∂G/∂z(R, ζ, z)).
struct FiniteDepthWaveAndSourceTerms {
  std::complex<double> G;
  std::complex<double> dG_dR;
  std::complex<double> dG_dz;
  std::complex<double> dG_dzeta;
};

// The finite-depth Green function for one (K, h); the constructor finds k0 and the evanescent
// roots and builds the tables once. Thread-safe to evaluate from many threads; copies share
// the tables.
class FiniteDepthGreen {
 public:
  // K = ω²/g > 0 and depth h > 0, in 1/m and m.
  FiniteDepthGreen(double K, double depth);

  double K() const { return K_; }
  double depth() const { return depth_; }
  double k0() const { return k0_; }

  // G_wave(R, z, ζ) and its derivatives with respect to R and to the field point's z;
  // R ≥ 0, −h ≤ z, ζ ≤ 0. The fast evaluation (see the file comment).
  FiniteDepthWaveTerms wave_terms(double R, double z, double zeta) const;

  // The same with ∂G/∂ζ as well, for the cost of one evaluation (what a panel method needs
  // for the normal derivative at the source).
  FiniteDepthWaveAndSourceTerms wave_and_source_terms(double R, double z, double zeta) const;

  // The accurate, slow evaluation: John's series for R ≥ h/2, the integral form below
  // (~1e-7; 6–11 µs). For references and checks.
  FiniteDepthWaveTerms accurate_wave_terms(double R, double z, double zeta) const;

  // G_wave and its gradient with respect to x.
  GreenValue wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;

  // The whole G = 1/r + 1/r' + G_wave and its gradient with respect to x.
  GreenValue green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;

 private:
  FiniteDepthWaveTerms eigenfunction_series(double R, double z, double zeta) const;
  FiniteDepthWaveTerms near_field(double R, double z, double zeta) const;
  // John's series with the fast Bessel functions, R ≥ 4h.
  FiniteDepthWaveAndSourceTerms far_field(double R, double z, double zeta) const;
  // The tables with deep water and 1/r₂, R < 4h.
  FiniteDepthWaveAndSourceTerms tabulated(double R, double z, double zeta) const;

  double K_, depth_, k0_, C0_;
  std::vector<double> k_;  // evanescent roots k_1, k_2, ...
  std::vector<double> C_;  // their coefficients C_n
  // C0 cosh²(k0 h) and e^{−2 k0 h}: the propagating mode without overflow.
  double amplitude_, decay_;
  std::shared_ptr<const detail::FiniteDepthRemainder> remainder_;  // shared by copies
};

}  // namespace hydrobem::green
