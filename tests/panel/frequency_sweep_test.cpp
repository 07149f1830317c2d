// The sweep (panel/frequency_sweep.hpp): its cancellation (core/cancellation.hpp): asked for
// after some frequencies, the sweep stops before the next one and says how many were finished;
// and its concurrent frequencies: the results of solving them one after another, in the same
// order, with the progress counting up one step at a time; a small system's results bit for bit
// the same whatever the thread count and whatever else the request asks for (what MPI ranks
// sharing a run's frequencies rely on: run/frequency_distribution.hpp); the iterative method's
// warm-start chains, each frequency started from the one before in its chain whatever the threads;
// each finished unit (a limit, a chain) reported once and whole, as the sweep returns it.
#include "panel/frequency_sweep.hpp"

#include <algorithm>
#include <complex>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <cblas.h>
#include <gtest/gtest.h>
#include <omp.h>

#include "meshes/generators.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

BoundarySurface hemisphere_surface(const SolverOptions& options, int panels = 64) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = panels;
  return build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
}

SweepRequest four_frequencies() {
  SweepRequest request;
  request.omega = {0.5, 1.0, 1.5, 2.0};
  request.headings_deg = {0.0};
  return request;
}

TEST(SweepCancellation, StopsBeforeTheNextFrequencyAndSaysHowManyWereFinished) {
  SolverOptions options;
  options.concurrent_frequencies = 1;  // one after another: the next one is never under way
  const BoundarySurface surface = hemisphere_surface(options);
  Cancellation cancel;
  std::size_t steps_seen = 0;
  // Steps: A(0), A(inf), then the frequencies; cancel when the second frequency is done.
  const auto progress = [&](std::size_t done, std::size_t) {
    steps_seen = done;
    if (done == 4) cancel.request();
  };
  try {
    solve_sweep(surface, four_frequencies(), options, progress, &cancel);
    FAIL() << "the sweep ran to its end although cancelled";
  } catch (const Cancelled& c) {
    EXPECT_EQ(c.done(), 2u);
    EXPECT_EQ(c.total(), 4u);
    EXPECT_EQ(std::string(c.what()), "cancelled after 2 of 4 frequencies");
  }
  EXPECT_EQ(steps_seen, 4u) << "a frequency was started after the cancellation";

  // Not cancelled: every frequency is solved.
  Cancellation idle;
  const SweepResult all = solve_sweep(surface, four_frequencies(), options, {}, &idle);
  EXPECT_EQ(all.solved.size(), 4u);
}

TEST(SweepCancellation, ConcurrentFrequenciesUnderWayAreFinishedAndCounted) {
  SolverOptions options;
  options.concurrent_frequencies = 2;
  const BoundarySurface surface = hemisphere_surface(options);
  Cancellation cancel;
  std::size_t steps_seen = 0;
  const auto progress = [&](std::size_t done, std::size_t) {
    steps_seen = done;
    if (done == 3) cancel.request();  // the first frequency done
  };
  try {
    solve_sweep(surface, four_frequencies(), options, progress, &cancel);
    FAIL() << "the sweep ran to its end although cancelled";
  } catch (const Cancelled& c) {
    // One thread: 1 finished; two: the other one under way is finished too; never all four.
    EXPECT_GE(c.done(), 1u);
    EXPECT_LE(c.done(), 2u);
    EXPECT_EQ(c.done() + 2, steps_seen) << "a finished frequency not counted, or one counted twice";
  }
}

