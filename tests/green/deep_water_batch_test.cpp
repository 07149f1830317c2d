// The batched deep-water kernel (green/deep_water_batch.hpp) must give, point by point, the bits
// of the scalar kernel (deep_water_kernel, deep_water_kernel_value) whatever the batch holds:
// every region, the edges of the table pieces, the free surface, the axis, the origin, and
// batches full, partial and of one point, their points in any order.
#include "green/deep_water_batch.hpp"

#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace hydrobem::green {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
bool same_bits(std::complex<double> a, std::complex<double> b) {
  return same_bits(a.real(), b.real()) && same_bits(a.imag(), b.imag());
}

// Uniform points over [0, 30]^2 (near, middle and far regions), points exactly on the pieces'
// edges (X, Y at multiples of 1/2 up to 26; the near field's rho pieces are sqrt(2)/2 long),
// the free surface (Y = 0 and Y = -0, as -K v gives for v = 0), the axis, the origin, and points
// beyond X = 128 (Hankel's expansion) and Y = 24.
std::vector<std::pair<double, double>> sample() {
  std::vector<std::pair<double, double>> points;
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> coordinate(0.0, 30.0), small(0.0, 2.5);
  for (int i = 0; i < 3000; ++i) points.emplace_back(coordinate(random), coordinate(random));
  for (int i = 0; i < 3000; ++i) points.emplace_back(small(random), small(random));
  for (int i = 0; i < 500; ++i) points.emplace_back(small(random), 0.0);
  for (int i = 0; i < 500; ++i) points.emplace_back(coordinate(random), -0.0);
  for (int i = 0; i < 300; ++i) points.emplace_back(100.0 + 10.0 * coordinate(random), 0.1 * coordinate(random));
  for (int i = 0; i < 300; ++i) points.emplace_back(coordinate(random), 24.0 + coordinate(random));
  for (int i = 0; i < 500; ++i) points.emplace_back(0.0, coordinate(random));
  for (int a = 0; a <= 52; ++a)
    for (int c = 0; c <= 52; ++c) points.emplace_back(0.5 * a, 0.5 * c);
  for (int r = 1; r <= 4; ++r) points.emplace_back(r * 0.70710678118654752, r * 0.70710678118654752);
  points.emplace_back(0.0, 0.0);
  points.emplace_back(300.0, 2.0);
  points.emplace_back(1.0, 500.0);
  return points;
}

// The SIMD clone run is the one this machine's CPU selects (GCC target_clones): recorded with the
// test, so that a run on an AVX2-only or a baseline machine shows which one it checked.
TEST(DeepWaterKernelBatch, GivesTheScalarKernelsBitsAtEveryPointWhateverTheBatch) {
  __builtin_cpu_init();
  RecordProperty("clone", __builtin_cpu_supports("avx512f") ? "avx512f"
                          : __builtin_cpu_supports("avx2") ? "avx2"
                                                           : "default");
  const std::vector<std::pair<double, double>> points = sample();
  std::mt19937 random(7);
  for (const int size : {DeepWaterKernelBatch::kCapacity, 37, 1}) {
    std::vector<std::pair<double, double>> shuffled = points;
    std::shuffle(shuffled.begin(), shuffled.end(), random);
    int mismatches = 0, value_mismatches = 0;
    for (std::size_t first = 0; first < shuffled.size(); first += static_cast<std::size_t>(size)) {
      DeepWaterKernelBatch batch, values;
      for (std::size_t p = first; p < std::min(shuffled.size(), first + size); ++p) {
        batch.add(shuffled[p].first, shuffled[p].second);
        values.add(shuffled[p].first, shuffled[p].second);
      }
      evaluate(batch);
      evaluate_values(values);
      for (int i = 0; i < batch.count; ++i) {
        const DeepWaterKernel expected = deep_water_kernel(batch.X[i], batch.Y[i]);
        const DeepWaterKernel got = batch.kernel(i);
        if (!same_bits(got.F, expected.F) || !same_bits(got.dF_dX, expected.dF_dX) ||
            !same_bits(got.dF_dY, expected.dF_dY)) {
          if (++mismatches <= 5) {
            ADD_FAILURE() << "batch of " << size << " at X = " << batch.X[i] << ", Y = " << batch.Y[i]
                          << ": F " << got.F << " vs " << expected.F << ", F_X " << got.dF_dX
                          << " vs " << expected.dF_dX << ", F_Y " << got.dF_dY << " vs "
                          << expected.dF_dY;
          }
        }
        if (!same_bits(values.F(i), deep_water_kernel_value(values.X[i], values.Y[i]))) {
          if (++value_mismatches <= 5) {
            ADD_FAILURE() << "values, batch of " << size << " at X = " << values.X[i]
                          << ", Y = " << values.Y[i] << ": " << values.F(i) << " vs "
                          << deep_water_kernel_value(values.X[i], values.Y[i]);
          }
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "batch of " << size;
    EXPECT_EQ(value_mismatches, 0) << "batch of " << size;
  }
}

}  // namespace
}  // namespace hydrobem::green
