// The finite-depth Green function: John's eigenfunction series far, the integral form minus
// deep water near, and the fast evaluation from tables (green/finite_depth.hpp states all
// three and their sources).
#include "green/finite_depth.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "green/deep_water.hpp"
#include "green/finite_depth_bessel.hpp"
#include "green/finite_depth_tables.hpp"
#include "green/gauss_legendre_20.hpp"

namespace hydrobem::green {
namespace {

using std::numbers::pi;
using Complex = std::complex<double>;

constexpr int evanescent_roots = 80;
// The fast far field (R ≥ 4h) keeps evanescent terms down to this many 1/h.
constexpr double far_field_terms_below = 1e-10;

// 20-point Gauss–Legendre (green/gauss_legendre_20.hpp).
constexpr const double (&gl_node)[10] = gl20_node;
constexpr const double (&gl_weight)[10] = gl20_weight;

// cosh(k(z + h)) / cosh(k h) without overflow, −h ≤ z ≤ 0, k ≥ 0.
double cosh_ratio(double k, double z, double h) {
  return (std::exp(k * z) + std::exp(-k * (z + 2.0 * h))) / (1.0 + std::exp(-2.0 * k * h));
}
double sinh_ratio(double k, double z, double h) {
  return (std::exp(k * z) - std::exp(-k * (z + 2.0 * h))) / (1.0 + std::exp(-2.0 * k * h));
}

}  // namespace

FiniteDepthGreen::FiniteDepthGreen(double K, double depth)
    : K_(K), depth_(depth), k0_(core::wave_number_from_deep(K, depth)) {
  HYDROBEM_VERIFY(K > 0.0, "K = " << K);
  HYDROBEM_VERIFY(std::isfinite(depth), "finite depth needed, got " << depth);
  const double h = depth, k0h = k0_ * h;
  // C0 = (k0² − K²)/((k0² − K²)h + K) with k0² − K² = k0² sech²(k0 h).
  const double sech = 1.0 / std::cosh(std::min(k0h, 350.0));
  C0_ = k0_ * k0_ * sech * sech / (k0_ * k0_ * sech * sech * h + K);
  // k_n h = nπ − δ with (nπ − δ) tan δ = K h, δ ∈ (0, π/2): increasing in δ, so bisection
  // brackets it and Newton finishes.
  const double kappa = K * h;
  for (int n = 1; n <= evanescent_roots; ++n) {
    double lo = 0.0, hi = 0.5 * pi, d = std::atan(kappa / (n * pi));
    for (int i = 0; i < 100; ++i) {
      const double f = (n * pi - d) * std::tan(d) - kappa;
      (f > 0.0 ? hi : lo) = d;
      const double c = std::cos(d);
      const double df = -std::tan(d) + (n * pi - d) / (c * c);
      double next = d - f / df;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - d) <= 1e-16 * n * pi) {
        d = next;
        break;
      }
      d = next;
    }
    const double kn = (n * pi - d) / h;
    k_.push_back(kn);
    C_.push_back((kn * kn + K * K) / ((kn * kn + K * K) * h - K));
  }
  amplitude_ = k0_ * k0_ / (k0_ * k0_ * sech * sech * h + K);
  decay_ = std::exp(-2.0 * k0h);
  remainder_ = std::make_shared<const detail::FiniteDepthRemainder>(K, h, k0_);
}

