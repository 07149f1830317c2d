#include "experiments/spectral.hpp"

#include <fftw3.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <utility>

#include "core/error.hpp"

namespace hydrobem::experiments {
namespace {

// FFTW plans, one per (length, direction), made once (FFTW_ESTIMATE) and kept for the program's
// life: making a plan computes its twiddle factors, which costs more than a transform of the
// same length. The planner is not thread-safe, so making one is serialised; executing a plan
// on new arrays (fftw_execute_dft_r2c / _c2r) is, so transforms may run in parallel. The arrays
// are fftw_malloc'ed, so every call meets the alignment the plan was made for.
enum class Direction { Forward, Inverse };

template <class T>
struct FftwDeleter {
  void operator()(T* p) const { fftw_free(p); }
};
using RealBuffer = std::unique_ptr<double[], FftwDeleter<double>>;
using ComplexBuffer = std::unique_ptr<fftw_complex[], FftwDeleter<fftw_complex>>;

RealBuffer real_buffer(Eigen::Index length) { return RealBuffer(fftw_alloc_real(static_cast<std::size_t>(length))); }
ComplexBuffer complex_buffer(Eigen::Index bins) { return ComplexBuffer(fftw_alloc_complex(static_cast<std::size_t>(bins))); }

// The cache destroys its plans when the program ends (a plain static map would free its nodes
// and lose the plans: LeakSanitizer's finding in the sanitized suite).
struct PlanCache {
  std::mutex mutex;
  std::map<std::pair<Eigen::Index, Direction>, fftw_plan> plans;
  PlanCache() = default;
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;
  ~PlanCache() {
    for (const auto& entry : plans)
      if (entry.second) fftw_destroy_plan(entry.second);
  }
};

fftw_plan cached_plan(Eigen::Index length, Direction direction) {
  static PlanCache cache;
  const std::lock_guard<std::mutex> lock(cache.mutex);
  fftw_plan& plan = cache.plans[{length, direction}];
  if (!plan) {
    RealBuffer real = real_buffer(length);
    ComplexBuffer spectrum = complex_buffer(length / 2 + 1);
    plan = direction == Direction::Forward
               ? fftw_plan_dft_r2c_1d(static_cast<int>(length), real.get(), spectrum.get(), FFTW_ESTIMATE)
               : fftw_plan_dft_c2r_1d(static_cast<int>(length), spectrum.get(), real.get(), FFTW_ESTIMATE);
    HYDROBEM_VERIFY(plan, "FFTW made no plan of length " << length);
  }
  return plan;
}

}  // namespace

ComplexVector real_fft(const Eigen::VectorXd& x, Eigen::Index length) {
  HYDROBEM_VERIFY(length > 0, "length " << length);
  const RealBuffer signal = real_buffer(length);
  const Eigen::Index copied = std::min(length, x.size());
  std::copy(x.data(), x.data() + copied, signal.get());
  std::fill(signal.get() + copied, signal.get() + length, 0.0);
  const Eigen::Index bins = length / 2 + 1;
  const ComplexBuffer spectrum = complex_buffer(bins);
  fftw_execute_dft_r2c(cached_plan(length, Direction::Forward), signal.get(), spectrum.get());
  ComplexVector out(static_cast<std::size_t>(bins));
  for (Eigen::Index k = 0; k < bins; ++k) out[static_cast<std::size_t>(k)] = {spectrum[k][0], spectrum[k][1]};
  return out;
}

Eigen::VectorXd inverse_real_fft(const ComplexVector& bins, Eigen::Index length) {
  HYDROBEM_VERIFY(static_cast<Eigen::Index>(bins.size()) == length / 2 + 1, "bins " << bins.size() << " for length " << length);
  const ComplexBuffer spectrum = complex_buffer(length / 2 + 1);  // c2r overwrites its input
  for (std::size_t k = 0; k < bins.size(); ++k) spectrum[k][0] = bins[k].real(), spectrum[k][1] = bins[k].imag();
  spectrum[0][1] = 0.0;
  if (length % 2 == 0) spectrum[length / 2][1] = 0.0;
  const RealBuffer signal = real_buffer(length);
  fftw_execute_dft_c2r(cached_plan(length, Direction::Inverse), spectrum.get(), signal.get());
  return Eigen::Map<const Eigen::VectorXd>(signal.get(), length) / static_cast<double>(length);
}

std::vector<double> amplitude_spectrum(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  HYDROBEM_VERIFY(n > 0, "an amplitude spectrum of no samples");
  const ComplexVector bins = real_fft(x, n);
  std::vector<double> amplitude(bins.size());
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const bool unpaired = k == 0 || (n % 2 == 0 && static_cast<Eigen::Index>(k) == n / 2);
    amplitude[k] = (unpaired ? 1.0 : 2.0) * std::abs(bins[k]) / static_cast<double>(n);
  }
  return amplitude;
}

Eigen::Index padded_length(Eigen::Index n) {
  Eigen::Index padded = 1;
  while (padded < 2 * n) padded *= 2;
  return padded;
}

double bin_frequency(Eigen::Index k, Eigen::Index length, double step) {
  return 2.0 * std::numbers::pi * static_cast<double>(k) / (static_cast<double>(length) * step);
}

Eigen::VectorXd upsample(const Eigen::VectorXd& x, int factor) {
  HYDROBEM_VERIFY(factor >= 1, "factor " << factor);
  if (factor == 1) return x;
  const Eigen::Index length = padded_length(x.size());
  ComplexVector bins = real_fft(x, length);
  const Eigen::Index fine = length * factor;
  // The Nyquist bin of the coarse record is split between +-Nyquist: half of it stays.
  bins.back() *= 0.5;
  bins.resize(static_cast<std::size_t>(fine / 2 + 1), 0.0);
  const Eigen::VectorXd y = inverse_real_fft(bins, fine) * static_cast<double>(factor);
  return y.head(x.size() * factor);
}

Eigen::VectorXd remove_linear_trend(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  if (n < 2) return x - Eigen::VectorXd::Constant(n, x.mean());
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  const double tm = t.mean(), xm = x.mean();
  const double slope = ((t.array() - tm) * (x.array() - xm)).sum() / (t.array() - tm).square().sum();
  return (x.array() - xm - slope * (t.array() - tm)).matrix();
}

}  // namespace hydrobem::experiments
