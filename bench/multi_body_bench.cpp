// Wall time per frequency of several bodies solved as one system (panel/boundary_surface.hpp,
// issue 18) against one body with the same total panel count: the bodies' panels form one
// matrix, so the time is that of the total panel count (plus 6 radiation right-hand sides per
// extra body). Two hemispheres R = 1 of N/2 panels 10 m apart against one of N panels, deep
// water, no lid, no symmetry planes in either (the several-body system uses none), one heading.
// Medians of 3 repetitions of 3 solves (the development machine is shared).
//
//   build/bench/multi_body_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <vector>

#include "meshes/generators.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_solver.hpp"

namespace {

using namespace hydrobem;

meshes::Mesh hemisphere(std::size_t panels, double x) {
  meshes::HemisphereOptions o;
  o.panels = panels;
  meshes::TransformOptions move;
  move.translation = Eigen::Vector3d(x, 0.0, 0.0);
  return meshes::transform(meshes::generate_hemisphere(o), move);
}

// state.range(0): total panels; state.range(1): bodies (1 or 2).
void BM_SolveFrequency(benchmark::State& state) {
  const auto total = static_cast<std::size_t>(state.range(0));
  const auto bodies = static_cast<std::size_t>(state.range(1));
  panel::SolverOptions options;
  options.remove_irregular_frequencies = false;
  options.use_symmetry = false;
  std::vector<meshes::Mesh> meshes;
  for (std::size_t b = 0; b < bodies; ++b) meshes.push_back(hemisphere(total / bodies, 10.0 * b));
  const panel::BoundarySurface surface = panel::build_boundary_surface(meshes, options);
  for (auto _ : state) {
    benchmark::DoNotOptimize(panel::solve_frequency(surface, 1.5, {0.0}, options));
  }
  state.counters["panels"] = static_cast<double>(surface.body.count());
  state.counters["modes"] = surface.modes();
}

BENCHMARK(BM_SolveFrequency)
    ->ArgsProduct({{800, 1600}, {1, 2}})
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
