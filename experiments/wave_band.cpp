#include "experiments/wave_band.hpp"

#include <algorithm>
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

double noise_density(const ComplexVector& bins, std::size_t smoothing) {
  if (bins.size() < 2) return 0.0;
  if (smoothing == 0) smoothing = default_smoothing(bins.size());
  std::vector<double> p = smoothed_periodogram(bins, smoothing);
  p.erase(p.begin());
  const auto decile = p.begin() + static_cast<std::ptrdiff_t>(p.size() / 10);
  std::nth_element(p.begin(), decile, p.end());
  return *decile;
}

WaveBand wave_band(const ComplexVector& bins, double factor, std::size_t smoothing) {
  WaveBand band;
  if (bins.size() < 2) return band;
  if (smoothing == 0) smoothing = default_smoothing(bins.size());
  band.noise_density = noise_density(bins, smoothing);
  const std::vector<double> p = smoothed_periodogram(bins, smoothing);
  const double threshold = factor * band.noise_density;
  for (std::size_t k = 1; k < p.size(); ++k)
    if (p[k] > threshold) {
      if (band.last < band.first) band.first = k;
      band.last = k;
    }
  return band;
}

}  // namespace hydrobem::experiments
