#include "experiments/records_rao.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "experiments/spectral.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

void check_record(const RaoRecord& r, Eigen::Index minimum) {
  if (r.gauge.elevation.size() != r.motion.size())
    throw InputError("", 0, "motion", "has " + std::to_string(r.motion.size()) + " samples, the gauge " +
                                          std::to_string(r.gauge.elevation.size()));
  if (r.motion.size() < minimum || !(r.gauge.step > 0.0))
    throw InputError("", 0, "record", "needs at least " + std::to_string(minimum) + " samples and a step > 0 s");
}

// e^{-i k d}: from "per unit elevation at the gauge" to "per unit elevation at the origin".
std::complex<double> gauge_to_origin(const RaoRecord& r, double omega, double g, double depth) {
  const double beta = r.heading_deg * kPi / 180.0;
  const double d = r.gauge.x * std::cos(beta) + r.gauge.y * std::sin(beta);
  return std::polar(1.0, -core::wave_number(omega, depth, g) * d);
}

// The standard normal quantile z with P(|Z| < z) = confidence (bisection on erf).
double two_sided_quantile(double confidence) {
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::sqrt(2.0)) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

void PeakRaoOptions::validate() const {
  if (peak_count < 1) throw InputError("", 0, "peak_count", "must be >= 1, is " + std::to_string(peak_count));
  if (!(omega_min >= 0.0 && omega_max > omega_min))
    throw InputError("", 0, "omega_max", "the band must satisfy 0 <= omega_min < omega_max");
}

void WelchOptions::validate() const {
  if (segment_length != 0 && segment_length < 16)
    throw InputError("", 0, "segment_length", "must be 0 (automatic) or >= 16 samples, is " + std::to_string(segment_length));
  if (!(overlap >= 0.0 && overlap < 1.0)) throw InputError("", 0, "overlap", "must be in [0, 1), is " + std::to_string(overlap));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("", 0, "confidence", "must be in (0, 1), is " + std::to_string(confidence));
  if (!(omega_min >= 0.0 && omega_max > omega_min))
    throw InputError("", 0, "omega_max", "the band must satisfy 0 <= omega_min < omega_max");
}

std::vector<PeakRao> peak_rao(const RaoRecord& r, double g, double depth, const PeakRaoOptions& options) {
  options.validate();
  check_record(r, 8);
  const Eigen::Index n = r.motion.size();
  const ComplexVector eta = real_fft(r.gauge.elevation.array() - r.gauge.elevation.mean(), n);
  const ComplexVector x = real_fft(r.motion.array() - r.motion.mean(), n);
  std::vector<std::size_t> bins;
  for (std::size_t k = 1; k < eta.size(); ++k) {
    const double w = bin_frequency(static_cast<Eigen::Index>(k), n, r.gauge.step);
    if (w >= options.omega_min && w <= options.omega_max && std::abs(eta[k]) > 0.0) bins.push_back(k);
  }
  const std::size_t count = std::min(bins.size(), static_cast<std::size_t>(options.peak_count));
  std::partial_sort(bins.begin(), bins.begin() + static_cast<long>(count), bins.end(),
                    [&](std::size_t a, std::size_t b) { return std::abs(eta[a]) > std::abs(eta[b]); });
  bins.resize(count);
  std::sort(bins.begin(), bins.end());
  std::vector<PeakRao> peaks;
  for (std::size_t k : bins) {
    const double w = bin_frequency(static_cast<Eigen::Index>(k), n, r.gauge.step);
    peaks.push_back({w, 2.0 * std::abs(eta[k]) / static_cast<double>(n), x[k] / eta[k] * gauge_to_origin(r, w, g, depth)});
  }
  return peaks;
}

