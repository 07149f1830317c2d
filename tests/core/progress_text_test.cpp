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

}  // namespace
}  // namespace hydrobem
