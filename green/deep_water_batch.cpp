// The batched deep-water kernel (green/deep_water_batch.hpp): the regions of green/deep_water.cpp,
// lane by lane the same operations in the same order.
#include "green/deep_water_batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "green/deep_water_tables.hpp"

namespace hydrobem::green {
namespace {

using std::numbers::pi;
using namespace detail;
using NearSeries = ChebyshevSeries2D<near_terms, near_terms, 2>;
using MiddleSeries = ChebyshevSeries2D<middle_terms, middle_terms, 2>;
using FarSeries = ChebyshevSeries2D<far_terms, far_terms, 2>;

// One series at n points (x[i], y[i]): out0[i] (and out1[i] when G = 2) = series.leading<G>(x[i],
// y[i]). The loop runs in SIMD lanes with the coefficients shared; each lane's sums are the
// scalar evaluation's, in its order.
template <int G, class Series>
inline void series_at_points(const Series& series, const double* x, const double* y, int n,
                             double* out0, double* out1) {
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const std::array<double, G> v = series.template leading<G>(x[i], y[i]);
    out0[i] = v[0];
    if constexpr (G == 2) out1[i] = v[1];
  }
}

// series_at_points with both series values (out1 given) or the first alone (out1 null): one
// function per series kind, its loop cloned for AVX-512, AVX2 and the baseline.
#define HYDROBEM_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), flatten))
template <class Series>
inline void series_values(const Series& s, const double* x, const double* y, int n, double* out0,
                          double* out1) {
  if (out1) series_at_points<2>(s, x, y, n, out0, out1);
  else series_at_points<1>(s, x, y, n, out0, nullptr);
}
HYDROBEM_SIMD_CLONES void near_series(const NearSeries& s, const double* x, const double* y, int n,
                                      double* out0, double* out1) {
  series_values(s, x, y, n, out0, out1);
}
HYDROBEM_SIMD_CLONES void middle_series(const MiddleSeries& s, const double* x, const double* y,
                                        int n, double* out0, double* out1) {
  series_values(s, x, y, n, out0, out1);
}
HYDROBEM_SIMD_CLONES void far_series(const FarSeries& s, const double* x, const double* y, int n,
                                     double* out0, double* out1) {
  series_values(s, x, y, n, out0, out1);
}
#undef HYDROBEM_SIMD_CLONES

// The pieces a point's series lies in: near_pieces x near_mu_pieces of the near field, then the
// squares x squares of the middle, then far_t_pieces x far_mu_pieces of the far field; kScalar for
// the points the scalar kernel takes (rho = 0).
constexpr int kNearKeys = near_pieces * near_mu_pieces;
constexpr int kFarKeys = kNearKeys + squares * squares;
constexpr int kKeys = kFarKeys + far_t_pieces * far_mu_pieces;
constexpr int kScalar = -1;

template <bool Derivatives>
void evaluate_batch(DeepWaterKernelBatch& b) {
  constexpr int cap = DeepWaterKernelBatch::kCapacity;
  const DeepWaterTables& t = deep_water_tables();
  const int n = b.count;
  // Per point (index i): what the scalar regions compute before their series.
  alignas(64) double rho[cap], decay[cap], J0[cap], J1[cap], Y0[cap], Y1[cap], log_rho[cap],
      inv_rho[cap], mu[cap], far_t[cap];
  std::array<int, cap> key;
  std::array<int, kKeys + 1> start{};
  for (int i = 0; i < n; ++i) {
    const double X = b.X[i], Y = b.Y[i];
    rho[i] = std::sqrt(X * X + Y * Y);
    const bool far = X >= table_size || Y >= table_size;
    const bool near = !far && X < near_size && Y < near_size;
    if (near && rho[i] == 0.0) {
      key[i] = kScalar;
      const DeepWaterKernel k = Derivatives ? deep_water_kernel(X, Y)
                                            : DeepWaterKernel{deep_water_kernel_value(X, Y), {}, {}};
      b.F_re[i] = k.F.real(), b.F_im[i] = k.F.imag();
      if constexpr (Derivatives) {
        b.F_X_re[i] = k.dF_dX.real(), b.F_X_im[i] = k.dF_dX.imag();
        b.F_Y_re[i] = k.dF_dY.real(), b.F_Y_im[i] = k.dF_dY.imag();
      }
      continue;
    }
    if (far) {  // green/deep_water.cpp far_field, before its series
      inv_rho[i] = 1.0 / rho[i];
      far_t[i] = table_size * inv_rho[i];
      mu[i] = Y * inv_rho[i];
      const int radial = std::min(static_cast<int>(far_t[i] * far_t_pieces), far_t_pieces - 1);
      const int angular = std::min(static_cast<int>(mu[i] * far_mu_pieces), far_mu_pieces - 1);
      key[i] = kFarKeys + radial * far_mu_pieces + angular;
      decay[i] = std::exp(-Y);
      if (X >= table_size) {
        const auto [j0, j1, y0, y1] = far_bessel_j_y<Derivatives>(X);
        J0[i] = j0, J1[i] = j1, Y0[i] = y0, Y1[i] = y1;
      } else {
        const auto [j0, j1] = bessel_j0_j1<Derivatives>(t, X);
        J0[i] = j0, J1[i] = j1;
      }
      ++start[static_cast<std::size_t>(key[i]) + 1];
      continue;
    }
    decay[i] = std::exp(-Y);
    const auto [j0, j1] = bessel_j0_j1<Derivatives>(t, X);
    J0[i] = j0, J1[i] = j1;
    if (near) {
      inv_rho[i] = 1.0 / rho[i];
      mu[i] = Y * inv_rho[i];
      const int radial = std::min(static_cast<int>(rho[i] * (near_pieces / near_radius)), near_pieces - 1);
      const int angular = std::min(static_cast<int>(mu[i] * near_mu_pieces), near_mu_pieces - 1);
      key[i] = radial * near_mu_pieces + angular;
      log_rho[i] = std::log(rho[i]);
    } else {
      const int si = std::min(static_cast<int>(X * (1.0 / square)), squares - 1);
      const int sj = std::min(static_cast<int>(Y * (1.0 / square)), squares - 1);
      key[i] = kNearKeys + si * squares + sj;
    }
    ++start[static_cast<std::size_t>(key[i]) + 1];
  }
  // Counting sort of the series points by piece: sorted position s holds point order[s].
  for (int k = 0; k < kKeys; ++k) start[k + 1] += start[k];
  std::array<int, kKeys + 1> next = start;
  alignas(64) double u[cap], w[cap], S[cap], S_X[cap];
  std::array<int, cap> order;
  for (int i = 0; i < n; ++i) {
    if (key[i] == kScalar) continue;
    const int s = next[static_cast<std::size_t>(key[i])]++;
    order[s] = i;
    const bool middle = key[i] >= kNearKeys && key[i] < kFarKeys;
    u[s] = middle ? b.X[i] : key[i] < kNearKeys ? rho[i] : far_t[i];
    w[s] = middle ? b.Y[i] : mu[i];
  }
  double* const second = Derivatives ? S_X : nullptr;  // the series' second value, when wanted
  for (int k = 0; k < kKeys; ++k) {
    const int s0 = start[k], m = start[k + 1] - s0;
    if (m == 0) continue;
    double* const out1 = second ? second + s0 : nullptr;
    if (k < kNearKeys) near_series(t.near[k], u + s0, w + s0, m, S + s0, out1);
    else if (k < kFarKeys) middle_series(t.middle[k - kNearKeys], u + s0, w + s0, m, S + s0, out1);
    else far_series(t.far[k - kFarKeys], u + s0, w + s0, m, S + s0, out1);
  }
  // The regions' formulas (green/deep_water.cpp near_field, middle_field, far_field), written as
  // there rather than shared: sharing them through a per-point structure, inlined in both files,
  // made the scalar kernel 25 % slower (measured, 24 Dec 2026); tests/green/deep_water_batch_test.cpp
  // holds the two to the same bits.
  for (int s = 0; s < start[kKeys]; ++s) {
    const int i = order[s];
    const double X = b.X[i], Y = b.Y[i];
    std::complex<double> F, F_X;
    if (key[i] >= kFarKeys) {
      // Re F = N - 2 pi e^{-Y} Y0(X) (Y0 left out for X < 24: Y >= 24 there).
      const double g = S[s], h = Derivatives ? S_X[s] : 0.0;
      const double N = -2.0 * g * inv_rho[i];
      const double N_X = 2.0 * X * h * inv_rho[i] * inv_rho[i] * inv_rho[i];
      if (X >= table_size) {
        F = {N - 2.0 * pi * decay[i] * Y0[i], -2.0 * pi * decay[i] * J0[i]};
        F_X = {N_X + 2.0 * pi * decay[i] * Y1[i], 2.0 * pi * decay[i] * J1[i]};
      } else {
        F = {N, -2.0 * pi * decay[i] * J0[i]};
        F_X = {N_X, 2.0 * pi * decay[i] * J1[i]};
      }
      if constexpr (Derivatives) {
        const std::complex<double> F_Y = -F - 2.0 * inv_rho[i];
        b.F_Y_re[i] = F_Y.real(), b.F_Y_im[i] = F_Y.imag();
      }
    } else if (key[i] < kNearKeys) {
      const double decay_J0 = decay[i] * J0[i];
      F = {S[s] - 2.0 * decay_J0 * log_rho[i], -2.0 * pi * decay_J0};
      if constexpr (Derivatives) {
        F_X = {X * inv_rho[i] * (S_X[s] - 2.0 * decay_J0 / (Y + rho[i])) +
                   2.0 * decay[i] * J1[i] * log_rho[i],
               2.0 * pi * decay[i] * J1[i]};
        const std::complex<double> F_Y = -F - 2.0 * inv_rho[i];
        b.F_Y_re[i] = F_Y.real(), b.F_Y_im[i] = F_Y.imag();
      }
    } else {
      F = {S[s], -2.0 * pi * decay[i] * J0[i]};
      if constexpr (Derivatives) {
        F_X = {S_X[s], 2.0 * pi * decay[i] * J1[i]};
        const std::complex<double> F_Y = -F - 2.0 / rho[i];
        b.F_Y_re[i] = F_Y.real(), b.F_Y_im[i] = F_Y.imag();
      }
    }
    b.F_re[i] = F.real(), b.F_im[i] = F.imag();
    if constexpr (Derivatives) b.F_X_re[i] = F_X.real(), b.F_X_im[i] = F_X.imag();
  }
}

}  // namespace

void evaluate(DeepWaterKernelBatch& batch) { evaluate_batch<true>(batch); }

void evaluate_values(DeepWaterKernelBatch& batch) { evaluate_batch<false>(batch); }

}  // namespace hydrobem::green
