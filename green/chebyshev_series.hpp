#pragma once
// Chebyshev series on rectangles, fitted at Chebyshev points of the first kind and evaluated by
// explicit polynomial values (Trefethen 2013, "Approximation Theory and Approximation Practice",
// ch. 3–4: interpolation in these points converges geometrically for analytic functions).
// Used by the deep-water Green function's tables, fitted at build time (green/deep_water_tables.hpp).
// Several functions of the same variables share one series object, so one evaluation of the
// polynomial values T_k serves them all.
//
// Evaluation is written for speed in the inner loop of the panel code: the coefficients of the
// F functions are interleaved ([j][k][m]), so the sums run over M·F independent lanes that the
// compiler keeps in vector registers; the loops have compile-time lengths and are unrolled
// (without the unrolling GCC 12 keeps the partial sums in memory: 2–3 times slower).
#include <array>
#include <cmath>
#include <numbers>

namespace hydrobem::green::detail {

// T_0(t) ... T_{N−1}(t) by the product identity 2 T_a T_b = T_{a+b} + T_{b−a} (b ≥ a; Mason &
// Handscomb 2003, "Chebyshev Polynomials", §2.4) with a = ⌊k/2⌋, b = k − a:
//   T_{2a} = 2 T_a² − 1,   T_{2a+1} = 2 T_a T_{a+1} − t.
// The same values as the three-term recurrence T_{k+1} = 2t T_k − T_{k−1}, but T_k depends on
// T_{⌈k/2⌉} rather than on T_{k−1}: a chain of ⌈log2 N⌉ multiplications instead of N − 2, which
// is what a series evaluation waits on (the terms themselves are independent).
template <int N>
inline void chebyshev_values(double t, std::array<double, N>& T) {
  static_assert(N >= 2);
  T[0] = 1.0;
  T[1] = t;
#pragma GCC unroll 32
  for (int k = 2; k < N; ++k) {
    const int a = k / 2, b = k - a;
    T[k] = 2.0 * T[a] * T[b] - T[b - a];
  }
}

// The k-th of N Chebyshev points of the first kind on [−1, 1].
inline double chebyshev_point(int k, int N) {
  return std::cos(std::numbers::pi * (k + 0.5) / N);
}

// The weight of T_j in the discrete Chebyshev transform of N point values (Trefethen 2013, ch. 3).
inline double transform_weight(int j, int N) { return (j == 0 ? 1.0 : 2.0) / N; }

// F functions of one variable on [a, b], each a Chebyshev series of N terms.
template <int N, int F>
class ChebyshevSeries1D {
 public:
  ChebyshevSeries1D() = default;
  // f(x) returns std::array<double, F>.
  template <class Function>
  void fit(double a, double b, const Function& f) {
    center_ = 0.5 * (a + b);
    inverse_half_ = 2.0 / (b - a);
    coefficients_ = {};
    std::array<double, N> T;
    for (int i = 0; i < N; ++i) {
      const double t = chebyshev_point(i, N);
      const std::array<double, F> value = f(center_ + t / inverse_half_);
      chebyshev_values<N>(t, T);
      for (int j = 0; j < N; ++j)
        for (int m = 0; m < F; ++m) coefficients_[j][m] += value[m] * T[j] * transform_weight(j, N);
    }
  }
  std::array<double, F> operator()(double x) const { return leading<F>(x); }
  // The first G of the F functions only (the same sums, in the same order, as operator()).
  template <int G>
  std::array<double, G> leading(double x) const {
    static_assert(1 <= G && G <= F);
    std::array<double, N> T;
    chebyshev_values<N>((x - center_) * inverse_half_, T);
    std::array<double, G> out{};
#pragma GCC unroll 32
    for (int j = 0; j < N; ++j)
#pragma GCC unroll 8
      for (int m = 0; m < G; ++m) out[m] += coefficients_[j][m] * T[j];
    return out;
  }

 private:
  double center_ = 0.0;
  double inverse_half_ = 1.0;
  std::array<std::array<double, F>, N> coefficients_{};
};

// F functions of two variables on [ax, bx] × [ay, by], each a tensor Chebyshev series N × M.
template <int N, int M, int F>
class ChebyshevSeries2D {
 public:
  ChebyshevSeries2D() = default;
  // f(x, y) returns std::array<double, F>.
  template <class Function>
  void fit(double ax, double bx, double ay, double by, const Function& f) {
    center_x_ = 0.5 * (ax + bx);
    inverse_half_x_ = 2.0 / (bx - ax);
    center_y_ = 0.5 * (ay + by);
    inverse_half_y_ = 2.0 / (by - ay);
    coefficients_ = {};
    std::array<double, N> Tx;
    std::array<double, M> Ty;
    for (int i = 0; i < N; ++i) {
      const double t = chebyshev_point(i, N);
      chebyshev_values<N>(t, Tx);
      for (int l = 0; l < M; ++l) {
        const double s = chebyshev_point(l, M);
        chebyshev_values<M>(s, Ty);
        const std::array<double, F> value =
            f(center_x_ + t / inverse_half_x_, center_y_ + s / inverse_half_y_);
        for (int j = 0; j < N; ++j)
          for (int k = 0; k < M; ++k) {
            const double w = Tx[j] * transform_weight(j, N) * Ty[k] * transform_weight(k, M);
            for (int m = 0; m < F; ++m) coefficients_[j][k * F + m] += value[m] * w;
          }
      }
    }
  }
  std::array<double, F> operator()(double x, double y) const { return leading<F>(x, y); }
  // The first G of the F functions only: the same sums, in the same order, as operator()'s first
  // G outputs (so the same bits), for G/F of the multiplications.
  template <int G>
  std::array<double, G> leading(double x, double y) const {
    static_assert(1 <= G && G <= F);
    std::array<double, N> Tx;
    std::array<double, M> Ty;
    chebyshev_values<N>((x - center_x_) * inverse_half_x_, Tx);
    chebyshev_values<M>((y - center_y_) * inverse_half_y_, Ty);
    // acc[k G + m] = Σ_j c_jkm T_j(x): M·G independent lanes; then the short sums over k.
    std::array<double, M * G> acc{};
#pragma GCC unroll 32
    for (int j = 0; j < N; ++j)
#pragma GCC unroll 32
      for (int k = 0; k < M; ++k)
#pragma GCC unroll 8
        for (int m = 0; m < G; ++m) acc[k * G + m] += Tx[j] * coefficients_[j][k * F + m];
    std::array<double, G> out{};
#pragma GCC unroll 32
    for (int k = 0; k < M; ++k)
#pragma GCC unroll 8
      for (int m = 0; m < G; ++m) out[m] += acc[k * G + m] * Ty[k];
    return out;
  }

 private:
  double center_x_ = 0.0, inverse_half_x_ = 1.0, center_y_ = 0.0, inverse_half_y_ = 1.0;
  std::array<std::array<double, M * F>, N> coefficients_{};
};

}  // namespace hydrobem::green::detail
