// Detection of the causes that act on the waves and the gauge record: heading_offset,
// gauge_time_offset, wave_gauge_gain (tests/diagnosis/detection_fixture.hpp states the case:
// the FPSO in JONSWAP Hs 3 m, Tp 10 s at 150 deg). "Near the detection limit": the smallest size
// a short scan of sizes still found (docs/diagnosis.md, sec. 4, lists the scan).
#include "tests/diagnosis/detection_fixture.hpp"

namespace hydrobem::diagnosis {
namespace {

using testing::DetectionCase;
using testing::parameter_check;

class WaveDetection : public ::testing::TestWithParam<DetectionCase> {};

TEST_P(WaveDetection, NamesTheHiddenCauseAndRecoversItsParameter) { testing::expect_detected(GetParam()); }

// Tolerances: 1 deg on a heading and 0.1 s on a time offset (many standard errors of the fits,
// which are 0.05-0.07 deg and 0.005-0.007 s, and well inside what matters to a user). The gauge
// gain: 0.06, because the fit is biased high by about 5 % (with nothing hidden it reaches 1.05,
// not significant): a larger gain also shrinks the plain model's surplus surge and sway
// response, the floor of docs/diagnosis.md sec. 4.
INSTANTIATE_TEST_SUITE_P(
    HiddenEffects, WaveDetection,
    ::testing::Values(
        DetectionCase{"heading_10", {Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}, parameter_check("heading_offset_deg", 1.0), 2, {}, {}},
        DetectionCase{"heading_3", {Cause::HeadingOffset, {{"heading_offset_deg", 3.0}}}, parameter_check("heading_offset_deg", 1.0), 7, {}, {}},
        DetectionCase{"time_1", {Cause::GaugeTimeOffset, {{"time_offset_s", 1.0}}}, parameter_check("time_offset_s", 0.1), 2, {}, {}},
        DetectionCase{"time_03", {Cause::GaugeTimeOffset, {{"time_offset_s", 0.3}}}, parameter_check("time_offset_s", 0.1), 7, {}, {}},
        DetectionCase{"gain_110", {Cause::WaveGaugeGain, {{"gauge_gain", 1.10}}}, parameter_check("gauge_gain", 0.06), 2, {6, 1.0}, {}},
        DetectionCase{"gain_102", {Cause::WaveGaugeGain, {{"gauge_gain", 1.02}}}, parameter_check("gauge_gain", 0.06), 7, {}, {}}),
    testing::case_name);

}  // namespace
}  // namespace hydrobem::diagnosis
