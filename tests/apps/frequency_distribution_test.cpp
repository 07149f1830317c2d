// A sweep spread over processes (run/frequency_distribution.hpp): the round-robin split gives
// every step to exactly one rank; a FrequencyResult travels with every double's bits; the shares
// of three ranks, each solved by panel/'s sweep and merged, are the one-process sweep bit for bit;
// failed frequencies keep their reasons and places; a rank's error reaches rank 0.
#include "run/frequency_distribution.hpp"

#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/cancellation.hpp"
#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "tests/apps/identical_sweeps.hpp"

namespace hydrobem::run {
namespace {

using test::expect_identical;
using test::identical;

panel::SweepRequest frequencies(std::size_t count, bool limits) {
  panel::SweepRequest request;
  for (std::size_t k = 0; k < count; ++k) request.omega.push_back(0.1 * static_cast<double>(k + 1));
  request.headings_deg = {0.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = limits;
  return request;
}

TEST(FrequencySplit, GivesEveryStepToOneRankRoundRobin) {
  const panel::SweepRequest request = frequencies(33, true);  // 35 steps with the two limits
  const std::size_t steps = sweep_steps(request);
  for (int ranks : {1, 2, 3, 7, 40}) {
    std::vector<int> owner(steps, -1);
    std::size_t fewest = steps, most = 0;
    for (int r = 0; r < ranks; ++r) {
      const std::vector<std::size_t> mine = steps_of_rank(request, 1, r, ranks);
      fewest = std::min(fewest, mine.size());
      most = std::max(most, mine.size());
      for (std::size_t s : mine) {
        ASSERT_LT(s, steps);
        EXPECT_EQ(owner[s], -1) << "step " << s << " given twice";
        owner[s] = r;
        EXPECT_EQ(static_cast<int>(s % static_cast<std::size_t>(ranks)), r);
      }
    }
    for (std::size_t s = 0; s < steps; ++s) EXPECT_GE(owner[s], 0) << "step " << s << " given to none";
    EXPECT_LE(most - fewest, 1u) << ranks << " ranks";
  }
}

// Warm-start chains (panel::warm_start_source): whatever the ranks, each rank's share, cut into
// chains again as panel/'s sweep cuts it, starts every frequency from the same frequency as the
// whole request does in one process; each step goes to one rank, a chain to one rank whole.
TEST(ChainSplit, EveryFrequencyStartsFromTheSameOneWhateverTheRanks) {
  for (bool limits : {false, true}) {
    for (std::size_t count : {1u, 7u, 8u, 33u}) {
      const panel::SweepRequest request = frequencies(count, limits);
      const std::size_t first_frequency = sweep_steps(request) - count;
      for (std::size_t chain : {1u, 3u, 4u, 40u}) {
        for (int ranks : {1, 2, 3, 5, 40}) {
          std::vector<int> owner(sweep_steps(request), -1);
          for (int r = 0; r < ranks; ++r) {
            const panel::SweepRequest share = share_of(request, chain, r, ranks);
            const std::vector<std::size_t> mine = steps_of_rank(request, chain, r, ranks);
            ASSERT_EQ(mine.size(), sweep_steps(share));
            std::vector<std::size_t> global;  // share frequency k is request frequency global[k]
            for (std::size_t s : mine) {
              EXPECT_EQ(owner[s], -1) << "step " << s << " given twice";
              owner[s] = r;
              if (s >= first_frequency) global.push_back(s - first_frequency);
            }
            ASSERT_EQ(global.size(), share.omega.size());
            for (std::size_t k = 0; k < global.size(); ++k) {
              EXPECT_EQ(share.omega[k], request.omega[global[k]]);
              const std::optional<std::size_t> in_share = panel::warm_start_source(k, chain);
              const std::optional<std::size_t> in_request = panel::warm_start_source(global[k], chain);
              ASSERT_EQ(in_share.has_value(), in_request.has_value())
                  << "frequency " << global[k] << ", chains of " << chain << ", " << ranks << " ranks";
              if (in_share) {
                EXPECT_EQ(global[*in_share], *in_request);
              }
            }
          }
          for (int o : owner) EXPECT_GE(o, 0) << "a step given to none";
          // A chain's frequencies on one rank.
          for (std::size_t f = 1; f < count; ++f) {
            if (panel::warm_start_source(f, chain)) {
              EXPECT_EQ(owner[first_frequency + f], owner[first_frequency + f - 1]);
            }
          }
        }
      }
    }
  }
  // Chains of 4 over 2 ranks: A(0) and chain 1 to rank 0, A(inf) and chain 2 to rank 1, ...
  const panel::SweepRequest ten = frequencies(10, true);
  EXPECT_EQ(steps_of_rank(ten, 4, 0, 2), (std::vector<std::size_t>{0, 2, 3, 4, 5, 10, 11}));
  EXPECT_EQ(steps_of_rank(ten, 4, 1, 2), (std::vector<std::size_t>{1, 6, 7, 8, 9}));
  EXPECT_EQ(panel::warm_start_source(0, 4), std::nullopt);
  EXPECT_EQ(panel::warm_start_source(3, 4), std::optional<std::size_t>(2));
  EXPECT_EQ(panel::warm_start_source(4, 4), std::nullopt);
}

TEST(FrequencySplit, SharesTheLimitsAndFrequenciesInRequestOrder) {
  panel::SweepRequest request;
  request.omega = {0.5, 1.0, 1.5, 2.0, 2.5};
  request.headings_deg = {0.0, 90.0};
  const panel::SweepRequest first = share_of(request, 1, 0, 2), second = share_of(request, 1, 1, 2);
  // Steps: A(0), A(inf), 0.5, 1.0, 1.5, 2.0, 2.5.
  EXPECT_TRUE(first.zero_frequency_limit);
  EXPECT_FALSE(first.infinite_frequency_limit);
  EXPECT_EQ(first.omega, (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_FALSE(second.zero_frequency_limit);
  EXPECT_TRUE(second.infinite_frequency_limit);
  EXPECT_EQ(second.omega, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(first.headings_deg, request.headings_deg);
  request.zero_frequency_limit = false;  // only A(inf): steps A(inf), 0.5, 1.0, ...
  const panel::SweepRequest only_infinite = share_of(request, 1, 0, 2);
  EXPECT_FALSE(only_infinite.zero_frequency_limit);
  EXPECT_TRUE(only_infinite.infinite_frequency_limit);
  EXPECT_EQ(only_infinite.omega, (std::vector<double>{1.0, 2.0}));
  EXPECT_TRUE(share_of(request, 1, 9, 10).omega.empty());  // more ranks than steps: nothing to do
}

TEST(FrequencyMessage, KeepsEveryDoublesBits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity();
  panel::FrequencyResult r;
  r.omega = 0.1 + 0.2;  // not a short decimal
  r.added_mass = Eigen::MatrixXd::Random(6, 6);
  r.added_mass(0, 1) = -0.0;
  r.added_mass(2, 3) = tiny;
  r.added_mass(4, 5) = nan;
  r.damping = Eigen::MatrixXd::Random(6, 6) * 1e300;
  r.excitation = Eigen::MatrixXcd::Random(6, 3);
  r.excitation(1, 1) = {inf, -inf};
  r.froude_krylov = Eigen::MatrixXcd::Random(6, 3);
  r.scattering = r.excitation - r.froude_krylov;
  r.haskind = Eigen::MatrixXcd::Random(6, 3);
  r.radiation_potential = Eigen::MatrixXcd::Random(40, 6);
  r.diffraction_potential = {Eigen::MatrixXcd::Random(40, 3), Eigen::MatrixXcd::Random(40, 3)};
  expect_identical(decode_frequency(encode_frequency(r, true)), r);

  const panel::FrequencyResult lean = decode_frequency(encode_frequency(r, false));
  EXPECT_EQ(lean.radiation_potential.size(), 0);
  EXPECT_TRUE(lean.diffraction_potential.empty());
  EXPECT_TRUE(identical(lean.excitation, r.excitation));
  // A message cut short is refused, not read past its end.
  const std::string whole = encode_frequency(r, true);
  EXPECT_THROW(decode_frequency(whole.substr(0, whole.size() - 1)), Error);
}

TEST(DistributedSweep, ThreeRanksSharesMergedAreTheOneProcessSweepBitForBit) {
  panel::SolverOptions options;
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 64;
  const panel::BoundarySurface surface =
      panel::build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
  panel::SweepRequest request;
  request.omega = {0.4, 0.9, 1.3, 1.8, 2.2};
  request.headings_deg = {0.0, 30.0, 90.0};
  const panel::SweepResult whole = panel::solve_sweep(surface, request, options);
  std::vector<std::string> messages;
  for (int rank = 0; rank < 3; ++rank) {
    const panel::SweepRequest share = share_of(request, 1, rank, 3);
    messages.push_back(encode_share(share, panel::solve_sweep(surface, share, options), true));
  }
  const panel::SweepResult merged = merge_shares(request, 1, messages);
  ASSERT_EQ(merged.solved.size(), whole.solved.size());
  EXPECT_TRUE(merged.failed.empty());
  for (std::size_t f = 0; f < whole.solved.size(); ++f) {
    expect_identical(merged.solved[f], whole.solved[f]);
  }
  ASSERT_TRUE(merged.added_mass_zero && merged.added_mass_infinite);
  EXPECT_TRUE(identical(*merged.added_mass_zero, *whole.added_mass_zero));
  EXPECT_TRUE(identical(*merged.added_mass_infinite, *whole.added_mass_infinite));
}

// The iterative method: the frequencies go in warm-start chains, whole chains to each rank, and
// the merged sweep is still the one-process sweep bit for bit (every frequency started from the
// same one).
TEST(DistributedSweep, IterativeChainsOnThreeRanksAreTheOneProcessSweepBitForBit) {
  panel::SolverOptions options;
  options.method = panel::SolveMethod::Iterative;
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 200;
  const panel::BoundarySurface surface =
      panel::build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
  const std::size_t chain = panel::warm_start_chain(surface, options);
  ASSERT_EQ(chain, panel::kWarmStartChain);
  panel::SweepRequest request;
  request.omega = {0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0};  // 2 whole chains and a short one
  request.headings_deg = {0.0, 90.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const panel::SweepResult whole = panel::solve_sweep(surface, request, options);
  for (int ranks : {2, 3}) {
    std::vector<std::string> messages;
    for (int rank = 0; rank < ranks; ++rank) {
      const panel::SweepRequest share = share_of(request, chain, rank, ranks);
      messages.push_back(encode_share(share, panel::solve_sweep(surface, share, options), true));
    }
    const panel::SweepResult merged = merge_shares(request, chain, messages);
    ASSERT_EQ(merged.solved.size(), whole.solved.size()) << ranks << " ranks";
    for (std::size_t f = 0; f < whole.solved.size(); ++f) {
      EXPECT_EQ(merged.solved[f].solver.iterations, whole.solved[f].solver.iterations);
      expect_identical(merged.solved[f], whole.solved[f]);
    }
  }
}

panel::FrequencyResult fake_frequency(double omega) {
  panel::FrequencyResult r;
  r.omega = omega;
  r.added_mass = Eigen::MatrixXd::Constant(6, 6, omega);
  r.damping = Eigen::MatrixXd::Constant(6, 6, 2 * omega);
  return r;
}

TEST(DistributedSweep, FailedFrequenciesKeepTheirReasonsAndPlaces) {
  panel::SweepRequest request;
  request.omega = {1.0, 2.0, 3.0, 4.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  // Rank 0 has 1.0 and 3.0 (3.0 failed), rank 1 has 2.0 (failed) and 4.0.
  panel::SweepResult first, second;
  first.solved = {fake_frequency(1.0)};
  first.failed = {{3.0, "influence matrix is singular: zero pivot at row 7 of 40"}};
  second.solved = {fake_frequency(4.0)};
  second.failed = {{2.0, "out of memory"}};
  const panel::SweepResult merged =
      merge_shares(request, 1, {encode_share(share_of(request, 1, 0, 2), first, false),
                                encode_share(share_of(request, 1, 1, 2), second, false)});
  ASSERT_EQ(merged.solved.size(), 2u);
  EXPECT_EQ(merged.solved[0].omega, 1.0);
  EXPECT_EQ(merged.solved[1].omega, 4.0);
  EXPECT_TRUE(identical(merged.solved[1].damping, second.solved[0].damping));
  ASSERT_EQ(merged.failed.size(), 2u);
  EXPECT_EQ(merged.failed[0].omega, 2.0);
  EXPECT_EQ(merged.failed[0].reason, "out of memory");
  EXPECT_EQ(merged.failed[1].omega, 3.0);
  EXPECT_EQ(merged.failed[1].reason, first.failed[0].reason);
  EXPECT_FALSE(merged.added_mass_zero);
}

TEST(DistributedSweep, ARanksErrorReachesRankZero) {
  panel::SweepRequest request;
  request.omega = {1.0, 2.0, 3.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  panel::SweepResult first;
  first.solved = {fake_frequency(1.0)};  // rank 0 of 3 has 1.0 only
  const std::string ok = encode_share(share_of(request, 1, 0, 3), first, false);
  const auto error_of = [](auto exception) {
    return 'E' + encode_error(std::make_exception_ptr(exception));
  };
  const std::string bad_input = error_of(InputError("hull.gdf", 12, "vertex", "not a number"));
  const std::string cancelled = error_of(Cancelled(0, 1, "frequencies"));
  try {
    merge_shares(request, 1, {ok, cancelled, bad_input});
    FAIL() << "merged although rank 2 failed";
  } catch (const InputError& e) {  // the other error goes before a cancellation
    EXPECT_EQ(e.file(), "hull.gdf");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.field(), "vertex");
    EXPECT_EQ(e.message(), "not a number");
  }
  try {
    merge_shares(request, 1, {error_of(Cancelled(1, 2, "frequencies")), cancelled, cancelled});
    FAIL() << "merged although every rank was cancelled";
  } catch (const Cancelled& c) {  // the frequencies finished on every rank
    EXPECT_EQ(c.done(), 1u);
    EXPECT_EQ(c.total(), 4u);
  }
}

}  // namespace
}  // namespace hydrobem::run
