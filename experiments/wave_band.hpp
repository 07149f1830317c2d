#pragma once
// The band where a wave gauge carries waves: where its spectrum stands clear of its noise floor.
//
// White sensor noise spreads evenly over every bin of a record; the waves fill a band. With
// P_k = |Y_k|^2 (experiments/spectral.hpp's transform, bins k = 1..K-1) smoothed by a running mean
// over `smoothing` bins (the smoothed noise then scatters by about 1/sqrt(smoothing) of its mean,
// a chi-square of 2 smoothing / padding degrees of freedom over the mean, the zero padding's
// dependence of neighbouring bins counted), the noise density N is the lower decile of the
// smoothed P, divided by that distribution's decile (so that N estimates the mean): a record
// sampled well above its waves has at least a tenth of its bins free of them. The band runs from the first to the last bin whose smoothed P exceeds
// `factor` N (10: a bin of noise alone reaches that with a probability far below 1e-6 at the
// default smoothing). For white noise of standard deviation sigma over n samples (zero-padded or
// not), E|Y_k|^2 = n sigma^2, so sigma^2 = N / n.
//
// The band is further held inside the quantiles kBandVarianceQuantile and 1 - kBandVarianceQuantile
// of the record's variance (1e-4: what lies beyond is the leakage a finite record spreads below
// and above its waves, which a noise-free record leaves above any noise criterion).
//
// Outside the band the gauge carries only noise and leakage; a model driven by it there turns them
// into motion (a free ship's surge answers 1/w^2 below the waves), so the replay and the diagnosis
// force their models with the band only (experiments/replay.hpp, diagnosis/model_extension.hpp),
// faded in over the octave below it by band_weight: a sharp edge would turn the replay's start
// from rest (a free mode's drift, all below the band) into ringing at the edge frequency that
// lasts the whole record; the sin^2 ramp confines it to the record's start. Measured on exact
// syntheses without noise (tests/diagnosis/exact_replay_test.cpp): a free FPSO's surge and sway
// replay at NRMSE 0.68 and 0.64 forced with every bin, 0.0012 and 0.0016 with the faded band.
#include <cstddef>

#include "experiments/spectral.hpp"

namespace hydrobem::experiments {

struct WaveBand {
  std::size_t first = 1, last = 0;  // bins, inclusive (last < first: no band)
  double noise_density = 0.0;       // N above, in |Y_k|^2 units
};

inline constexpr double kBandVarianceQuantile = 1e-4;

// `bins`: Y_k, k = 0..K-1 (real_fft) of a record zero-padded to `padding` times its length
// (padded length / samples). `smoothing` 0: max(9, K / 50) bins.
WaveBand wave_band(const ComplexVector& bins, double padding, double factor = 10.0, std::size_t smoothing = 0);

// The weight of bin k in a forcing restricted to `band`: 1 inside it, sin^2(pi/2 (k - k0/2) /
// (k0/2)) over the octave k0/2 <= k < k0 below its first bin k0, 0 elsewhere.
double band_weight(std::size_t k, const WaveBand& band);

// P_k = |Y_k|^2 smoothed by a centred running mean over `smoothing` bins (fewer at the ends),
// k = 0..K-1 (bin 0, the mean, is left out of every window and set to 0).
std::vector<double> smoothed_periodogram(const ComplexVector& bins, std::size_t smoothing);

// The lower decile of the smoothed periodogram over bins 1..K-1, bias-corrected as above: the
// density of white noise in a record whose waves fill at most nine tenths of its bins.
double noise_density(const ComplexVector& bins, double padding, std::size_t smoothing = 0);

}  // namespace hydrobem::experiments
