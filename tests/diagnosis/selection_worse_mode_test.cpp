// Rule (f) of diagnosis/selection.hpp: a candidate that makes a mode worse beyond that mode's
// noise floor is no cause, whatever it gains elsewhere. The numbers are those of the issue's
// shared stand-in: a heading 10 deg off took heave from NRMSE 0.037 to 0.537 and pitch from
// 0.032 to 0.523 while roll's 2.3 fell.
#include <vector>

#include <gtest/gtest.h>

#include "diagnosis/selection.hpp"

namespace hydrobem::diagnosis {
namespace {

const std::vector<Mode> kModes{Mode::Heave, Mode::Roll, Mode::Pitch};
const std::vector<double> kFloors{0.03, 0.03, 0.03};  // NRMSE that noise alone leaves in each mode

// Repeats x modes, each repeat a little apart (the held-out scatter).
std::vector<std::vector<double>> per_repeat(double heave, double roll, double pitch) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < 5; ++i) {
    const double wobble = 1.0 + 0.02 * (i - 2);
    out.push_back({heave * wobble, roll * wobble, pitch * wobble});
  }
  return out;
}

double score(double heave, double roll, double pitch) { return std::sqrt((heave * heave + roll * roll + pitch * pitch) / 3.0); }

TEST(WorseModeRule, RejectsAHeadingOffsetThatRuinsHeaveAndPitchForRoll) {
  const SelectionRule rule{0.05, 0.01, 10};
  const auto before = per_repeat(0.037, 2.3, 0.032), after = per_repeat(0.537, 0.9, 0.523);
  const std::vector<WorsenedMode> worse = modes_made_worse(before, after, kModes, kFloors, t_threshold(rule, 5));
  ASSERT_EQ(worse.size(), 2u);
  EXPECT_EQ(worse[0].mode, Mode::Heave);
  EXPECT_NEAR(worse[0].before, 0.037, 1e-12);
  EXPECT_NEAR(worse[0].after, 0.537, 1e-12);
  EXPECT_EQ(worse[1].mode, Mode::Pitch);
  // Rules (a)-(c) alone accept it: the score falls in every repeat.
  std::vector<double> base_score, extended_score;
  for (int i = 0; i < 5; ++i) {
    base_score.push_back(score(before[i][0], before[i][1], before[i][2]));
    extended_score.push_back(score(after[i][0], after[i][1], after[i][2]));
  }
  EXPECT_TRUE(select(base_score, extended_score, {0.001}, {}, {}, rule).significant);
  const SelectionOutcome rejected = select(base_score, extended_score, {0.001}, {}, {}, rule, worse);
  EXPECT_FALSE(rejected.significant) << rejected.summary;
  EXPECT_NE(rejected.summary.find("rejected: makes heave worse beyond its noise: 0.037 -> 0.537, floor 0.03"), std::string::npos)
      << rejected.summary;
}

TEST(WorseModeRule, ToleratesARiseWithinAModesNoiseFloorOrOneThatIsNotSystematic) {
  const SelectionRule rule{0.05, 0.01, 10};
  // Heave rises by 0.02 < its floor 0.03 in every repeat: noise, not ruin.
  EXPECT_TRUE(modes_made_worse(per_repeat(0.05, 2.3, 0.04), per_repeat(0.07, 0.1, 0.04), kModes, kFloors, t_threshold(rule, 5)).empty());
  // Heave rises by 0.1 on average, but in one repeat only (not significant by the paired t test).
  auto before = per_repeat(0.05, 2.3, 0.04), after = per_repeat(0.05, 0.1, 0.04);
  after[2][0] += 0.5;
  EXPECT_TRUE(modes_made_worse(before, after, kModes, kFloors, t_threshold(rule, 5)).empty());
  // Without a noise floor (noise-free records), at least 1 % of the mode's error must be lost.
  const std::vector<double> no_floor{0.0, 0.0, 0.0};
  EXPECT_TRUE(modes_made_worse(per_repeat(0.05, 2.3, 0.04), per_repeat(0.0502, 0.1, 0.04), kModes, no_floor, t_threshold(rule, 5)).empty());
  EXPECT_EQ(modes_made_worse(per_repeat(0.05, 2.3, 0.04), per_repeat(0.06, 0.1, 0.04), kModes, no_floor, t_threshold(rule, 5)).size(), 1u);
}

}  // namespace
}  // namespace hydrobem::diagnosis
