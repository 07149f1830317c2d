// The diagnosis report (diagnosis/report.hpp): its JSON has exactly the keys of
// spec/measured-data.md with the diagnosis's values, and its report folder holds files a user
// and a program can read, on a small synthetic experiment of the FPSO (tests/data/wamit/07).
// The Diagnosis here is made by hand: what diagnose() finds is tested with diagnose itself.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "diagnosis/report.hpp"
#include "diagnosis/synthesize.hpp"
#include "tests/diagnosis/fpso_ship.hpp"
#include "timedomain/simulation_file.hpp"

namespace hydrobem::diagnosis {
namespace {

namespace fs = std::filesystem;

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

CandidateFit roll_damping_fit() {
  CandidateFit fit;
  fit.effects = {Effect{Cause::ViscousRollDamping, {{"b44_linear", 1.2e8}, {"b44_quadratic", 3.0e9}}}};
  fit.parameters = {{"b44_linear", "N m s/rad", 1.2e8, 0.1e8}, {"b44_quadratic", "N m s^2/rad^2", 3.0e9, 0.4e9}};
  fit.error_after = {{Mode::Roll, 0.18}, {Mode::Pitch, 0.93}};
  fit.held_out_error = 0.55;
  fit.aic = -412.0;
  fit.significant = true;
  fit.evidence = "held-out repeats: roll NRMSE 0.61 -> 0.18; AIC -412";
  return fit;
}

// A gauge gain that "explains" the motions by switching the waves off: at its bound 4, rejected.
CandidateFit gauge_gain_at_bound() {
  CandidateFit fit;
  fit.effects = {Effect{Cause::WaveGaugeGain, {{"gauge_gain", 3.9999}}}};
  fit.parameters = {{"gauge_gain", "-", 3.9999, 1e-4}};
  fit.error_after = {{Mode::Roll, 0.2}, {Mode::Pitch, 0.5}};
  fit.held_out_error = 0.35;
  fit.aic = -500.0;
  fit.at_bound = {{"gauge_gain", 3.9999, 4.0}};
  fit.evidence = "drop in 5 of 5 repeats; rejected: parameter gauge_gain = 4 at its bound 4";
  return fit;
}

// A roll damping of 9e17 N m s/rad that "explains" an over-predicted roll by switching it off:
// roll NRMSE 6.8 -> 1, the only mode it improves; rejected by rule (e).
CandidateFit roll_damping_switched_off() {
  CandidateFit fit;
  fit.effects = {Effect{Cause::ViscousRollDamping, {{"b44_linear", 9e17}, {"b44_quadratic", 0.0}}}};
  fit.parameters = {{"b44_linear", "N m s/rad", 9e17, 1e16}, {"b44_quadratic", "N m s^2/rad^2", 0.0, 1e9}};
  fit.error_after = {{Mode::Roll, 1.0}, {Mode::Pitch, 0.93}};
  fit.held_out_error = 0.97;
  fit.aic = -300.0;
  fit.explains_nothing = {{Mode::Roll, 6.8, 1.0}};
  fit.evidence = "drop in 5 of 5 repeats; rejected: explains none of the motion it improves (NRMSE >= 0.95: roll 6.8 -> 1)";
  return fit;
}

// The spec's example: roll damping found on the plain model, nothing on top of it.
Diagnosis example_diagnosis() {
  Diagnosis d;
  d.baseline = {{Mode::Roll, 0.61}, {Mode::Pitch, 0.93}};
  d.noise_floor = {{Mode::Roll, 0.04}, {Mode::Pitch, 0.05}};
  CandidateFit offset;
  offset.effects = {Effect{Cause::HeadingOffset, {{"heading_offset_deg", 0.4}}}};
  offset.parameters = {{"heading_offset_deg", "deg", 0.4, 0.7}};
  offset.error_after = {{Mode::Roll, 0.60}, {Mode::Pitch, 0.92}};
  offset.held_out_error = 0.77;
  offset.aic = 1.5;
  offset.evidence = "held-out gain 0.01 below the noise threshold 0.03";
  CandidateFit wake;
  wake.effects = {Effect{Cause::FrequencyDependentHeading, {}}};
  wake.applicable = false;
  wake.aic = std::numeric_limits<double>::quiet_NaN();
  wake.evidence = "the experiment has no [passing_ship]";
  d.passes.push_back({{}, d.baseline, {roll_damping_fit(), offset, wake}});
  CandidateFit second = offset;
  second.effects.insert(second.effects.begin(), roll_damping_fit().effects.front());
  d.passes.push_back({roll_damping_fit().effects, roll_damping_fit().error_after, {second}});
  d.findings = {roll_damping_fit()};
  d.cause = Cause::ViscousRollDamping;
  d.alternatives = {Cause::InertiaError};
  d.extension = roll_damping_fit().effects;
  return d;
}

TEST(DiagnosisJson, HasExactlyTheSpecKeysWithTheDiagnosisValues) {
  const nlohmann::json j = to_json(example_diagnosis());
  // The spec's keys, and only the documented extras beside them.
  EXPECT_EQ(keys_of(j), (std::set<std::string>{"baseline", "findings", "cause", "alternatives", "revisits", "candidates",
                                               "skipped_start_s", "warnings"}));
  EXPECT_EQ(keys_of(j["baseline"]), (std::set<std::string>{"error", "metric", "noise_floor"}));
  EXPECT_EQ(j["baseline"]["noise_floor"]["pitch"].get<double>(), 0.05);
  EXPECT_EQ(j["alternatives"], nlohmann::json::array({"inertia_error"}));
  EXPECT_TRUE(j["revisits"].is_array());
  EXPECT_EQ(j["baseline"]["metric"], "nrmse");
  EXPECT_EQ(j["baseline"]["error"]["roll"].get<double>(), 0.61);
  EXPECT_EQ(j["baseline"]["error"]["pitch"].get<double>(), 0.93);
  ASSERT_EQ(j["findings"].size(), 1u);
  const nlohmann::json& f = j["findings"][0];
  EXPECT_EQ(keys_of(f), (std::set<std::string>{"cause", "parameters", "uncertainty", "error_after", "evidence"}));
  EXPECT_EQ(f["cause"], "viscous_roll_damping");
  EXPECT_EQ(f["parameters"]["b44_linear"].get<double>(), 1.2e8);
  EXPECT_EQ(f["parameters"]["b44_quadratic"].get<double>(), 3.0e9);
  EXPECT_EQ(f["uncertainty"]["b44_quadratic"].get<double>(), 0.4e9);
  EXPECT_EQ(f["error_after"]["roll"].get<double>(), 0.18);
  EXPECT_EQ(f["evidence"], "held-out repeats: roll NRMSE 0.61 -> 0.18; AIC -412");
  EXPECT_EQ(j["cause"], "viscous_roll_damping");
}

TEST(DiagnosisJson, NoFindingReportsCauseNoneAndAnEmptyFindingsArray) {
  Diagnosis d;
  d.baseline = {{Mode::Heave, 0.05}};
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(j["cause"], "none");
  ASSERT_TRUE(j["findings"].is_array());
  EXPECT_TRUE(j["findings"].empty());
  EXPECT_EQ(j["baseline"]["error"]["heave"].get<double>(), 0.05);
}

TEST(DiagnosisJson, CandidatesListEveryFitOfEveryPassWithItsBaseAndSelection) {
  const nlohmann::json c = to_json(example_diagnosis())["candidates"];
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0]["pass"], 1);
  EXPECT_TRUE(c[0]["base"].empty());
  EXPECT_EQ(c[0]["cause"], "viscous_roll_damping");
  EXPECT_EQ(c[0]["significant"], true);
  EXPECT_EQ(c[0]["aic"].get<double>(), -412.0);
  EXPECT_EQ(c[0]["held_out_error"].get<double>(), 0.55);
  EXPECT_EQ(c[0]["units"]["b44_quadratic"], "N m s^2/rad^2");
  EXPECT_EQ(c[1]["cause"], "heading_offset");
  EXPECT_EQ(c[1]["significant"], false);
  EXPECT_EQ(c[2]["applicable"], false);
  // Not applicable: no held-out error or AIC (null); non-finite numbers are null too.
  EXPECT_TRUE(c[2]["aic"].is_null());
  EXPECT_TRUE(c[2]["held_out_error"].is_null());
  EXPECT_EQ(c[3]["pass"], 2);
  EXPECT_EQ(c[3]["base"], nlohmann::json::array({"viscous_roll_damping"}));
  EXPECT_EQ(c[3]["cause"], "heading_offset");
}

