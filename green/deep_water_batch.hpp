#pragma once
// The deep-water kernel F(X, Y) (green/deep_water.hpp) at a batch of points at once, for the
// panel code's inner loops (issue 19: "the Green function's batched form").
//
// One point at a time, the kernel waits on its own chains (the Chebyshev values, exp, log, the
// table lookups) and its 2-D series cannot fill the vector registers. Here the points of a batch
// are sorted by the table piece their series lies in, and each piece's series runs over its points
// in SIMD lanes (AVX-512, AVX2 or the SSE2 baseline, chosen at run time by GCC target_clones, so
// one binary runs everywhere), the coefficients shared by the lanes. Every lane does the scalar
// kernel's operations in the same order, without FMA contraction (-ffp-contract=off for
// deep_water_batch.cpp, green/CMakeLists.txt) and with the same exp and log, so each result has
// deep_water_kernel's (or deep_water_kernel_value's) bits on every machine. The point rho = 0
// takes the scalar kernel itself (its value there is -inf).
#include <complex>

#include "green/deep_water.hpp"

namespace hydrobem::green {

struct DeepWaterKernelBatch {
  static constexpr int kCapacity = 128;
  int count = 0;
  // Inputs: X = K R >= 0, Y = -K v >= 0.
  alignas(64) double X[kCapacity], Y[kCapacity];
  // Outputs: F and (evaluate only) dF/dX, dF/dY.
  alignas(64) double F_re[kCapacity], F_im[kCapacity], F_X_re[kCapacity], F_X_im[kCapacity],
      F_Y_re[kCapacity], F_Y_im[kCapacity];

  // Appends a point (count < kCapacity); returns its index.
  int add(double x, double y) {
    X[count] = x, Y[count] = y;
    return count++;
  }
  std::complex<double> F(int i) const { return {F_re[i], F_im[i]}; }
  DeepWaterKernel kernel(int i) const {
    return {{F_re[i], F_im[i]}, {F_X_re[i], F_X_im[i]}, {F_Y_re[i], F_Y_im[i]}};
  }
};

// F, dF/dX and dF/dY at the batch's points: deep_water_kernel(X[i], Y[i]) bit for bit.
void evaluate(DeepWaterKernelBatch& batch);

// F alone (F_X and F_Y left as they were): deep_water_kernel_value(X[i], Y[i]) bit for bit.
void evaluate_values(DeepWaterKernelBatch& batch);

}  // namespace hydrobem::green
