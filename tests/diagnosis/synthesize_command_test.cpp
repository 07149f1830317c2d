// `hydrobem synthesize SPEC.toml` with [output] method = "exact_frequency": the folder is the
// exact synthesizer's (diagnosis/exact_synthesis.hpp) of the file's spec, record for record; a
// method it does not know, or waves the exact synthesizer does not make, are refused naming the
// file, the line and the key, with a non-zero exit.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "diagnosis/exact_synthesis.hpp"
#include "experiments/experiment_folder.hpp"
#include "diagnosis/synthesize.hpp"

namespace hydrobem::diagnosis {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = 0;
  std::string output;
};

Result run(const std::string& arguments) {
  const std::string command = std::string(HYDROBEM_BINARY) + " " + arguments + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  r.status = pclose(pipe);
  return r;
}

std::string spec_toml(const std::string& method, const std::string& kind) {
  const std::string tables = (fs::path(HYDROBEM_TEST_DATA) / "wamit" / "07_fpso_ship_higherorder_deep" / "fpso").string();
  return "name = \"exact-cli\"\n[model]\ntables = \"" + tables +
         "\"\nwater_depth_m = \"infinite\"\ndensity_kg_m3 = 1025.0\ngravity_m_s2 = 9.80665\nmass_kg = 9.0e7\n"
         "cog_m = [0.0, 0.0, -1.0]\ngyration_radii_m = [16.3, 54.0, 54.0]\n\n[[gauges]]\nname = \"S1\"\nx_m = 0.0\ny_m = -80.0\n\n"
         "[waves]\nkind = \"" + kind + "\"\nheading_deg = 150.0\nsignificant_height_m = 3.0\npeak_period_s = 10.0\n"
         "group_omega_rad_s = 0.6\ngroup_bandwidth_rad_s = 0.1\n\n"
         "[[effects]]\ncause = \"gm_error\"\ngm_change_m = 0.3\n\n[noise]\ngauge_fraction = 0.02\nmotion_fraction = 0.02\n\n"
         "[output]\nfolder = \"out\"\nrepeats = 2\nduration_s = 300.0\nsample_rate_hz = 1.0\nseed = 3\nmethod = \"" + method + "\"\n";
}

class SynthesizeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("exact_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path write(const std::string& text) {
    const fs::path file = root_ / "spec.toml";
    std::ofstream(file) << text;
    return file;
  }
  fs::path root_;
};

TEST_F(SynthesizeCommand, ExactMethodWritesTheExactSynthesizersFolder) {
  const fs::path file = write(spec_toml("exact_frequency", "spectrum"));
  const Result r = run("synthesize --quiet " + file.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const experiments::Experiment e = experiments::load_experiment(root_ / "out");
  ASSERT_EQ(e.runs.size(), 2u);
  const ExactSynthesisSpec spec = exact_spec_from(diagnosis::read_synthesis_file(file).spec);
  const ExactRepeat expected = synthesize_exact_repeat(spec, 1);
  const experiments::Record& record = e.runs[1].record;
  ASSERT_EQ(record.samples, static_cast<std::size_t>(expected.motions.rows()));
  const double scale = expected.motions.col(3).cwiseAbs().maxCoeff();
  EXPECT_NEAR((record.motion(experiments::Mode::Roll) - expected.motions.col(3)).cwiseAbs().maxCoeff(), 0.0, 1e-8 * scale);
  EXPECT_NEAR((record.gauge("S1") - expected.gauges[0]).cwiseAbs().maxCoeff(), 0.0, 1e-8 * expected.gauges[0].cwiseAbs().maxCoeff());
  EXPECT_DOUBLE_EQ(e.ship.gyration_radii[0], 16.3);
}

TEST_F(SynthesizeCommand, UnknownMethodAndWavesTheExactMethodCannotMakeAreRefusedWithTheirKey) {
  const fs::path file = write(spec_toml("exact", "spectrum"));
  Result r = run("synthesize " + file.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("spec.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("output.method"), std::string::npos) << r.output;
  write(spec_toml("exact_frequency", "wave_groups"));
  r = run("synthesize " + file.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("waves.kind"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out" / "experiment.toml"));
}

}  // namespace
}  // namespace hydrobem::diagnosis