TEST(DiagnosisJson, ACandidateRejectedAtABoundListsTheParameterItsValueAndTheBound) {
  Diagnosis d = example_diagnosis();
  d.passes[0].candidates.insert(d.passes[0].candidates.begin(), gauge_gain_at_bound());
  const nlohmann::json c = to_json(d)["candidates"];
  EXPECT_EQ(c[0]["cause"], "wave_gauge_gain");
  EXPECT_EQ(c[0]["significant"], false);
  ASSERT_EQ(c[0]["at_bound"].size(), 1u);
  EXPECT_EQ(c[0]["at_bound"][0]["parameter"], "gauge_gain");
  EXPECT_EQ(c[0]["at_bound"][0]["value"].get<double>(), 3.9999);
  EXPECT_EQ(c[0]["at_bound"][0]["bound"].get<double>(), 4.0);
  EXPECT_NE(c[0]["evidence"].get<std::string>().find("at its bound 4"), std::string::npos);
  EXPECT_TRUE(c[1]["at_bound"].is_array());
  EXPECT_TRUE(c[1]["at_bound"].empty());  // roll damping: inside its range
}

TEST(DiagnosisJson, ACandidateThatExplainsNothingItImprovesListsTheModesWithTheirErrors) {
  Diagnosis d = example_diagnosis();
  d.passes[0].candidates.insert(d.passes[0].candidates.begin(), roll_damping_switched_off());
  const nlohmann::json c = to_json(d)["candidates"];
  EXPECT_EQ(c[0]["significant"], false);
  EXPECT_TRUE(c[0]["at_bound"].empty());
  ASSERT_EQ(c[0]["explains_nothing"].size(), 1u);
  EXPECT_EQ(c[0]["explains_nothing"][0]["mode"], "roll");
  EXPECT_EQ(c[0]["explains_nothing"][0]["before"].get<double>(), 6.8);
  EXPECT_EQ(c[0]["explains_nothing"][0]["after"].get<double>(), 1.0);
  EXPECT_TRUE(c[1]["explains_nothing"].is_array());
  EXPECT_TRUE(c[1]["explains_nothing"].empty());  // the accepted roll damping: roll 0.61 -> 0.18
}

