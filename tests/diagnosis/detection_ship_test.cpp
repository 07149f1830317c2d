// Detection of the causes that change the ship's roll stiffness or inertia: inertia_error and
// gm_error (tests/diagnosis/detection_fixture.hpp states the case). Both move the roll natural
// frequency; only the frequency dependence of the response tells them apart (-w^2 dI against a
// constant dC), so the near-limit sizes are the smallest at which the right one is NAMED: a GM
// change of -0.05 m is detected (3 % held-out gain) but named inertia_error, by a hair.
#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::DetectionCase;
using testing::parameter_check;

class ShipDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(ShipDetection, NamesTheHiddenCauseAndRecoversItsParameter) { testing::expect_detected(GetParam()); }

// Tolerances: 0.01 on the inertia factor and 0.05 m on the GM change (the fits' standard errors
// are 0.001 and 0.006 m; their errors seen 0.0015 and 0.004 m).
INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, ShipDetection,
    ::testing::Values(
        DetectionCase{"inertia_115", {Cause::InertiaError, {{"roll_inertia_factor", 1.15}}}, parameter_check("roll_inertia_factor", 0.01), 2, {}, {}},
        DetectionCase{"inertia_102", {Cause::InertiaError, {{"roll_inertia_factor", 1.02}}}, parameter_check("roll_inertia_factor", 0.01), 7, {}, {}},
        DetectionCase{"gm_05", {Cause::GmError, {{"gm_change_m", -0.5}}}, parameter_check("gm_change_m", 0.05), 2, {}, {}},
        DetectionCase{"gm_02", {Cause::GmError, {{"gm_change_m", -0.2}}}, parameter_check("gm_change_m", 0.05), 7, {}, {}}),
    testing::case_name);

}  // namespace
}  // namespace hydrobem::diagnosis
