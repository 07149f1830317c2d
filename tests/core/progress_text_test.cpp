// The progress line both front ends show (core/progress_text.hpp): the counts, the elapsed time
// and the remaining time extrapolated from the mean time per step.
#include "core/progress_text.hpp"

#include <gtest/gtest.h>

namespace hydrobem {
namespace {

TEST(ProgressText, ExtrapolatesTheRemainingTimeFromTheMeanStep) {
  EXPECT_EQ(progress_text("frequency", 1, 4, 2.0),
            "frequency 1 of 4, elapsed 2.0 s, remaining 6.0 s");
  EXPECT_EQ(progress_text("diagnosis step", 3, 3, 7.25),
            "diagnosis step 3 of 3, elapsed 7.2 s, remaining 0.0 s");
}

TEST(ProgressText, SaysNothingRemainsBeforeTheFirstStep) {
  EXPECT_EQ(progress_text("frequency", 0, 10, 0.5),
            "frequency 0 of 10, elapsed 0.5 s, remaining 0.0 s");
}

// Steps taken from a checkpoint are counted and named, but the mean step is of the others: 4
// solved in 8 s leave 6 steps of 2 s.
TEST(ProgressText, CountsResumedStepsButExtrapolatesFromTheSolvedOnes) {
  EXPECT_EQ(progress_text("frequency", 14, 20, 8.0, 10),
            "frequency 14 of 20 (10 resumed), elapsed 8.0 s, remaining 12.0 s");
  EXPECT_EQ(progress_text("frequency", 10, 20, 0.1, 10),
            "frequency 10 of 20 (10 resumed), elapsed 0.1 s, remaining 0.0 s");
}

}  // namespace
}  // namespace hydrobem
