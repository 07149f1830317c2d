#pragma once
// The band where a wave gauge carries waves: where its spectrum stands clear of its noise floor.
//
// White sensor noise spreads evenly over every bin of a record; the waves fill a band. With
// P_k = |Y_k|^2 (experiments/spectral.hpp's transform, bins k = 1..K-1) smoothed by a running mean
// over `smoothing` bins (the smoothed noise then scatters by about 1/sqrt(smoothing) of its mean,
// a chi-square of 2 smoothing degrees of freedom over the mean), the noise density N is the lower
// decile of the smoothed P: a record sampled well above its waves has at least a tenth of its bins
// free of them. The band runs from the first to the last bin whose smoothed P exceeds
// `factor` N (10: a bin of noise alone reaches that with a probability far below 1e-6 at the
// default smoothing). For white noise of standard deviation sigma over n samples (zero-padded or
// not), E|Y_k|^2 = n sigma^2, so sigma^2 = N / n.
//
// Outside the band the gauge carries only noise; a model driven by it there turns noise into
// motion (a free ship's surge answers 1/w^2 below the waves), so the diagnosis forces its model
// with the band only (diagnosis/model_extension.hpp).
#include <cstddef>

#include "experiments/spectral.hpp"

namespace hydrobem::experiments {

struct WaveBand {
  std::size_t first = 1, last = 0;  // bins, inclusive (last < first: no band)
  double noise_density = 0.0;       // N above, in |Y_k|^2 units
};

// `bins`: Y_k, k = 0..K-1 (real_fft). `smoothing` 0: max(9, K / 50) bins.
WaveBand wave_band(const ComplexVector& bins, double factor = 10.0, std::size_t smoothing = 0);

// P_k = |Y_k|^2 smoothed by a centred running mean over `smoothing` bins (fewer at the ends),
// k = 0..K-1 (bin 0, the mean, is left out of every window and set to 0).
std::vector<double> smoothed_periodogram(const ComplexVector& bins, std::size_t smoothing);

// The lower decile of the smoothed periodogram over bins 1..K-1: the density of white noise in a
// record whose waves fill at most nine tenths of its bins.
double noise_density(const ComplexVector& bins, std::size_t smoothing = 0);

}  // namespace hydrobem::experiments
