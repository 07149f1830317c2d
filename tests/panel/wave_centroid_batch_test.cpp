// The batched centroid rule (panel/wave_centroid_batch.hpp: SIMD lanes, the clone this machine
// dispatches to) against the one-pair rule: every output bit for bit, for full and partial
// batches of random pairs that include field points on and near a centroid's vertical axis (the
// selected near-axis limit, R < 1e-3 r'). The one-pair rule's accuracy is
// wave_centroid_rule_test.cpp's subject.
#include "panel/wave_centroid_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace hydrobem::panel {
namespace {

TEST(WaveCentroidBatch, EveryLaneHasTheOnePairRulesBits) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double K = 1.3;
  auto batch = std::make_unique<WaveCentroidBatch>();
  for (const int count : {WaveCentroidBatch::kCapacity, 37, 1}) {
    batch->count = 0;
    std::vector<Eigen::Vector2cd> expected;
    for (int i = 0; i < count; ++i) {
      const green::WaveTerms t{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
      const Eigen::Vector3d x(u(rng), u(rng), -std::abs(u(rng)));
      Eigen::Vector3d c(u(rng), u(rng), -std::abs(u(rng)));
      if (i % 5 == 0) c.head<2>() = x.head<2>();                                  // on the axis
      if (i % 5 == 1) c.head<2>() = x.head<2>() + Eigen::Vector2d(1e-5, -2e-5);  // near it
      Eigen::Matrix3d Q;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) Q(r, k) = 1e-3 * u(rng);
      Q = (Q + Q.transpose()).eval();
      const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const double area = 0.01 + 0.1 * std::abs(u(rng));
      EXPECT_EQ(batch->add(t, x, c, area, Q, n), i);
      expected.push_back(wave_centroid_rule(t, x, c, area, Q, n, K));
    }
    evaluate(*batch, K);
    for (int i = 0; i < count; ++i) {
      const double got[4] = {batch->S_re[i], batch->S_im[i], batch->D_re[i], batch->D_im[i]};
      const double want[4] = {expected[i][0].real(), expected[i][0].imag(), expected[i][1].real(),
                              expected[i][1].imag()};
      ASSERT_TRUE(std::isfinite(want[0]) && std::isfinite(want[2])) << "pair " << i;
      EXPECT_EQ(std::memcmp(got, want, sizeof got), 0)
          << "pair " << i << " of " << count << ": S " << got[0] << " vs " << want[0] << ", D "
          << got[2] << " vs " << want[2];
    }
  }
}

}  // namespace
}  // namespace hydrobem::panel
