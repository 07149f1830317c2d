// The fast deep-water Green function: region by region as green/deep_water.hpp describes.
// Every region is a fixed amount of straight-line arithmetic: one table lookup, Chebyshev
// values by the short product chain of chebyshev_series.hpp, no loops that depend on the point.
#include "green/deep_water.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>

#include "green/deep_water_tables.hpp"

namespace hydrobem::green {
namespace {

using std::numbers::pi;
using namespace detail;  // the tables, their layout and constants
using Tables = DeepWaterTables;

const Tables& tables() { return deep_water_tables(); }

// J_ν and Y_ν (ν = 0, 1) for x ≥ 24 by Hankel's asymptotic expansion (A&S 9.2.5, 9.2.6, 9.2.9,
// 9.2.10): J = √(2/πx)(P cos χ − Q sin χ), Y = √(2/πx)(P sin χ + Q cos χ), χ = x − (ν/2 + 1/4)π,
// P = Σ_{k even} (−1)^{k/2} a_k, Q = Σ_{k odd} (−1)^{(k−1)/2} a_k,
// a_k = Π_{j=1..k} (4ν² − (2j − 1)²) / (k! (8x)^k), up to k = 7: the first term left out,
// a_8, is below 1e-10 at x = 24 and below 1e-16 at x = 128, where the kernel starts using it.
struct HankelCoefficients {
  std::array<double, 4> p, q;  // P = Σ p_i x^{−2i},  Q = Σ q_i x^{−2i−1}
};
constexpr HankelCoefficients hankel_coefficients(int nu) {
  const double m = 4.0 * nu * nu;
  HankelCoefficients c{};
  double term = 1.0;
  c.p[0] = 1.0;
  for (int k = 1; k <= 7; ++k) {
    term *= (m - (2 * k - 1) * (2 * k - 1)) / (8.0 * k);
    if (k % 2 == 0) c.p[k / 2] = (k % 4 == 0 ? term : -term);
    else c.q[k / 2] = (k % 4 == 1 ? term : -term);
  }
  return c;
}
constexpr HankelCoefficients hankel0 = hankel_coefficients(0), hankel1 = hankel_coefficients(1);

double cubic(const std::array<double, 4>& c, double z) {
  const double z2 = z * z;
  return (c[0] + c[1] * z) + z2 * (c[2] + c[3] * z);
}

struct FarBessel {
  double J0, J1, Y0, Y1;
};
FarBessel far_bessel(double x) {
  const double inv_x = 1.0 / x, z = inv_x * inv_x;
  const double P0 = cubic(hankel0.p, z), Q0 = inv_x * cubic(hankel0.q, z);
  const double P1 = cubic(hankel1.p, z), Q1 = inv_x * cubic(hankel1.q, z);
  // cos χ0 and sin χ0 (χ0 = x − π/4) from cos x and sin x, without rounding x − π/4;
  // √(2/πx)/√2 = 1/√(πx) folds in the 1/√2 of the angle sum.
  const double cos_x = std::cos(x), sin_x = std::sin(x);
  const double scale = std::sqrt(inv_x * (1.0 / pi));
  const double c = scale * (cos_x + sin_x), s = scale * (sin_x - cos_x);
  // χ1 = χ0 − π/2: cos χ1 = sin χ0, sin χ1 = −cos χ0.
  return {P0 * c - Q0 * s, P1 * s + Q1 * c, P0 * s + Q0 * c, -P1 * c + Q1 * s};
}

// Derivatives false: Y1 left 0.
template <bool Derivatives = true>
FarBessel far_bessel(const Tables& t, double X) {
  const auto& series = t.far_bessel[static_cast<int>(X - table_size)];
  if constexpr (Derivatives) {
    const auto [J0, J1, Y0, Y1] = series(X);
    return {J0, J1, Y0, Y1};
  } else {
    const auto [J0, J1, Y0] = series.leading<3>(X);
    return {J0, J1, Y0, 0.0};
  }
}

// The regions below: with Derivatives false only F is computed (dF_dX, dF_dY left 0), by the same
// operations as with them, so F has the same bits either way.
template <bool Derivatives>
DeepWaterKernel near_field(const Tables& t, double X, double Y, double rho) {
  if (rho == 0.0) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {{-inf, -2.0 * pi}, 0.0, {inf, 2.0 * pi}};
  }
  const double decay = std::exp(-Y);
  const auto [J0, J1] = bessel_j0_j1<Derivatives>(t, X);
  const double inv_rho = 1.0 / rho, mu = Y * inv_rho;
  const int radial = std::min(static_cast<int>(rho * (near_pieces / near_radius)), near_pieces - 1);
  const int angular = std::min(static_cast<int>(mu * near_mu_pieces), near_mu_pieces - 1);
  const auto& series = t.near[radial * near_mu_pieces + angular];
  const double log_rho = std::log(rho);
  DeepWaterKernel k;
  if constexpr (!Derivatives) {
    const double decay_J0 = decay * J0;
    k.F = {series.leading<1>(rho, mu)[0] - 2.0 * decay_J0 * log_rho, -2.0 * pi * decay_J0};
    return k;
  }
  const auto [S, S_X] = series(rho, mu);
  const double decay_J0 = decay * J0;
  k.F = {S - 2.0 * decay_J0 * log_rho, -2.0 * pi * decay_J0};
  k.dF_dX = {X * inv_rho * (S_X - 2.0 * decay_J0 / (Y + rho)) + 2.0 * decay * J1 * log_rho,
             2.0 * pi * decay * J1};
  k.dF_dY = -k.F - 2.0 * inv_rho;
  return k;
}

template <bool Derivatives>
DeepWaterKernel middle_field(const Tables& t, double X, double Y, double rho) {
  const double decay = std::exp(-Y);
  const auto [J0, J1] = bessel_j0_j1<Derivatives>(t, X);
  const int i = std::min(static_cast<int>(X * (1.0 / square)), squares - 1);
  const int j = std::min(static_cast<int>(Y * (1.0 / square)), squares - 1);
  const auto& series = t.middle[i * squares + j];
  DeepWaterKernel k;
  if constexpr (!Derivatives) {
    k.F = {series.leading<1>(X, Y)[0], -2.0 * pi * decay * J0};
    return k;
  }
  const auto [F, F_X] = series(X, Y);
  k.F = {F, -2.0 * pi * decay * J0};
  k.dF_dX = {F_X, 2.0 * pi * decay * J1};
  k.dF_dY = -k.F - 2.0 / rho;
  return k;
}

// ρ ≥ 24: Re F = N − 2π e^{−Y} Y0(X) with N from its table; F_Y = −F − 2/ρ holds for N and
// for the oscillatory part separately (e^{−Y} Y0 and e^{−Y} J0 satisfy f_Y = −f).
template <bool Derivatives>
DeepWaterKernel far_field(const Tables& t, double X, double Y, double rho) {
  const double inv_rho = 1.0 / rho, far_t = table_size * inv_rho, mu = Y * inv_rho;
  const int radial = std::min(static_cast<int>(far_t * far_t_pieces), far_t_pieces - 1);
  const int angular = std::min(static_cast<int>(mu * far_mu_pieces), far_mu_pieces - 1);
  const auto& series = t.far[radial * far_mu_pieces + angular];
  const auto [g, h] = Derivatives ? series(far_t, mu) : std::array{series.leading<1>(far_t, mu)[0], 0.0};
  const double N = -2.0 * g * inv_rho, N_X = 2.0 * X * h * inv_rho * inv_rho * inv_rho;
  const double decay = std::exp(-Y);
  DeepWaterKernel k;
  if (X >= table_size) {
    const FarBessel b = X < far_bessel_size ? far_bessel<Derivatives>(t, X) : far_bessel(X);
    // −2π e^{−Y} (Y0 + i J0) = −2πi e^{−Y} H0^(2)(X): the outgoing wave.
    k.F = {N - 2.0 * pi * decay * b.Y0, -2.0 * pi * decay * b.J0};
    k.dF_dX = {N_X + 2.0 * pi * decay * b.Y1, 2.0 * pi * decay * b.J1};
  } else {
    // Y ≥ 24: the series is taken for Re F itself; the terms e^{−Y} (Y0, A)(X) it leaves out are
    // below 1e-8 of |F| (e^{−24} < 4e-11); the imaginary part is kept exactly.
    const auto [J0, J1] = bessel_j0_j1<Derivatives>(t, X);
    k.F = {N, -2.0 * pi * decay * J0};
    k.dF_dX = {N_X, 2.0 * pi * decay * J1};
  }
  if constexpr (Derivatives) k.dF_dY = -k.F - 2.0 * inv_rho;
  return k;
}

template <bool Derivatives>
DeepWaterKernel kernel(double X, double Y) {
  const Tables& t = tables();
  const double rho = std::sqrt(X * X + Y * Y);
  if (X >= table_size || Y >= table_size) return far_field<Derivatives>(t, X, Y, rho);
  if (X < near_size && Y < near_size) return near_field<Derivatives>(t, X, Y, rho);
  return middle_field<Derivatives>(t, X, Y, rho);
}

}  // namespace