// The largest |a - b| over the largest |b|: round-off apart (the single-threaded LU of each
// concurrent frequency may round differently from the threaded one) or not.
template <class Matrix>
double relative_difference(const Matrix& a, const Matrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(ConcurrentSweep, GivesTheResultsOfOneFrequencyAfterAnotherInTheSameOrder) {
  constexpr double kRoundOff = 1e-12;
  SolverOptions serial;
  serial.concurrent_frequencies = 1;
  SolverOptions concurrent = serial;
  concurrent.concurrent_frequencies = 2;
  const BoundarySurface surface = hemisphere_surface(serial, 200);
  SweepRequest request = four_frequencies();
  request.omega = {2.0, 0.5, 1.5, 1.0, 3.0};  // not sorted: the request's order is kept
  request.headings_deg = {0.0, 45.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  std::vector<std::size_t> steps;
  const SweepResult one_by_one = solve_sweep(surface, request, serial);
  const SweepResult together = solve_sweep(surface, request, concurrent,
                                           [&](std::size_t done, std::size_t) { steps.push_back(done); });
  ASSERT_EQ(together.solved.size(), request.omega.size());
  ASSERT_EQ(one_by_one.solved.size(), request.omega.size());
  for (std::size_t f = 0; f < request.omega.size(); ++f) {
    const FrequencyResult& a = together.solved[f];
    const FrequencyResult& b = one_by_one.solved[f];
    EXPECT_EQ(a.omega, request.omega[f]);
    EXPECT_LT(relative_difference(a.added_mass, b.added_mass), kRoundOff) << "omega " << a.omega;
    EXPECT_LT(relative_difference(a.damping, b.damping), kRoundOff) << "omega " << a.omega;
    EXPECT_LT(relative_difference(a.excitation, b.excitation), kRoundOff) << "omega " << a.omega;
    EXPECT_LT(relative_difference(a.haskind, b.haskind), kRoundOff) << "omega " << a.omega;
  }
  const std::vector<std::size_t> expected{1, 2, 3, 4, 5};
  EXPECT_EQ(steps, expected);
}

TEST(ConcurrentSweep, OnlySmallSystemsAndOnlyWhatTheMemoryHolds) {
  SolverOptions options;  // automatic
  const BoundarySurface small = hemisphere_surface(options);
  const int threads = omp_get_max_threads();
  EXPECT_EQ(concurrent_frequencies(small, options, 10), threads);
  EXPECT_EQ(concurrent_frequencies(small, options, 1), 1);
  // Memory for one frequency and a half: one at a time.
  const SymmetryGroup group(small.symmetry);
  options.memory_limit_bytes = 1.5 * influence_memory_bytes(small, group);
  EXPECT_EQ(concurrent_frequencies(small, options, 10), 1);
  // A large system: one at a time, its threads inside.
  const BoundarySurface large = hemisphere_surface(SolverOptions{}, 2 * kConcurrentSystemSize);
  ASSERT_GT(static_cast<long>(large.unknowns()), kConcurrentSystemSize);
  EXPECT_EQ(concurrent_frequencies(large, SolverOptions{}, 10), 1);
}

// Every double of two matrices equal, bit for bit.
template <class Matrix>
void expect_identical(const Matrix& a, const Matrix& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(typename Matrix::Scalar) * a.size()), 0) << what;
}

void expect_identical(const FrequencyResult& a, const FrequencyResult& b) {
  const std::string at = " at omega " + std::to_string(a.omega);
  EXPECT_EQ(a.omega, b.omega);
  expect_identical(a.added_mass, b.added_mass, "A" + at);
  expect_identical(a.damping, b.damping, "B" + at);
  expect_identical(a.excitation, b.excitation, "X" + at);
  expect_identical(a.haskind, b.haskind, "Haskind" + at);
  expect_identical(a.radiation_potential, b.radiation_potential, "radiation potential" + at);
  ASSERT_EQ(a.diffraction_potential.size(), b.diffraction_potential.size());
  for (std::size_t c = 0; c < a.diffraction_potential.size(); ++c) {
    expect_identical(a.diffraction_potential[c], b.diffraction_potential[c], "phi_D" + at);
  }
}

