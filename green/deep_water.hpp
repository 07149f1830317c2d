#pragma once
// The infinite-depth free-surface Green function (conventions in green/wave_green.hpp):
//
//   G = 1/r + 1/r' + G_wave,
//   G_wave = 2K PV∫_0^∞ e^{kv} J0(kR)/(k − K) dk − 2πi K e^{Kv} J0(KR)        (e^{iωt}, outgoing)
//          = K F(X, Y),   X = K R ≥ 0,   Y = −K v ≥ 0,
//
// (Wehausen & Laitone 1960, §13, conjugated for e^{iωt}; Newman 1985). With ρ = √(X² + Y²),
// F satisfies ∂F/∂Y = −F − 2/ρ exactly; integrating that from Y = 0 (Newman 1985) gives
//
//   Re F = −π e^{−Y} [H0(X) + Y0(X)] − 2 ∫_0^Y e^{s−Y} (X² + s²)^{−1/2} ds        (Struve H0).
//
// ALGORITHM (our design, in the spirit of Newman 1985's regions; worst measured error 6e-8
// relative, tests/green/deep_water_test.cpp). Every region costs one table lookup and a fixed
// amount of straight-line arithmetic (no loop whose length depends on the point):
//   near field, X < 2 and Y < 2: Re F = S(ρ, μ) − 2 e^{−Y} J0(X) ln ρ with μ = Y/ρ and S analytic
//     in (ρ, μ) (the only non-analytic terms of Re F at the origin are J0(X) ln(Y + ρ) and ρ times
//     an analytic function); S and the like remainder of ∂F/∂X are 8 × 8 Chebyshev series in
//     (ρ, μ) on 4 × 2 pieces of [0, 2√2] × [0, 1];
//   middle, X, Y < 24: Re F and ∂ Re F/∂X as 10 × 10 Chebyshev series on 2 × 2 squares of (X, Y);
//   far field, X ≥ 24 or Y ≥ 24 (so ρ ≥ 24): Re F = N − 2π e^{−Y} Y0(X), where the
//     non-oscillatory N = −2 Σ_k k! P_k(μ)/ρ^{k+1} (Newman 1985's asymptotic series) is
//     tabulated once as 5 × 5 Chebyshev series in (24/ρ, μ) on 6 × 3 pieces of [0, 1]²; for
//     Y ≥ 24 and X < 24 the series is taken for Re F itself, leaving out terms e^{−Y} (Y0, A)(X)
//     of relative size < 1e-8 (e^{−24} < 4e-11);
//   J0, J1 by 10-term Chebyshev series on unit pieces up to X = 24; J0, J1, Y0, Y1 likewise from
//     24 to 128, and by Hankel's asymptotic expansion (A&S 9.2.5–10) beyond;
//   F_Y = −F − 2/ρ everywhere.
// The Chebyshev coefficients are fitted from an accurate slow evaluation of the formula above
// (adaptive Gauss–Kronrod quadrature) and, for N, from its series, once, at build time
// (green/deep_water_tables.hpp: ~0.3 s of CPU there); a process copies them into place at its
// first call (well under a millisecond). Evaluation costs ~50–57 ns per
// point on one core of the loaded 2-core development machine (bench/RESULTS.md).
//
// At ρ = 0 (both points on the free surface, R = 0) Re G_wave has a logarithmic singularity:
// the functions return Re G = −∞ there (lid panels integrate it, they never sample it).
#include <array>

#include "green/wave_green.hpp"

namespace hydrobem::green {

// G_wave(R, v) and its derivatives; R ≥ 0, v ≤ 0, K > 0.
WaveTerms deep_water_wave_terms(double R, double v, double K);

// G_wave(R, v) alone: deep_water_wave_terms(R, v, K).G, the same bits, for about half the
// arithmetic (no derivative series), for integrands that need G only (a lid panel's ∫ G dS).
std::complex<double> deep_water_wave_green(double R, double v, double K);

// G_wave(x, ξ) and its gradient with respect to x (z ≤ 0, ζ ≤ 0, K > 0).
GreenValue deep_water_wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

// The whole G = 1/r + 1/r' + G_wave and its gradient with respect to x.
GreenValue deep_water_green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

// F(X, Y) = G_wave / K and its partial derivatives, the non-dimensional kernel of all the above.
struct DeepWaterKernel {
  std::complex<double> F;
  std::complex<double> dF_dX;
  std::complex<double> dF_dY;
};
DeepWaterKernel deep_water_kernel(double X, double Y);
// The wave terms (G_wave, G_R, G_v) = (K F, K^2 F_X, -K^2 F_Y) of the kernel at (K R, -K v):
// what deep_water_wave_terms returns, for a kernel evaluated elsewhere (green/deep_water_batch.hpp).
WaveTerms deep_water_wave_terms(const DeepWaterKernel& kernel, double K);
// deep_water_kernel(X, Y).F alone, the same bits.
std::complex<double> deep_water_kernel_value(double X, double Y);

// {J0(x), J1(x)} for x ≥ 0, to ~1e-10 absolute: the Chebyshev series (x < 128) and Hankel
// asymptotics the kernel itself uses (also used by the finite-depth quadrature).
std::array<double, 2> bessel_j0_j1(double x);

// The slow, accurate evaluation the tables are built from (quadrature of the formula above,
// ~1e-13 relative; microseconds per call). X ≥ 0, Y ≥ 0, not both 0.
DeepWaterKernel deep_water_kernel_by_quadrature(double X, double Y);

}  // namespace hydrobem::green
