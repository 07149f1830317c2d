#pragma once
// Discrete Fourier transforms of real records (FFTW) in the convention every hydrobem spectrum
// uses: the record x_n = x(n dt), n = 0..N-1, is
//
//   x_n = (1/N) sum_k Y_k e^{+i w_k t_n},   Y_k = sum_n x_n e^{-i w_k t_n},   w_k = 2 pi k / (N dt),
//
// so a harmonic Re{A e^{iwt}} on a bin gives Y_k = (N/2) A: ratios of two transforms at one bin are
// complex transfer functions in the e^{iwt} convention of DESIGN.md. Only bins k = 0..N/2 are kept.
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace hydrobem::experiments {

using ComplexVector = std::vector<std::complex<double>>;

// Y_k, k = 0..length/2, of x zero-padded (or cut) to `length` samples.
ComplexVector real_fft(const Eigen::VectorXd& x, Eigen::Index length);

// x_n, n = 0..length-1, from Y_k, k = 0..length/2 (the imaginary parts of Y_0 and, for even
// length, Y_{length/2} are ignored: the signal is real).
Eigen::VectorXd inverse_real_fft(const ComplexVector& bins, Eigen::Index length);

// The one-sided amplitude spectrum of x (its N samples, no padding, no window), k = 0..N/2:
// a_k = 2 |Y_k| / N for 0 < k < N/2, and |Y_k| / N for the bins without a negative-frequency
// twin, k = 0 (the mean) and, for even N, k = N/2 (Nyquist). So a harmonic a cos(w_k t + phi) on
// a bin 0 < k < N/2 gives a_k = a, and a constant c gives a_0 = |c| (from the convention above:
// Y_k = (N/2) A on such a bin, Y_0 = N c; at Nyquist only a cos(pi n) is seen, Y_{N/2} = N a).
std::vector<double> amplitude_spectrum(const Eigen::VectorXd& x);

// The smallest power of two >= 2 n: zero padding that keeps a non-causal kernel from wrapping.
Eigen::Index padded_length(Eigen::Index n);

// w_k = 2 pi k / (length step) (rad/s).
double bin_frequency(Eigen::Index k, Eigen::Index length, double step);

// Band-limited (spectral) interpolation to `factor` times as many samples per unit time: the
// record zero-padded to padded_length(n), its spectrum extended with zeros, transformed back and
// cut to n * factor samples (the first sample is kept at t = 0).
Eigen::VectorXd upsample(const Eigen::VectorXd& x, int factor);

// x minus its least-squares line a + b n.
Eigen::VectorXd remove_linear_trend(const Eigen::VectorXd& x);

}  // namespace hydrobem::experiments