namespace detail {
template <bool Derivatives>
std::array<double, 4> far_bessel_j_y(double X) {
  const FarBessel b = X < far_bessel_size ? far_bessel<Derivatives>(tables(), X) : far_bessel(X);
  return {b.J0, b.J1, b.Y0, b.Y1};
}
template std::array<double, 4> far_bessel_j_y<true>(double);
template std::array<double, 4> far_bessel_j_y<false>(double);

// The tables fitted at build time (green/deep_water_tables.hpp), copied once into place.
const DeepWaterTables& deep_water_tables() {
  static const std::unique_ptr<const DeepWaterTables> instance = [] {
    auto t = std::make_unique<DeepWaterTables>();
    std::memcpy(static_cast<void*>(t.get()), deep_water_table_data.data(), sizeof(DeepWaterTables));
    return t;
  }();
  return *instance;
}
}  // namespace detail

DeepWaterKernel deep_water_kernel(double X, double Y) { return kernel<true>(X, Y); }

std::complex<double> deep_water_kernel_value(double X, double Y) { return kernel<false>(X, Y).F; }

std::array<double, 2> bessel_j0_j1(double x) {
  const Tables& t = tables();
  if (x < table_size) return bessel_j0_j1(t, x);
  const FarBessel b = x < far_bessel_size ? far_bessel(t, x) : far_bessel(x);
  return {b.J0, b.J1};
}

