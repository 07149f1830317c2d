// Wall time per frequency of the panel solver on the Esso Osaka hull (meshes/tanker_hull.hpp) at
// 1000, 2000, 4000 and 6748 panels, port-starboard symmetry used, 6 radiation + 5 diffraction
// headings, with its parts and the peak memory, next to the floor for the same work: one threaded
// LAPACK zgetrf per symmetry class for matrices of the same size. The parts are measured on a
// separate run of the same steps solve_frequency takes: the assembly (matrices and radiation
// right-hand sides, panel/influence_matrices.hpp), the solve (single-precision LU and refinement in
// double, panel/dense_lu.hpp, with as many right-hand sides), and the rest of solve_frequency
// (incident waves, pressure integrals, Haskind, the far-field check) as total - assembly - solve.
// Wall seconds, and CPU seconds of the process (user + system, both threads) for comparing code on
// a shared machine (OpenBLAS threads spin while they wait, so a loaded machine inflates the CPU
// seconds of the LU). At the end it prints the fitted exponents of time against panel count (least
// squares in log-log over the sizes run).
//
//   build/bench/panel_solver_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "green/deep_water.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/dense_lu.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/influence_matrices.hpp"

namespace {

using namespace hydrobem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// User + system CPU seconds of the whole process so far.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Peak resident memory of the process so far (GiB); the sizes run in increasing order, so after
// each run it is that run's peak.
double peak_memory_gib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss is in KiB
}

struct Sample {
  double panels, assembly, total, floor;
};
std::vector<Sample>& samples() {
  static std::vector<Sample> s;
  return s;
}

void BM_EssoOsakaFrequency(benchmark::State& state) {
  const auto panels = static_cast<std::size_t>(state.range(0));
  const meshes::EssoOsakaModel model = meshes::esso_osaka(panels, /*half=*/true);
  panel::SolverOptions options;
  options.rho = model.rho;
  options.g = 9.81;
  const panel::BoundarySurface surface = panel::build_boundary_surface(model.mesh, options);
  const panel::SymmetryGroup group(surface.symmetry);
  const double omega = 2.0 * 3.14159265358979 * 1.0;  // 1 Hz: K L = 14
  panel::GreenFunctionChoice green;
  green.K = omega * omega / options.g;
  green.quadrature_tolerance = options.quadrature_tolerance;
  const std::vector<double> headings{240.0, 245.0, 250.0, 255.0, 260.0};
  // The radiation right-hand sides are -S n_j for the modes of each class (as solve_frequency).
  std::vector<Eigen::MatrixXd> normals(static_cast<std::size_t>(group.size()));
  for (int c = 0; c < group.size(); ++c) {
    std::vector<int> modes;
    for (int j = 0; j < 6; ++j) {
      if (group.mode_class(j) == c) modes.push_back(j);
    }
    Eigen::MatrixXd& n = normals[static_cast<std::size_t>(c)];
    n.resize(surface.mode_normal.rows(), static_cast<Eigen::Index>(modes.size()));
    for (std::size_t k = 0; k < modes.size(); ++k) {
      n.col(static_cast<Eigen::Index>(k)) = surface.mode_normal.col(modes[k]);
    }
  }
  double assembly = 0.0, solve = 0.0, total = 0.0;
  double assembly_cpu = 0.0, solve_cpu = 0.0, total_cpu = 0.0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    double cpu_start = cpu_seconds();
    std::vector<panel::ClassSystem> systems =
        panel::assemble_influence_matrices(surface, group, green, normals);
    assembly = seconds_since(start);
    assembly_cpu = cpu_seconds() - cpu_start;
    start = std::chrono::steady_clock::now();
    cpu_start = cpu_seconds();
    for (auto& c : systems) {
      // The diffraction columns: any values of the same count (the cost does not depend on them).
      Eigen::MatrixXcd rhs(c.system.rows(),
                           c.source_product.cols() + static_cast<Eigen::Index>(headings.size()));
      rhs << -c.source_product, Eigen::MatrixXcd::Ones(c.system.rows(),
                                                       static_cast<Eigen::Index>(headings.size()));
      const panel::RefinedSolution x = panel::solve_with_refinement(std::move(c.system), rhs);
      benchmark::DoNotOptimize(x.solution.data());
    }
    solve = seconds_since(start);
    solve_cpu = cpu_seconds() - cpu_start;
    systems.clear();
    start = std::chrono::steady_clock::now();
    cpu_start = cpu_seconds();
    const auto result = panel::solve_frequency(surface, omega, headings, options);
    total = seconds_since(start);
    total_cpu = cpu_seconds() - cpu_start;
    benchmark::DoNotOptimize(result.added_mass.data());
  }
  const double peak = peak_memory_gib();
  // The floor: zgetrf of every class's matrix (same size, random entries, diagonally dominant).
  const Eigen::Index n = static_cast<Eigen::Index>(surface.unknowns());
  double floor = 0.0, floor_cpu = 0.0;
  for (int c = 0; c < group.size(); ++c) {
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Random(n, n);
    a.diagonal().array() += std::complex<double>(double(n), 0.0);
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    const panel::DenseLU lu(std::move(a));
    floor += seconds_since(start);
    floor_cpu += cpu_seconds() - cpu_start;
  }
  const double full_panels = double(2 * surface.body.count());
  samples().push_back({full_panels, assembly, total, floor});
  state.counters["body_panels_full"] = full_panels;
  state.counters["unknowns_per_class"] = double(n);
  state.counters["assembly_s"] = assembly;
  state.counters["total_s"] = total;
  state.counters["assembly_share"] = assembly / total;
  state.counters["solve_share"] = solve / total;
  state.counters["rest_share"] = std::max(0.0, total - assembly - solve) / total;
  state.counters["total_cpu_s"] = total_cpu;
  state.counters["assembly_cpu_s"] = assembly_cpu;
  state.counters["solve_s"] = solve;
  state.counters["solve_cpu_s"] = solve_cpu;
  state.counters["zgetrf_floor_cpu_s"] = floor_cpu;
  state.counters["peak_GiB"] = peak;
  state.counters["zgetrf_floor_s"] = floor;
  state.counters["total_over_floor"] = total / floor;
}

// Least-squares slope of log(y) against log(panels).
double fitted_exponent(double Sample::*y) {
  const auto& s = samples();
  double mx = 0.0, my = 0.0;
  for (const auto& p : s) {
    mx += std::log(p.panels) / double(s.size());
    my += std::log(p.*y) / double(s.size());
  }
  double sxy = 0.0, sxx = 0.0;
  for (const auto& p : s) {
    sxy += (std::log(p.panels) - mx) * (std::log(p.*y) - my);
    sxx += (std::log(p.panels) - mx) * (std::log(p.panels) - mx);
  }
  return sxy / sxx;
}

}  // namespace

BENCHMARK(BM_EssoOsakaFrequency)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(6748)->Iterations(1)->Unit(benchmark::kSecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // The deep-water Green function builds its tables at the first call (~0.5-1 s, once per
  // process): outside every timed part.
  benchmark::DoNotOptimize(hydrobem::green::deep_water_wave_terms(1.0, -1.0, 1.0));
  benchmark::RunSpecifiedBenchmarks();
  if (samples().size() >= 2) {
    std::printf("fitted exponents over %zu sizes (time ~ panels^p): total %.2f, assembly %.2f, zgetrf floor %.2f\n",
                samples().size(), fitted_exponent(&Sample::total), fitted_exponent(&Sample::assembly),
                fitted_exponent(&Sample::floor));
  }
  benchmark::Shutdown();
  return 0;
}
