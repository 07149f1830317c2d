#pragma once
// The corrected centroid rule of the deep-water wave part (panel/influence_matrices.hpp,
// deep_water_wave_centroid_rule: the formulas and their sources are there) over a batch of
// (field point, panel) pairs held as structure of arrays, so that one loop over the pairs runs
// in SIMD lanes: AVX-512, AVX2 or the SSE2 baseline, chosen at run time (GCC target_clones), so
// one binary runs everywhere. Every lane does the scalar rule's operations in the same order,
// with correctly rounded sqrt and division and no contraction into FMA (-ffp-contract=off for
// this file, panel/CMakeLists.txt), so each result has the scalar rule's bits on every machine.
#include <Eigen/Core>

#include "green/wave_green.hpp"

namespace hydrobem::panel {

struct WaveCentroidBatch {
  // Two entries (a pair and its reciprocal) per point of a full green::DeepWaterKernelBatch.
  static constexpr int kCapacity = 256;
  int count = 0;
  // Inputs per pair: the wave terms at (field point x, area centroid c) (G, G_R, G_v), the
  // horizontal offset c - x, v = min(z + zeta, 0), the panel's area, its second moment Q about c
  // (global frame, m^4) and the unit normal.
  alignas(64) double G_re[kCapacity], G_im[kCapacity], G_R_re[kCapacity], G_R_im[kCapacity],
      G_v_re[kCapacity], G_v_im[kCapacity];
  alignas(64) double px[kCapacity], py[kCapacity], v[kCapacity], area[kCapacity];
  alignas(64) double Q_xx[kCapacity], Q_xy[kCapacity], Q_yy[kCapacity], Q_xz[kCapacity],
      Q_yz[kCapacity], Q_zz[kCapacity];
  alignas(64) double n_x[kCapacity], n_y[kCapacity], n_z[kCapacity];
  // Outputs: int G_wave dS and int dG_wave/dn_xi dS.
  alignas(64) double S_re[kCapacity], S_im[kCapacity], D_re[kCapacity], D_im[kCapacity];

  bool full() const { return count == kCapacity; }
  // Appends a pair (count < kCapacity); returns its index.
  int add(const green::WaveTerms& t, const Eigen::Vector3d& x, const Eigen::Vector3d& centroid,
          double area, const Eigen::Matrix3d& Q, const Eigen::Vector3d& normal);
  // The same without its wave terms, which set_terms(index, t) gives before the evaluation.
  int add(const Eigen::Vector3d& x, const Eigen::Vector3d& centroid, double area,
          const Eigen::Matrix3d& Q, const Eigen::Vector3d& normal);
  void set_terms(int i, const green::WaveTerms& t);
};

// Fills the outputs of the batch's pairs at wave number K (1/m).
void evaluate(WaveCentroidBatch& batch, double K);

// One pair: the same rule, the same bits, without a batch.
Eigen::Vector2cd wave_centroid_rule(const green::WaveTerms& t, const Eigen::Vector3d& x,
                                    const Eigen::Vector3d& centroid, double area,
                                    const Eigen::Matrix3d& Q, const Eigen::Vector3d& normal,
                                    double K);

}  // namespace hydrobem::panel