FiniteDepthWaveTerms FiniteDepthGreen::eigenfunction_series(double R, double z, double zeta) const {
  const double h = depth_;
  // Propagating mode: −2π C0 cosh k0(z+h) cosh k0(ζ+h) [Y0 + i J0](k0 R); C0 cosh cosh formed
  // from the ratios cosh(k0(z+h))/cosh(k0h) so that it never overflows.
  const double sech = 1.0 / std::cosh(std::min(k0_ * h, 350.0));
  const double amplitude = k0_ * k0_ / (k0_ * k0_ * sech * sech * h + K_);  // C0 cosh²(k0h)
  const double cz = cosh_ratio(k0_, z, h), cx = cosh_ratio(k0_, zeta, h), sz = sinh_ratio(k0_, z, h);
  const double x = k0_ * R;
  const Complex H0(std::cyl_neumann(0.0, x), std::cyl_bessel_j(0.0, x));  // Y0 + i J0
  const Complex H1(std::cyl_neumann(1.0, x), std::cyl_bessel_j(1.0, x));  // Y1 + i J1
  Complex G = -2.0 * pi * amplitude * cz * cx * H0;
  Complex dG_dR = 2.0 * pi * amplitude * cz * cx * k0_ * H1;
  Complex dG_dz = -2.0 * pi * amplitude * k0_ * sz * cx * H0;
  // Evanescent modes: 4 Σ C_n cos k_n(z+h) cos k_n(ζ+h) K0(k_n R), until below 1e-12 of 1/h.
  for (std::size_t n = 0; n < k_.size(); ++n) {
    const double kn = k_[n], y = kn * R;
    if (4.0 * C_[n] * std::sqrt(pi / (2.0 * y)) * std::exp(-y) < 1e-12 / h) break;
    const double K0 = std::cyl_bessel_k(0.0, y), K1 = std::cyl_bessel_k(1.0, y);
    const double a = std::cos(kn * (z + h)), b = std::cos(kn * (zeta + h));
    G += 4.0 * C_[n] * a * b * K0;
    dG_dR += -4.0 * C_[n] * a * b * kn * K1;
    dG_dz += -4.0 * C_[n] * kn * std::sin(kn * (z + h)) * b * K0;
  }
  // The series is the whole G: take away 1/r + 1/r'.
  const double r = std::hypot(R, z - zeta), r_image = std::hypot(R, z + zeta);
  G -= 1.0 / r + 1.0 / r_image;
  dG_dR += R / (r * r * r) + R / (r_image * r_image * r_image);
  dG_dz += (z - zeta) / (r * r * r) + (z + zeta) / (r_image * r_image * r_image);
  return {G, dG_dR, dG_dz};
}

