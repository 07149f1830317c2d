// Detection of the causes seen in the horizontal motions: sensor_misalignment and
// horizontal_restoring (tests/diagnosis/detection_fixture.hpp states the case). The springs need
// waves that excite the horizontal motions near their natural period: a long swell (Hs 2 m,
// Tp 20 s, 0.16-1.3 rad/s) and moorings of a ship at a jetty (surge and sway natural periods
// 2 pi sqrt((M + A_inf) / c), about 30 s and 40 s for the two sizes) with line and fender damping
// of 4e6 N s/m (about 10 % of critical): without it the springs' resonance rings longer than a
// record and no 600 s replay can follow it (docs/diagnosis.md sec. 4).
#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::DetectionCase;
using testing::parameter_check;

class HorizontalDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(HorizontalDetection, NamesTheHiddenCauseAndRecoversItsParameter) { testing::expect_detected(GetParam()); }

const testing::Sea kSwell{SyntheticWaveKind::Spectrum, 2.0, 20.0, 150.0, 12.0, 4e6};

Effect springs(double c) { return {Cause::HorizontalRestoring, {{"c11_n_per_m", c}, {"c22_n_per_m", c}, {"c66_n_m_per_rad", c * 54.0 * 54.0}}}; }

// Tolerances: 1 deg on the misalignment (the fit is low by 5-8 %: 9.2 for 10 deg, 5.7 for 6 deg;
// standard errors 0.2-0.3 deg); 30 % on the sway spring.
INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, HorizontalDetection,
    ::testing::Values(
        DetectionCase{"misalignment_10", {Cause::SensorMisalignment, {{"misalignment_deg", 10.0}}}, testing::frame_rotation_check(1.0), 2, {}, {}},
        DetectionCase{"misalignment_6", {Cause::SensorMisalignment, {{"misalignment_deg", 6.0}}}, testing::frame_rotation_check(1.0), 7, {}, {}},
        DetectionCase{"springs_44", springs(4.4e6), testing::relative_parameter_check("c22_n_per_m", 0.3), 2, {}, kSwell},
        DetectionCase{"springs_25", springs(2.5e6), testing::relative_parameter_check("c22_n_per_m", 0.3), 7, {}, kSwell}),
    testing::case_name);

}  // namespace
}  // namespace hydrobem::diagnosis