TEST(DiagnosisJson, AnUncertaintyThatCannotBeEstimatedIsLeftOut) {
  Diagnosis d = example_diagnosis();
  d.findings.front().parameters[0].uncertainty = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json u = to_json(d)["findings"][0]["uncertainty"];
  EXPECT_FALSE(u.contains("b44_linear"));
  EXPECT_EQ(u["b44_quadratic"].get<double>(), 0.4e9);
}

// A small experiment of the FPSO (2 repeats, 200 s at 2 Hz) for the report's files.
fs::path synthetic_folder() {
  const fs::path folder = fs::temp_directory_path() / "hydrobem_diagnosis_report_test";
  fs::remove_all(folder);
  SynthesisSpec spec;
  spec.ship = testing::fpso_ship();
  spec.depth = std::numeric_limits<double>::infinity();
  spec.gauges = {{"S1", 0.0, -80.0}};
  spec.waves.spectrum.significant_height = 3.0;
  spec.waves.spectrum.peak_period = 11.0;
  spec.waves.spectrum.heading_deg = 140.0;
  spec.noise = {0.02, 0.02};
  spec.repeats = 2;
  spec.duration = 200.0;
  spec.sample_rate = 2.0;
  spec.warm_up = 60.0;
  synthesize_experiment(spec, folder);
  return folder;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DiagnosisReport, WritesReadableFilesAndAnExtendedSimulationFileThatLoads) {
  const Experiment e = load_experiment(synthetic_folder());
  const ShipModel ship = testing::fpso_ship();
  Diagnosis d = example_diagnosis();
  d.extension.push_back(Effect{Cause::HeadingOffset, {{"heading_offset_deg", 5.0}}});
  d.extension.push_back(Effect{Cause::GaugeTimeOffset, {{"time_offset_s", 0.5}}});
  d.passes[0].candidates.push_back(gauge_gain_at_bound());
  d.passes[0].candidates.push_back(roll_damping_switched_off());
  const fs::path folder = e.folder / "report";
  const std::vector<fs::path> files = write_report(d, e, ship, folder);

  for (const char* name : {"report.md", "diagnosis.json", "candidates.csv", "diagnosis_T01.svg", "diagnosis_T01_spectra.svg",
                           "diagnosis_T02.svg", "diagnosis_T02_spectra.svg", "extended_simulation.toml", "extended_T01_gauge.csv"}) {
    EXPECT_TRUE(fs::exists(folder / name)) << name;
    EXPECT_NE(std::find(files.begin(), files.end(), folder / name), files.end()) << name;
  }
  EXPECT_EQ(nlohmann::json::parse(read_text(folder / "diagnosis.json")), to_json(d));

  const std::string report = read_text(folder / "report.md");
  EXPECT_NE(report.find("## Named cause: `viscous_roll_damping`"), std::string::npos);
  EXPECT_NE(report.find("b44_quadratic = 3e+09 ± 4e+08 N m s^2/rad^2"), std::string::npos) << report;
  EXPECT_NE(report.find("| roll | 0.61 | 0.18 |"), std::string::npos) << report;  // the gain
  EXPECT_NE(report.find("## Candidates, pass 2 (on viscous_roll_damping"), std::string::npos);
  EXPECT_NE(report.find("| no (gauge_gain at its bound 4) |"), std::string::npos) << report;
  EXPECT_NE(report.find("| no (explains nothing: roll NRMSE 6.8 -> 1) |"), std::string::npos) << report;

  // candidates.csv: one row per candidate and parameter, every row as wide as the header.
  std::ifstream csv(folder / "candidates.csv");
  std::string line;
  std::getline(csv, line);
  const auto width = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  EXPECT_NE(line.find(",at_bound,explains_nothing,"), std::string::npos) << line;
  bool bound_written = false;  // the gauge gain's row: value, uncertainty, the bound it ended at, no mode of rule (e)
  int unexplained_rows = 0;    // the switched-off roll damping's rows: no bound, then roll
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), width) << line;
    bound_written = bound_written || line.find(",gauge_gain,-,3.9999,0.0001,4,,") != std::string::npos;
    unexplained_rows += line.find(",viscous_roll_damping,true,false,") != std::string::npos && line.find(",,roll,") != std::string::npos;
    ++rows;
  }
  // roll damping (2 parameters), offset, wake (none), gauge gain, the switched-off roll damping (2), pass 2's offset
  EXPECT_EQ(rows, 2 + 1 + 1 + 1 + 2 + 1);
  EXPECT_TRUE(bound_written);
  EXPECT_EQ(unexplained_rows, 2);

  for (const char* name : {"diagnosis_T01.svg", "diagnosis_T01_spectra.svg"}) {
    const std::string svg = read_text(folder / name);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
  }

  // The extended model as `hydrobem simulate` reads it: damping added, heading offset applied,
  // the causes the format cannot state listed in the [diagnosis] comment.
  const timedomain::SimulationFile sim = timedomain::read_simulation_file(folder / "extended_simulation.toml");
  constexpr double kRoundTrip = 1e-9;  // relative: 12 significant digits written
  EXPECT_NEAR(sim.external.damping.quadratic[3], 3.0e9, kRoundTrip * 3.0e9);
  EXPECT_NEAR(sim.external.damping.linear[3], 1.2e8, kRoundTrip * 1.2e8);
  EXPECT_NEAR(sim.mass(3, 3), ship.mass_matrix()(3, 3), kRoundTrip * ship.mass_matrix()(3, 3));
  EXPECT_EQ(sim.waves.kind, timedomain::WaveInputKind::Record);
  EXPECT_NEAR(sim.waves.heading_deg, 145.0, 1e-9);
  EXPECT_EQ(sim.waves.gauge_y, -80.0);
  EXPECT_NE(read_text(folder / "extended_simulation.toml").find("#   gauge_time_offset: time_offset_s = 0.5 s (NOT applied"),
            std::string::npos);
  fs::remove_all(e.folder);
}

}  // namespace
}  // namespace hydrobem::diagnosis