// 400 panels: about 230 unknowns per class, where OpenBLAS's LU and products run threaded (and
// round differently with 1 and 2 threads) unless the sweep keeps them on one thread.
TEST(SmallSystemSweep, IsBitForBitTheSameWhateverTheThreadsAndTheOtherFrequencies) {
  SolverOptions options;  // automatic
  const BoundarySurface surface = hemisphere_surface(options, 400);
  ASSERT_TRUE(single_threaded_systems(surface, options));
  SweepRequest request;
  request.omega = {0.8, 1.6};
  request.headings_deg = {0.0, 60.0};
  // The threads as OMP_NUM_THREADS = 1, then 2, would set them: OpenMP's and OpenBLAS's.
  const int threads = omp_get_max_threads(), blas_threads = openblas_get_num_threads();
  omp_set_num_threads(1);
  openblas_set_num_threads(1);
  const SweepResult one = solve_sweep(surface, request, options);
  omp_set_num_threads(2);
  openblas_set_num_threads(2);
  const SweepResult two = solve_sweep(surface, request, options);
  EXPECT_EQ(omp_get_max_threads(), 2) << "the sweep changed the caller's thread count";
  EXPECT_EQ(openblas_get_num_threads(), 2) << "the sweep changed OpenBLAS's thread count";
  SweepRequest second_only = request;  // one step: solved alone, with two threads available
  second_only.omega = {1.6};
  second_only.zero_frequency_limit = second_only.infinite_frequency_limit = false;
  const SweepResult alone = solve_sweep(surface, second_only, options);
  omp_set_num_threads(threads);
  openblas_set_num_threads(blas_threads);
  ASSERT_EQ(one.solved.size(), 2u);
  ASSERT_EQ(two.solved.size(), 2u);
  ASSERT_EQ(alone.solved.size(), 1u);
  expect_identical(*one.added_mass_zero, *two.added_mass_zero, "A(0)");
  expect_identical(*one.added_mass_infinite, *two.added_mass_infinite, "A(inf)");
  for (std::size_t f = 0; f < 2; ++f) expect_identical(one.solved[f], two.solved[f]);
  expect_identical(one.solved[1], alone.solved[0]);
}

