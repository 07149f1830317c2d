// The sweep's cancellation (panel/frequency_sweep.hpp, core/cancellation.hpp): asked for after
// some frequencies, the sweep stops before the next one and says how many were finished.
#include "panel/frequency_sweep.hpp"

#include <gtest/gtest.h>

#include "meshes/generators.hpp"

namespace hydrobem::panel {
namespace {

BoundarySurface small_hemisphere(const SolverOptions& options) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 64;
  return build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
}

SweepRequest four_frequencies() {
  SweepRequest request;
  request.omega = {0.5, 1.0, 1.5, 2.0};
  request.headings_deg = {0.0};
  return request;
}

TEST(SweepCancellation, StopsBeforeTheNextFrequencyAndSaysHowManyWereFinished) {
  const SolverOptions options;
  const BoundarySurface surface = small_hemisphere(options);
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

}  // namespace
}  // namespace hydrobem::panel