std::complex<double> deep_water_wave_green(double R, double v, double K) {
  return K * deep_water_kernel_value(K * R, -K * v);
}

WaveTerms deep_water_wave_terms(const DeepWaterKernel& k, double K) {
  const double K2 = K * K;
  return {K * k.F, K2 * k.dF_dX, -K2 * k.dF_dY};
}

WaveTerms deep_water_wave_terms(double R, double v, double K) {
  return deep_water_wave_terms(deep_water_kernel(K * R, -K * v), K);
}

GreenValue deep_water_wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  // The gradient of to_green_value (green/wave_green.hpp), with R computed once.
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::sqrt(dx * dx + dy * dy);
  const WaveTerms terms = deep_water_wave_terms(R, x.z() + xi.z(), K);
  GreenValue g{terms.G, Eigen::Vector3cd::Zero()};
  if (R > 0.0) {
    const double inv_R = 1.0 / R;
    g.gradient.x() = terms.dG_dR * (dx * inv_R);
    g.gradient.y() = terms.dG_dR * (dy * inv_R);
  }
  g.gradient.z() = terms.dG_dv;
  return g;
}

GreenValue deep_water_green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  GreenValue g = deep_water_wave_part(x, xi, K);
  const GreenValue rankine = rankine_source_and_image(x, xi);
  g.G += rankine.G;
  g.gradient += rankine.gradient;
  return g;
}

}  // namespace hydrobem::green
