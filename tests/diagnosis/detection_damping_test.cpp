// Detection of viscous roll and pitch damping (tests/diagnosis/detection_fixture.hpp states the
// case). Roll: quadratic damping (bilge keels, eddies), excited by the sea's low-frequency flank
// near the 13.1 s roll period; 6 repeats, as the per-repeat drop varies with each repeat's roll
// energy. Pitch: linear damping, in the same sea (its peak lies near the 9.8 s pitch period),
// against a radiation damping of 9 % of critical (7.7e11 N m s/rad): 4e10 is 5 % of critical,
// 1e10 (1.3 %) near the detection limit.
#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::DetectionCase;

class DampingDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(DampingDetection, NamesTheHiddenCauseAndRecoversItsParameter) { testing::expect_detected(GetParam()); }

// Tolerance: 20 % of the hidden equivalent linear damping (fixture: b_1 and b_2 are not
// separable in one sea state); the errors seen were below 5 %.
const testing::Check kRoll = testing::equivalent_damping_check(Mode::Roll, 13.1, 0.2);
const testing::Check kPitch = testing::equivalent_damping_check(Mode::Pitch, 9.8, 0.2);

INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, DampingDetection,
    ::testing::Values(
        DetectionCase{"roll_1e11", {Cause::ViscousRollDamping, {{"b44_quadratic", 1e11}}}, kRoll, 7, {6, 1.0}, {}},
        DetectionCase{"roll_4e10", {Cause::ViscousRollDamping, {{"b44_quadratic", 4e10}}}, kRoll, 7, {6, 1.0}, {}},
        DetectionCase{"pitch_4e10", {Cause::ViscousPitchDamping, {{"b55_linear", 4e10}}}, kPitch, 2, {}, {}},
        DetectionCase{"pitch_1e10", {Cause::ViscousPitchDamping, {{"b55_linear", 1e10}}}, kPitch, 7, {}, {}}),
    testing::case_name);

}  // namespace
}  // namespace hydrobem::diagnosis