FiniteDepthWaveTerms FiniteDepthGreen::near_field(double R, double z, double zeta) const {
  const double h = depth_, K = K_, k0 = k0_, v = z + zeta;
  // Deep water at the same K, and the bottom image 1/r₂.
  const WaveTerms deep = deep_water_wave_terms(R, v, K);
  const double w = z + zeta + 2.0 * h, r2 = std::hypot(R, w);
  Complex G = deep.G + 1.0 / r2;
  Complex dG_dR = deep.dG_dR - R / (r2 * r2 * r2);
  Complex dG_dz = deep.dG_dv - w / (r2 * r2 * r2);

  // Residues of f_h at k0 and of f_∞ at K (see the header), for the value and the z-derivative.
  const double sech = 1.0 / std::cosh(std::min(k0 * h, 350.0));
  const double amplitude = k0 * k0 / (k0 * k0 * sech * sech * h + K);
  const double cz = cosh_ratio(k0, z, h), cx = cosh_ratio(k0, zeta, h), sz = sinh_ratio(k0, z, h);
  const double res_h = amplitude * cz * cx, res_h_z = amplitude * k0 * sz * cx;
  const double res_inf = K * std::exp(K * v), res_inf_z = K * res_inf;
  const double J0_k0 = std::cyl_bessel_j(0.0, k0 * R), J1_k0 = std::cyl_bessel_j(1.0, k0 * R);
  const double J0_K = std::cyl_bessel_j(0.0, K * R), J1_K = std::cyl_bessel_j(1.0, K * R);

  // 2 PV∫_0^L [f_h − f_∞] (J0, −k J1, and the z-derivative) dk, poles subtracted.
  const double L = (50.0 + 2.0 * k0 * h) / h;
  const int pieces = static_cast<int>(std::ceil(L * h / 4.0));
  const double piece = L / pieces;
  double I = 0.0, I_R = 0.0, I_z = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double centre = (p + 0.5) * piece, half = 0.5 * piece;
    for (int i = 0; i < 20; ++i) {
      const double k = centre + (i < 10 ? -1.0 : 1.0) * half * gl_node[i % 10];
      const double weight = half * gl_weight[i % 10];
      // f_h = (k + K) e^{−kh} cosh k(z+h) cosh k(ζ+h) / (k sinh kh − K cosh kh)
      //     = (k + K) e^{−kh} cosh(kh) c_z c_ζ / (k tanh kh − K)   (c = cosh ratio).
      const double t = std::tanh(k * h);
      const double e_ch = 0.5 * (1.0 + std::exp(-2.0 * k * h));  // e^{−kh} cosh kh
      const double common_h = (k + K) * e_ch / (k * t - K);
      const double fh = common_h * cosh_ratio(k, z, h) * cosh_ratio(k, zeta, h);
      const double fh_z = common_h * k * sinh_ratio(k, z, h) * cosh_ratio(k, zeta, h);
      const double finf = 0.5 * (k + K) * std::exp(k * v) / (k - K);
      const auto [J0, J1] = bessel_j0_j1(k * R);
      const double to_k0 = 1.0 / (k - k0), to_K = 1.0 / (k - K);
      I += weight * (fh * J0 - finf * J0 - res_h * J0_k0 * to_k0 + res_inf * J0_K * to_K);
      I_R += weight * (-(fh - finf) * k * J1 + res_h * k0 * J1_k0 * to_k0 - res_inf * K * J1_K * to_K);
      I_z += weight * ((fh_z - k * finf) * J0 - res_h_z * J0_k0 * to_k0 + res_inf_z * J0_K * to_K);
    }
  }
  // PV∫_0^L dk/(k − p) = ln((L − p)/p).
  const double log_k0 = std::log((L - k0) / k0), log_K = std::log((L - K) / K);
  I += res_h * J0_k0 * log_k0 - res_inf * J0_K * log_K;
  I_R += -res_h * k0 * J1_k0 * log_k0 + res_inf * K * J1_K * log_K;
  I_z += res_h_z * J0_k0 * log_k0 - res_inf_z * J0_K * log_K;
  // Imaginary parts: −2πi [residue terms] (e^{iωt}, outgoing), deep water's taken back.
  G += Complex(2.0 * I, -2.0 * pi * (res_h * J0_k0 - res_inf * J0_K));
  dG_dR += Complex(2.0 * I_R, 2.0 * pi * (res_h * k0 * J1_k0 - res_inf * K * J1_K));
  dG_dz += Complex(2.0 * I_z, -2.0 * pi * (res_h_z * J0_k0 - res_inf_z * J0_K));
  return {G, dG_dR, dG_dz};
}

FiniteDepthWaveTerms FiniteDepthGreen::accurate_wave_terms(double R, double z, double zeta) const {
  return R >= 0.5 * depth_ ? eigenfunction_series(R, z, zeta) : near_field(R, z, zeta);
}

namespace {
// cosh k0(z+h)/cosh k0h and sinh k0(z+h)/cosh k0h from e^{k0 z} and decay = e^{−2 k0 h}.
struct VerticalMode {
  double c, s;
};
VerticalMode vertical_mode(double k0, double z, double h, double decay) {
  const double up = std::exp(k0 * z);
  // e^{−k0(z+2h)} = decay / e^{k0 z}, unless e^{k0 z} may underflow.
  const double down = k0 * h < 300.0 ? decay / up : std::exp(-k0 * (z + 2.0 * h));
  const double scale = 1.0 / (1.0 + decay);
  return {(up + down) * scale, (up - down) * scale};
}
}  // namespace

FiniteDepthWaveAndSourceTerms FiniteDepthGreen::tabulated(double R, double z, double zeta) const {
  // Re G = Re G_∞(R, v; K) + 1/r₂ + A(R, v) + B(R, |u|); Im G = −2π C0 cosh cosh J0(k0R).
  const double h = depth_, v = z + zeta, w = v + 2.0 * h;
  const WaveTerms deep = deep_water_wave_terms(R, v, K_);
  const detail::RemainderTerms q = (*remainder_)(R, z, zeta);
  const double r2 = std::sqrt(R * R + w * w), bottom = 1.0 / (r2 * r2 * r2);
  const double bottom_v = deep.dG_dv.real() - w * bottom;
  const auto [J0, J1] = bessel_j0_j1(k0_ * R);
  const VerticalMode a = vertical_mode(k0_, z, h, decay_), b = vertical_mode(k0_, zeta, h, decay_);
  const double P = 2.0 * pi * amplitude_;
  return {{deep.G.real() + 1.0 / r2 + q.Q, -P * a.c * b.c * J0},
          {deep.dG_dR.real() - R * bottom + q.dQ_dR, P * a.c * b.c * k0_ * J1},
          {bottom_v + q.dQ_dz, -P * k0_ * a.s * b.c * J0},
          {bottom_v + q.dQ_dzeta, -P * k0_ * a.c * b.s * J0}};
}