CrossSpectralRao cross_spectral_rao(const std::vector<RaoRecord>& repeats, double g, double depth, const WelchOptions& options) {
  options.validate();
  if (repeats.empty()) throw InputError("", 0, "repeats", "no records");
  Eigen::Index shortest = std::numeric_limits<Eigen::Index>::max();
  for (const RaoRecord& r : repeats) {
    check_record(r, 16);
    if (std::abs(r.gauge.step - repeats.front().gauge.step) > 1e-9 * repeats.front().gauge.step)
      throw InputError("", 0, "step", "the repeats have different sampling steps; resample them to one");
    shortest = std::min(shortest, r.motion.size());
  }
  const double step = repeats.front().gauge.step;
  const Eigen::Index length = options.segment_length > 0 ? options.segment_length : std::max<Eigen::Index>(16, 2 * shortest / 9);
  if (length > shortest)
    throw InputError("", 0, "segment_length", std::to_string(length) + " samples is longer than the shortest repeat (" +
                                                  std::to_string(shortest) + ")");
  const Eigen::Index stride = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::llround((1.0 - options.overlap) * static_cast<double>(length))));
  // Hann window w_n = sin^2(pi n / L) (periodic form).
  Eigen::VectorXd window(length);
  for (Eigen::Index i = 0; i < length; ++i) window[i] = std::pow(std::sin(kPi * static_cast<double>(i) / static_cast<double>(length)), 2);
  const double window_power = window.squaredNorm();

  const auto bins = static_cast<std::size_t>(length / 2 + 1);
  std::vector<double> omega(bins), gee(bins, 0.0), gxx(bins, 0.0);
  std::vector<std::complex<double>> gex(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) omega[k] = bin_frequency(static_cast<Eigen::Index>(k), length, step);
  int segments = 0;
  int segments_per_repeat_min = std::numeric_limits<int>::max();
  for (const RaoRecord& r : repeats) {
    std::vector<std::complex<double>> shift(bins, 1.0);
    for (std::size_t k = 1; k < bins; ++k) shift[k] = 1.0 / gauge_to_origin(r, omega[k], g, depth);  // eta_0 = eta_g e^{+ikd}
    int here = 0;
    for (Eigen::Index begin = 0; begin + length <= r.motion.size(); begin += stride, ++here) {
      Eigen::VectorXd e = r.gauge.elevation.segment(begin, length), x = r.motion.segment(begin, length);
      if (options.detrend) {
        e = remove_linear_trend(e);
        x = remove_linear_trend(x);
      } else {
        e.array() -= e.mean();
        x.array() -= x.mean();
      }
      const ComplexVector fe = real_fft(e.cwiseProduct(window), length), fx = real_fft(x.cwiseProduct(window), length);
      for (std::size_t k = 1; k < bins; ++k) {
        const std::complex<double> e0 = fe[k] * shift[k];
        gee[k] += std::norm(e0);
        gxx[k] += std::norm(fx[k]);
        gex[k] += std::conj(e0) * fx[k];
      }
    }
    segments += here;
    segments_per_repeat_min = std::min(segments_per_repeat_min, here);
  }

  CrossSpectralRao out;
  out.segments = segments;
  out.resolution = omega.size() > 1 ? omega[1] : 0.0;
  // n_d with Welch's overlap correction (within one repeat; repeats are independent).
  double correction = 0.0;
  for (Eigen::Index j = 1; j * stride < length; ++j) {
    double c = 0.0;
    for (Eigen::Index i = 0; i + j * stride < length; ++i) c += window[i] * window[i + j * stride];
    c /= window_power;
    const double nr = static_cast<double>(segments_per_repeat_min);
    correction += 2.0 * std::max(0.0, 1.0 - static_cast<double>(j) / nr) * c * c;
  }
  out.effective_averages = static_cast<double>(segments) / (1.0 + correction);
  const double z = two_sided_quantile(options.confidence);
  // One-sided density: G = 2 |Y|^2 dt / (sum w^2) per segment, averaged over segments.
  const double density = 2.0 * step / (window_power * static_cast<double>(segments)) / (2.0 * kPi);
  for (std::size_t k = 1; k < bins; ++k) {
    if (omega[k] < options.omega_min || omega[k] > options.omega_max || !(gee[k] > 0.0)) continue;
    const std::complex<double> h = gex[k] / gee[k];
    const double coherence = gxx[k] > 0.0 ? std::min(1.0, std::norm(gex[k]) / (gee[k] * gxx[k])) : 0.0;
    const double eps = coherence > 0.0 ? std::sqrt(1.0 - coherence) / (std::sqrt(coherence) * std::sqrt(2.0 * out.effective_averages))
                                       : std::numeric_limits<double>::infinity();
    out.omega.push_back(omega[k]);
    out.h1.push_back(h);
    out.coherence.push_back(coherence);
    out.gain_error.push_back(eps);
    out.gain_lower.push_back(std::abs(h) * std::max(0.0, 1.0 - z * eps));
    out.gain_upper.push_back(std::abs(h) * (1.0 + z * eps));
    out.phase_error.push_back(std::min(kPi, z * eps));
    out.wave_spectrum.push_back(gee[k] * density);
  }
  return out;
}

std::complex<double> interpolate_rao(const CrossSpectralRao& e, double omega) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (e.omega.empty() || omega < e.omega.front() || omega > e.omega.back()) return {nan, nan};
  const auto upper = static_cast<std::size_t>(std::upper_bound(e.omega.begin(), e.omega.end(), omega) - e.omega.begin());
  if (upper == e.omega.size()) return e.h1.back();
  if (upper == 0) return e.h1.front();
  const double t = (omega - e.omega[upper - 1]) / (e.omega[upper] - e.omega[upper - 1]);
  return (1.0 - t) * e.h1[upper - 1] + t * e.h1[upper];
}

}  // namespace hydrobem::experiments