// The compressed operators (here above 100 unknowns) run their block products on the OpenMP
// threads with OpenBLAS held to one thread for each step (panel/frequency_sweep.cpp): one or two
// OpenMP threads give the same bits, and OpenBLAS has its thread count back after the sweep.
TEST(IterativeSweep, OnCompressedOperatorsIsBitForBitTheSameWhateverTheThreadsAndRestoresOpenBlas) {
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  options.compressed_above = 100;
  options.concurrent_frequencies = 1;  // one step at a time, the threads inside it
  const BoundarySurface surface = hemisphere_surface(options, 400);
  ASSERT_FALSE(single_threaded_systems(surface, options));
  SweepRequest request;
  request.omega = {0.8, 1.6};
  request.headings_deg = {0.0, 60.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const int threads = omp_get_max_threads(), blas_threads = openblas_get_num_threads();
  openblas_set_num_threads(2);
  omp_set_num_threads(1);
  const SweepResult one = solve_sweep(surface, request, options);
  EXPECT_EQ(openblas_get_num_threads(), 2) << "the sweep left OpenBLAS on another thread count";
  omp_set_num_threads(2);
  const SweepResult two = solve_sweep(surface, request, options);
  EXPECT_EQ(openblas_get_num_threads(), 2) << "the sweep left OpenBLAS on another thread count";
  omp_set_num_threads(threads);
  openblas_set_num_threads(blas_threads);
  ASSERT_EQ(one.solved.size(), 2u);
  ASSERT_EQ(two.solved.size(), 2u);
  EXPECT_LT(one.solved[0].solver.compression_ratio, 1.0) << "not the compressed operators";
  for (std::size_t f = 0; f < 2; ++f) expect_identical(one.solved[f], two.solved[f]);
}

// The iterative method's warm-start chains: a chain's first frequency starts from zero, each
// later one from the solution of the one before (bit for bit what solve_frequency gives with
// that start, and not what it gives from zero), whatever the thread count: the chains, not the
// frequencies, run concurrently.
TEST(IterativeSweep, StartsEachFrequencyOfAChainFromTheOneBeforeWhateverTheThreads) {
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  const BoundarySurface surface = hemisphere_surface(options, 200);
  ASSERT_EQ(warm_start_chain(surface, options), kWarmStartChain);
  ASSERT_EQ(warm_start_chain(surface, SolverOptions{}), 1u) << "the direct method has no chains";
  SweepRequest request;
  for (std::size_t k = 0; k < kWarmStartChain + 2; ++k) request.omega.push_back(0.5 + 0.2 * k);
  request.headings_deg = {0.0, 45.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const int threads = omp_get_max_threads(), blas_threads = openblas_get_num_threads();
  omp_set_num_threads(1);
  openblas_set_num_threads(1);
  const SweepResult one = solve_sweep(surface, request, options);
  omp_set_num_threads(2);
  openblas_set_num_threads(2);
  const SweepResult two = solve_sweep(surface, request, options);
  ASSERT_EQ(one.solved.size(), request.omega.size());
  ASSERT_EQ(two.solved.size(), request.omega.size());
  for (std::size_t f = 0; f < request.omega.size(); ++f) expect_identical(one.solved[f], two.solved[f]);

  // The second chain's two frequencies, each solved alone on one thread as the sweep solves them.
  omp_set_num_threads(1);
  openblas_set_num_threads(1);
  const std::size_t start = kWarmStartChain, warm = kWarmStartChain + 1;
  const FrequencyResult cold =
      solve_frequency(surface, request.omega[start], request.headings_deg, options);
  const FrequencyResult from_before = solve_frequency(surface, request.omega[warm], request.headings_deg,
                                                      options, &one.solved[start]);
  const FrequencyResult from_zero =
      solve_frequency(surface, request.omega[warm], request.headings_deg, options);
  omp_set_num_threads(threads);
  openblas_set_num_threads(blas_threads);
  expect_identical(cold, one.solved[start]);
  expect_identical(from_before, one.solved[warm]);
  EXPECT_NE(std::memcmp(from_zero.radiation_potential.data(), one.solved[warm].radiation_potential.data(),
                        sizeof(std::complex<double>) * from_zero.radiation_potential.size()),
            0)
      << "the chain's second frequency was not started from the first";
}

// The units a sweep reports as they finish (what a checkpoint keeps, run/sweep_checkpoint.hpp):
// each limit and each chain once, whole, with the bits the sweep returns; cancelled part way, only
// the units that were finished, never one in part.
TEST(SweepUnits, EachFinishedUnitIsReportedOnceAndWholeAsTheSweepReturnsIt) {
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  const BoundarySurface surface = hemisphere_surface(options, 200);
  SweepRequest request;
  for (std::size_t k = 0; k < 2 * kWarmStartChain + 1; ++k) request.omega.push_back(0.4 + 0.2 * k);
  request.headings_deg = {0.0};
  std::map<std::size_t, SweepResult> units;
  const SweepResult whole = solve_sweep(surface, request, options, {}, nullptr,
                                        [&](std::size_t unit, const SweepResult& part) {
                                          EXPECT_TRUE(units.emplace(unit, part).second)
                                              << "unit " << unit << " reported twice";
                                        });
  ASSERT_EQ(units.size(), 2u + 3u);  // A(0), A(inf), chains of 4, 4 and 1
  ASSERT_TRUE(units[0].added_mass_zero && !units[0].added_mass_infinite && units[0].solved.empty());
  EXPECT_EQ(std::memcmp(units[0].added_mass_zero->data(), whole.added_mass_zero->data(),
                        36 * sizeof(double)),
            0);
  ASSERT_TRUE(units[1].added_mass_infinite && !units[1].added_mass_zero);
  std::size_t f = 0;
  for (std::size_t u = 2; u < 5; ++u) {
    ASSERT_EQ(units[u].solved.size(), u < 4 ? kWarmStartChain : 1u);
    for (const FrequencyResult& r : units[u].solved) expect_identical(r, whole.solved[f++]);
  }

  // Cancelled after 7 steps (the limits and 5 frequencies): only whole units are reported.
  units.clear();
  Cancellation cancel;
  EXPECT_THROW(solve_sweep(surface, request, options,
                           [&](std::size_t done, std::size_t) {
                             if (done >= 2 + kWarmStartChain + 1) cancel.request();
                           },
                           &cancel,
                           [&](std::size_t unit, const SweepResult& part) { units.emplace(unit, part); }),
               Cancelled);
  for (const auto& [unit, part] : units) {
    if (unit >= 2) {
      EXPECT_EQ(part.solved.size(), unit < 4 ? kWarmStartChain : 1u) << "unit " << unit;
    }
  }
  // 5 frequency steps done when it is asked for, at most one more under way on each thread: the
  // two chains of 4 cannot both be finished.
  EXPECT_FALSE(units.count(2) && units.count(3)) << "a chain cut short was reported";
}

}  // namespace
}  // namespace hydrobem::panel
