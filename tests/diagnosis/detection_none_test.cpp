// No false discovery, and two effects at once (tests/diagnosis/detection_fixture.hpp states the
// case).
#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::diagnose_synthetic;
using testing::explain;

TEST(Detection, NamesNoCauseWhenNothingIsHiddenInAnySeed) {
  for (std::uint64_t seed : {1u, 11u, 12u, 13u}) {
    const Diagnosis d = diagnose_synthetic({}, seed, "none_" + std::to_string(seed), 1).diagnosis;
    EXPECT_EQ(d.cause, Cause::None) << "seed " << seed << explain(d);
  }
}

// Viscous roll damping and a heading offset hidden together, two passes: both are findings, and
// the extended model (both refitted jointly in the second pass) holds both values. Tolerances as
// in the single-effect tests (1 deg; 20 % of the equivalent roll damping).
const Effect* effect_of(const std::vector<Effect>& effects, Cause cause) {
  for (const Effect& e : effects)
    if (e.cause == cause) return &e;
  return nullptr;
}

TEST(Detection, FindsTwoEffectsHiddenTogether) {
  const Effect heading{Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}};
  const Effect roll{Cause::ViscousRollDamping, {{"b44_quadratic", 2e11}}};
  const testing::Detected out = diagnose_synthetic({heading, roll}, 3, "two", 2, {6, 1.0});
  const Diagnosis& d = out.diagnosis;
  ASSERT_TRUE(testing::finding_of(d, Cause::HeadingOffset) && testing::finding_of(d, Cause::ViscousRollDamping)) << explain(d);
  const Effect* extended_heading = effect_of(d.extension, Cause::HeadingOffset);
  const Effect* extended_roll = effect_of(d.extension, Cause::ViscousRollDamping);
  ASSERT_TRUE(extended_heading && extended_roll) << explain(d);
  const testing::Check damping = testing::equivalent_damping_check(Mode::Roll, 13.1, 0.2);
  const double hidden = damping.hidden(roll, out.experiment), equivalent = damping.hidden(*extended_roll, out.experiment);
  const double offset = extended_heading->parameter("heading_offset_deg");
  ::testing::Test::RecordProperty("fitted", std::to_string(offset) + " deg, B_eq " + std::to_string(equivalent) + " of " +
                                                std::to_string(hidden));
  EXPECT_NEAR(offset, 10.0, 1.0) << explain(d);
  EXPECT_NEAR(equivalent, hidden, 0.2 * hidden) << explain(d);
}

}  // namespace
}  // namespace hydrobem::diagnosis
