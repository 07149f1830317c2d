// Nanoseconds per evaluation of the wave Green function and its gradient over the pairs of panel
// centroids of a 2000-panel Wigley hull (L = 1 m, B = 0.1 m, T = 0.0625 m), at K L = 1, 10, 100.
//   build-*/bench/green_bench --benchmark_filter=Deep
// DeepWaterWaveTermsBatched: the same pairs by the batched kernel (green/deep_water_batch.hpp).
// Results and the peers' figures: bench/RESULTS.md ("green: wave Green function", "green: deep
// water after the speed work"). DeepWaterKernelByRegion times each region of green/deep_water.hpp
// alone (4096 uniform random points in it).
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "green/deep_water.hpp"
#include "green/deep_water_batch.hpp"
#include "green/finite_depth.hpp"

namespace {

using hydrobem::green::deep_water_kernel;
using hydrobem::green::deep_water_wave_part;
using hydrobem::green::deep_water_wave_terms;
using hydrobem::green::FiniteDepthGreen;

// Centroids of a Wigley hull, y = ±(B/2)(1 − (2x/L)²)(1 − (z/T)²): 50 × 20 per side.
std::vector<Eigen::Vector3d> wigley_centroids() {
  constexpr double L = 1.0, B = 0.1, T = 0.0625;
  constexpr int along = 50, down = 20;
  std::vector<Eigen::Vector3d> points;
  for (const double side : {1.0, -1.0})
    for (int i = 0; i < along; ++i)
      for (int j = 0; j < down; ++j) {
        const double x = L * ((i + 0.5) / along - 0.5), z = -T * (j + 0.5) / down;
        const double y = side * 0.5 * B * (1.0 - 4.0 * x * x / (L * L)) * (1.0 - z * z / (T * T));
        points.emplace_back(x, y, z);
      }
  return points;
}

// The pairs of the first `fields` centroids with all 2000.
struct Pairs {
  std::vector<double> R, v;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> points;
};
Pairs hull_pairs(int fields) {
  const std::vector<Eigen::Vector3d> c = wigley_centroids();
  Pairs p;
  for (int i = 0; i < fields; ++i)
    for (const Eigen::Vector3d& xi : c) {
      const Eigen::Vector3d& x = c[static_cast<std::size_t>(i) * (c.size() / fields)];
      p.R.push_back(std::hypot(x.x() - xi.x(), x.y() - xi.y()));
      p.v.push_back(x.z() + xi.z());
      p.points.emplace_back(x, xi);
    }
  return p;
}

// G_wave, dG/dR, dG/dv in (R, v): what the panel code calls per quadrature point.
void DeepWaterWaveTerms(benchmark::State& state) {
  const double K = static_cast<double>(state.range(0));  // L = 1 m, so K L = K
  const Pairs p = hull_pairs(200);
  deep_water_wave_terms(1.0, -1.0, K);  // the tables, built once, outside the timing
  for (auto _ : state)
    for (std::size_t i = 0; i < p.R.size(); ++i) benchmark::DoNotOptimize(deep_water_wave_terms(p.R[i], p.v[i], K));
  state.SetItemsProcessed(static_cast<long>(state.iterations() * p.R.size()));
}
BENCHMARK(DeepWaterWaveTerms)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// The same points through the batched kernel (green/deep_water_batch.hpp), batches of its
// capacity, with the wave terms formed as deep_water_wave_terms forms them.
void DeepWaterWaveTermsBatched(benchmark::State& state) {
  const double K = static_cast<double>(state.range(0));
  const Pairs p = hull_pairs(200);
  deep_water_wave_terms(1.0, -1.0, K);
  hydrobem::green::DeepWaterKernelBatch batch;
  for (auto _ : state) {
    for (std::size_t first = 0; first < p.R.size(); first += batch.kCapacity) {
      batch.count = 0;
      const std::size_t end = std::min(p.R.size(), first + batch.kCapacity);
      for (std::size_t i = first; i < end; ++i) batch.add(K * p.R[i], -K * p.v[i]);
      hydrobem::green::evaluate(batch);
      for (int i = 0; i < batch.count; ++i) {
        const hydrobem::green::DeepWaterKernel k = batch.kernel(i);
        benchmark::DoNotOptimize(hydrobem::green::deep_water_wave_terms(k, K));
      }
    }
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations() * p.R.size()));
}
BENCHMARK(DeepWaterWaveTermsBatched)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// The same with the Cartesian gradient (points in, GreenValue out).
void DeepWaterWavePart(benchmark::State& state) {
  const double K = static_cast<double>(state.range(0));
  const Pairs p = hull_pairs(200);
  deep_water_wave_terms(1.0, -1.0, K);
  for (auto _ : state)
    for (const auto& [x, xi] : p.points) benchmark::DoNotOptimize(deep_water_wave_part(x, xi, K));
  state.SetItemsProcessed(static_cast<long>(state.iterations() * p.points.size()));
}
BENCHMARK(DeepWaterWavePart)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// The non-dimensional kernel F(X, Y) on uniform random points of one region:
// 0 near (X, Y < 2), 1 middle (X < 24, Y < 12), 2 far in X (24 ≤ X < 100), 3 far in Y (Y ≥ 24).
void DeepWaterKernelByRegion(benchmark::State& state) {
  constexpr std::array<std::array<double, 4>, 4> regions = {{
      {0.0, 2.0, 0.0, 2.0}, {2.0, 24.0, 0.0, 12.0}, {24.0, 100.0, 0.0, 12.0}, {0.0, 24.0, 24.0, 50.0}}};
  const auto [x0, x1, y0, y1] = regions[static_cast<std::size_t>(state.range(0))];
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<double, double>> points(4096);
  for (auto& [X, Y] : points) {
    X = x0 + (x1 - x0) * unit(random);
    Y = y0 + (y1 - y0) * unit(random);
  }
  deep_water_kernel(1.0, 1.0);
  for (auto _ : state)
    for (const auto& [X, Y] : points) benchmark::DoNotOptimize(deep_water_kernel(X, Y));
  state.SetItemsProcessed(static_cast<long>(state.iterations() * points.size()));
}
BENCHMARK(DeepWaterKernelByRegion)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// Finite depth h = 0.25 m (h/T = 4): pairs with R ≥ h/2 take John's series, the rest the
// near-field integral.
void FiniteDepthWavePart(benchmark::State& state) {
  const double K = static_cast<double>(state.range(0)), h = 0.25;
  const FiniteDepthGreen green(K, h);
  const Pairs p = hull_pairs(2);
  for (auto _ : state)
    for (const auto& [x, xi] : p.points) benchmark::DoNotOptimize(green.wave_part(x, xi));
  state.SetItemsProcessed(static_cast<long>(state.iterations() * p.points.size()));
}
BENCHMARK(FiniteDepthWavePart)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