FiniteDepthWaveAndSourceTerms FiniteDepthGreen::far_field(double R, double z, double zeta) const {
  const double h = depth_;
  // Propagating mode −2π C0 cosh k0(z+h) cosh k0(ζ+h) [Y0 + i J0](k0 R), as in the series.
  const detail::BesselJY jy = detail::bessel_jy(k0_ * R);
  const Complex H0(jy.Y0, jy.J0), H1(jy.Y1, jy.J1);
  const VerticalMode a = vertical_mode(k0_, z, h, decay_), b = vertical_mode(k0_, zeta, h, decay_);
  const double P = 2.0 * pi * amplitude_;
  Complex G = -P * a.c * b.c * H0, dG_dR = P * a.c * b.c * k0_ * H1;
  Complex dG_dz = -P * k0_ * a.s * b.c * H0, dG_dzeta = -P * k0_ * a.c * b.s * H0;
  // Evanescent modes 4 Σ C_n cos k_n(z+h) cos k_n(ζ+h) K0(k_n R); k_n R ≥ 2 here.
  double E = 0.0, E_R = 0.0, E_z = 0.0, E_zeta = 0.0;
  for (std::size_t n = 0; n < k_.size(); ++n) {
    const double kn = k_[n], y = kn * R, decay = std::exp(-y);
    if (4.0 * C_[n] * std::sqrt(pi / (2.0 * y)) * decay < far_field_terms_below / h) break;
    const detail::BesselK k = detail::scaled_bessel_k(y);
    const double K0 = k.K0 * decay, K1 = k.K1 * decay, c = 4.0 * C_[n];
    const double ca = std::cos(kn * (z + h)), sa = std::sin(kn * (z + h));
    const double cb = std::cos(kn * (zeta + h)), sb = std::sin(kn * (zeta + h));
    E += c * ca * cb * K0;
    E_R -= c * ca * cb * kn * K1;
    E_z -= c * kn * sa * cb * K0;
    E_zeta -= c * kn * ca * sb * K0;
  }
  // The series is the whole G: take away 1/r + 1/r'.
  const double r = std::hypot(R, z - zeta), r_image = std::hypot(R, z + zeta);
  const double r3 = 1.0 / (r * r * r), r_image3 = 1.0 / (r_image * r_image * r_image);
  G += E - 1.0 / r - 1.0 / r_image;
  dG_dR += E_R + R * (r3 + r_image3);
  dG_dz += E_z + (z - zeta) * r3 + (z + zeta) * r_image3;
  dG_dzeta += E_zeta - (z - zeta) * r3 + (z + zeta) * r_image3;
  return {G, dG_dR, dG_dz, dG_dzeta};
}

FiniteDepthWaveAndSourceTerms FiniteDepthGreen::wave_and_source_terms(double R, double z, double zeta) const {
  return R < detail::FiniteDepthRemainder::reach * depth_ ? tabulated(R, z, zeta) : far_field(R, z, zeta);
}

FiniteDepthWaveTerms FiniteDepthGreen::wave_terms(double R, double z, double zeta) const {
  const FiniteDepthWaveAndSourceTerms t = wave_and_source_terms(R, z, zeta);
  return {t.G, t.dG_dR, t.dG_dz};
}

GreenValue FiniteDepthGreen::wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
  return to_green_value(wave_terms(R, x.z(), xi.z()), x, xi);
}

GreenValue FiniteDepthGreen::green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  GreenValue g = wave_part(x, xi);
  const GreenValue rankine = rankine_source_and_image(x, xi);
  g.G += rankine.G;
  g.gradient += rankine.gradient;
  return g;
}

}  // namespace hydrobem::green
