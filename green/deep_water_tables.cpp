// The fit of the deep-water kernel's tables (green/deep_water_tables.hpp): every series by
// interpolation at its Chebyshev points (green/chebyshev_series.hpp) of the slow, accurate
// evaluation (green/deep_water_quadrature.cpp) or, for the far field, of Newman's series.
#include "green/deep_water_tables.hpp"

#include <array>
#include <cmath>
#include <memory>

#include "green/deep_water.hpp"

namespace hydrobem::green::detail {
namespace {

// The non-oscillatory part of Re F for ρ ≥ 24 (Newman 1985; repeated integration by parts of
// the formula in deep_water.hpp; Re F = N − 2π e^{−Y} Y0(X)):
//   N = −2 Σ_k k! P_k(μ)/ρ^{k+1} = −2 g/ρ,   ∂N/∂X = 2 (X/ρ³) h,   ∂N/∂Y = −N − 2/ρ,
//   g = Σ_k k! P_k(μ) ρ^{−k},   h = Σ_k k! P'_{k+1}(μ) ρ^{−k},
// using (−∂_Y)^k (1/ρ) = k! P_k(μ)/ρ^{k+1} and ∂_X [P_k/ρ^{k+1}] = −(X/ρ) P'_{k+1}(μ)/ρ^{k+2}.
// The series is asymptotic: summed (at set-up only) until the terms stop decreasing or fall
// below 1e-17 of the first; at ρ = 24 the smallest term is 24!/24^24 ≈ 5e-10.
std::array<double, 2> far_non_oscillatory(double rho, double mu) {
  const double inv_rho = 1.0 / rho;
  double term = 1.0;               // k!/ρ^k
  double P_k = 1.0, P_k1 = mu;     // P_k(μ), P_{k+1}(μ)
  double dP_k = 0.0, dP_k1 = 1.0;  // P'_k(μ), P'_{k+1}(μ)
  double g = 0.0, h = 0.0;
  for (int k = 0; k < 60; ++k) {
    g += term * P_k;
    h += term * dP_k1;
    const double next = term * (k + 1) * inv_rho;
    if (next > term || next < 1e-17) break;
    term = next;
    // Bonnet: (k+2) P_{k+2} = (2k+3) μ P_{k+1} − (k+1) P_k;  P'_{k+2} = P'_k + (2k+3) P_{k+1}.
    const double P_k2 = ((2 * k + 3) * mu * P_k1 - (k + 1) * P_k) / (k + 2);
    const double dP_k2 = dP_k + (2 * k + 3) * P_k1;
    P_k = P_k1;
    P_k1 = P_k2;
    dP_k = dP_k1;
    dP_k1 = dP_k2;
  }
  return {g, h};
}

}  // namespace

std::unique_ptr<DeepWaterTables> fit_deep_water_tables() {
  auto t = std::make_unique<DeepWaterTables>();
  for (int i = 0; i < bessel_pieces; ++i)
    t->bessel[i].fit(i, i + 1.0, [](double x) {
      return std::array<double, 2>{std::cyl_bessel_j(0.0, x), std::cyl_bessel_j(1.0, x)};
    });
  for (int i = 0; i < far_bessel_pieces; ++i)
    t->far_bessel[i].fit(table_size + i, table_size + i + 1.0, [](double x) {
      return std::array<double, 4>{std::cyl_bessel_j(0.0, x), std::cyl_bessel_j(1.0, x),
                                   std::cyl_neumann(0.0, x), std::cyl_neumann(1.0, x)};
    });
  for (int i = 0; i < near_pieces * near_mu_pieces; ++i) {
    const int radial = i / near_mu_pieces, angular = i % near_mu_pieces;
    const double r0 = near_radius * radial / near_pieces, r1 = near_radius * (radial + 1) / near_pieces;
    const double m0 = double(angular) / near_mu_pieces, m1 = double(angular + 1) / near_mu_pieces;
    t->near[i].fit(r0, r1, m0, m1, [](double rho, double mu) {
      const double Y = rho * mu, X = rho * std::sqrt((1.0 - mu) * (1.0 + mu));
      const DeepWaterKernel k = deep_water_kernel_by_quadrature(X, Y);
      const double decay = std::exp(-Y), log_rho = std::log(rho);
      const double J0 = std::cyl_bessel_j(0.0, X), J1 = std::cyl_bessel_j(1.0, X);
      return std::array<double, 2>{
          k.F.real() + 2.0 * decay * J0 * log_rho,
          rho / X * (k.dF_dX.real() - 2.0 * decay * J1 * log_rho) + 2.0 * decay * J0 / (Y + rho)};
    });
  }
  for (int i = 0; i < squares; ++i)
    for (int j = 0; j < squares; ++j) {
      if (i == 0 && j == 0) continue;
      t->middle[i * squares + j].fit(square * i, square * (i + 1), square * j, square * (j + 1),
                                     [](double X, double Y) {
                                       const DeepWaterKernel k = deep_water_kernel_by_quadrature(X, Y);
                                       return std::array<double, 2>{k.F.real(), k.dF_dX.real()};
                                     });
    }
  for (int i = 0; i < far_t_pieces * far_mu_pieces; ++i) {
    const int radial = i / far_mu_pieces, angular = i % far_mu_pieces;
    t->far[i].fit(double(radial) / far_t_pieces, double(radial + 1) / far_t_pieces,
                  double(angular) / far_mu_pieces, double(angular + 1) / far_mu_pieces,
                  [](double far_t, double mu) { return far_non_oscillatory(table_size / far_t, mu); });
  }
  return t;
}

}  // namespace hydrobem::green::detail
