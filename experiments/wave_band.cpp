#include "experiments/wave_band.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace hydrobem::experiments {
namespace {

std::size_t default_smoothing(std::size_t bins) { return std::max<std::size_t>(9, bins / 50); }

}  // namespace

std::vector<double> smoothed_periodogram(const ComplexVector& bins, std::size_t smoothing) {
  const std::size_t count = bins.size();
  std::vector<double> out(count, 0.0);
  if (count < 2) return out;
  // Prefix sums of P_k over k >= 1, then each window [k - h, k + h] clipped to 1..K-1.
  std::vector<double> prefix(count + 1, 0.0);
  for (std::size_t k = 1; k < count; ++k) prefix[k + 1] = prefix[k] + std::norm(bins[k]);
  const std::size_t half = smoothing / 2;
  for (std::size_t k = 1; k < count; ++k) {
    const std::size_t lo = k > half ? std::max<std::size_t>(1, k - half) : 1;
    const std::size_t hi = std::min(count - 1, k + half);
    out[k] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

double noise_density(const ComplexVector& bins, double padding, std::size_t smoothing) {
  if (bins.size() < 2) return 0.0;
  if (smoothing == 0) smoothing = default_smoothing(bins.size());
  std::vector<double> p = smoothed_periodogram(bins, smoothing);
  p.erase(p.begin());
  const auto decile = p.begin() + static_cast<std::ptrdiff_t>(p.size() / 10);
  std::nth_element(p.begin(), decile, p.end());
  // The decile of a chi-square of nu degrees of freedom over nu lies near 1 - 1.2816 sqrt(2 / nu)
  // (normal approximation; 1.2816 the standard normal's 0.9 quantile): the smoothed noise
  // periodogram's nu = 2 smoothing / padding (2 per independent bin; zero padding to `padding`
  // times the record makes that many neighbouring bins dependent). Divided by it, the decile
  // estimates the mean density.
  const double nu = 2.0 * static_cast<double>(smoothing) / std::max(padding, 1.0);
  return *decile / std::max(0.5, 1.0 - 1.2816 * std::sqrt(2.0 / nu));
}

WaveBand wave_band(const ComplexVector& bins, double padding, double factor, std::size_t smoothing) {
  WaveBand band;
  if (bins.size() < 2) return band;
  if (smoothing == 0) smoothing = default_smoothing(bins.size());
  band.noise_density = noise_density(bins, padding, smoothing);
  const std::vector<double> p = smoothed_periodogram(bins, smoothing);
  const double threshold = factor * band.noise_density;
  for (std::size_t k = 1; k < p.size(); ++k)
    if (p[k] > threshold) {
      if (band.last < band.first) band.first = k;
      band.last = k;
    }
  if (band.last < band.first) return band;
  // Inside the variance's quantiles q and 1 - q.
  double total = 0.0;
  for (std::size_t k = 1; k < bins.size(); ++k) total += std::norm(bins[k]);
  double below = 0.0;
  std::size_t low = 1, high = bins.size() - 1;
  for (std::size_t k = 1; k < bins.size(); ++k) {
    below += std::norm(bins[k]);
    if (below < kBandVarianceQuantile * total) low = k + 1;
    if (below <= (1.0 - kBandVarianceQuantile) * total) high = k + 1;
  }
  band.first = std::max(band.first, low);
  band.last = std::min(band.last, std::min(high, bins.size() - 1));
  return band;
}

double band_weight(std::size_t k, const WaveBand& band) {
  if (band.last < band.first || k > band.last) return 0.0;
  if (k >= band.first) return 1.0;
  const std::size_t from = band.first / 2;
  if (k < from || band.first == from) return 0.0;
  return std::pow(std::sin(0.5 * std::numbers::pi * static_cast<double>(k - from) / static_cast<double>(band.first - from)), 2);
}

}  // namespace hydrobem::experiments
