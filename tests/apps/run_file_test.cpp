// Bad run files: each is a clear error naming the run file, the line and the key, with a
// non-zero exit code and no output written.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run/run_file.hpp"
#include "core/error.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

// A valid run file, one statement per line (line numbers matter below).
const std::vector<std::string> kValidLines = {
    "title = \"run file checks\"",  // 1
    "[mesh]",                       // 2
    "generator = \"hemisphere\"",   // 3
    "panels = 64",                  // 4
    "[environment]",                // 5
    "depth = \"infinite\"",         // 6
    "[frequencies]",                // 7
    "unit = \"rad/s\"",             // 8
    "values = [1.0, 2.0]",          // 9
    "[headings]",                   // 10
    "values = [0.0]",               // 11
};

// Writes the valid run file with line `line` (1-based) replaced by `text` into `folder`.
std::filesystem::path write_run_file(const std::filesystem::path& folder, int line,
                                     const std::string& text) {
  const auto path = folder / "bad.toml";
  std::ofstream out(path);
  for (int i = 1; i <= static_cast<int>(kValidLines.size()); ++i) {
    out << (i == line ? text : kValidLines[i - 1]) << "\n";
  }
  return path;
}

// One bad run file: line `line` of the valid one replaced by `text` (which may span lines);
// the error names `key` at `reported_line` and contains `rule`.
struct BadRunFile {
  const char* name;  // the test's name
  int line;
  const char* text;
  int reported_line;
  const char* key;
  const char* rule;
};

const BadRunFile kBadRunFiles[] = {
    {"UnknownKey", 6, "depht = 10.0", 6, "environment.depht", "unknown key"},
    {"NegativeDepth", 6, "depth = -3.0", 6, "environment.depth", "must be > 0 m"},
    {"EmptyFrequencyList", 9, "values = []", 9, "frequencies.values", "must not be empty"},
    {"FractionalFrequencyCount", 9, "start = 1.0\nstop = 2.0\ncount = 2.5", 11, "frequencies.count",
     "must be a whole number >= 1"},
    {"HeadingOutOfRange", 11, "values = [0.0, 400.0]", 11, "headings.values", "outside [-360, 360]"},
    {"MissingMeshFile", 3, "file = \"nowhere.gdf\"", 3, "mesh.file", "no such file"},
    {"WrongType", 4, "panels = \"many\"", 4, "mesh.panels", "must be a number, not a string"},
    {"UnknownGenerator", 3, "generator = \"submarine\"", 3, "mesh.generator", "submarine"},
    {"DimensionOfAnotherGenerator", 4, "length = 3.0", 4, "mesh.length", "not a dimension of the hemisphere"},
    {"EvenPanelsOfAHemisphere", 4, "even_panels = true", 4, "mesh.even_panels",
     "applies to the tanker and esso-osaka generators only"},
    {"NegativeMass", 11, "values = [0.0]\n[mass]\nmass = -5.0", 13, "mass.mass", "must be > 0 kg"},
    {"CentreOfGravityOfTwoNumbers", 11, "values = [0.0]\n[mass]\ncog = [0.0, 1.0]", 13, "mass.cog",
     "must have 3 numbers, not 2"},
    {"StiffnessMatrixWithTooFewRows", 11, "values = [0.0]\n[stiffness]\nexternal = [[1, 2]]", 13,
     "stiffness.external", "6 rows of 6 numbers"},
    {"NonPositiveLidPanelSize", 11, "values = [0.0]\n[solver]\nlid_panel_size = 0.0", 13,
     "solver.lid_panel_size", "must be > 0 m"},
    {"LidPanelSizeWithoutALid", 11, "values = [0.0]\n[solver]\nlid = false\nlid_panel_size = 0.3", 14,
     "solver.lid_panel_size", "needs lid = true"},
    {"UnknownOutputFormat", 11, "values = [0.0]\n[output]\nformats = [\"csv\", \"pdf\"]", 13, "output.formats",
     "\"pdf\" is not one of"},
};

class RunFileRejects : public testing::TestWithParam<BadRunFile> {};

// Solving the bad run file fails with exit code 1, a message that starts with
// "bad.toml:LINE: KEY: " and contains the rule, and writes no output folder.
TEST_P(RunFileRejects, ABadValueNamingTheFileTheLineAndTheKey) {
  const BadRunFile& bad = GetParam();
  const auto folder = scratch_folder();
  const auto path = write_run_file(folder, bad.line, bad.text);
  const CommandResult r = run_hydrobem("solve --quiet \"" + path.string() + "\"", folder);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string where = path.string() + ":" + std::to_string(bad.reported_line) + ": " + bad.key + ": ";
  EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in: " << r.err;
  EXPECT_NE(r.err.find(bad.rule), std::string::npos) << "expected '" << bad.rule << "' in: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "results"));
}

INSTANTIATE_TEST_SUITE_P(RunFile, RunFileRejects, testing::ValuesIn(kBadRunFiles),
                         [](const testing::TestParamInfo<BadRunFile>& info) { return std::string(info.param.name); });

TEST(RunFile, ValidRunFileReadsWithItsFrequenciesInRadiansPerSecond) {
  const auto folder = scratch_folder();
  const run::RunSpec spec = run::read_run_file(write_run_file(folder, 0, ""));
  EXPECT_EQ(spec.omega, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(spec.headings_deg, (std::vector<double>{0.0}));
  EXPECT_EQ(spec.bodies.front().mesh.panels, 64u);
  EXPECT_TRUE(std::isinf(spec.depth));
  EXPECT_EQ(spec.output_folder, folder / "results");
  EXPECT_EQ(spec.output_prefix, "bad");
}

// [solver] lid_panel_size reaches the generated lid: the .out's free-surface panel count falls as
// the size grows, the default (twice the median body panel) in between.
TEST(RunFile, ALidPanelSizeSizesTheGeneratedLid) {
  const auto folder = scratch_folder();
  auto lid_panels = [&](const std::string& size_line) {
    const auto path = folder / "lid.toml";
    std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = 400\n"
                        << "[frequencies]\nunit = \"rad/s\"\nvalues = [1.0]\n[headings]\nvalues = [0.0]\n"
                        << "[solver]\nlimits = false\n" << size_line << "\n"
                        << "[output]\nformats = [\"wamit\"]\n"
                        << "[mass]\ncog = [0.0, 0.0, -0.2]\ngyration_radii = [0.5, 0.5, 0.5]\n";
    if (!size_line.empty()) {
      EXPECT_DOUBLE_EQ(run::read_run_file(path).lid_panel_size, std::stod(size_line.substr(17)));
    }
    const CommandResult r = run_hydrobem("solve --quiet \"" + path.string() + "\"", folder);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string out = read_text(folder / "results/lid.out");
    const std::string label = "Free surface panels:";
    const auto at = out.find(label);
    EXPECT_NE(at, std::string::npos) << out;
    return at == std::string::npos ? 0 : std::stoi(out.substr(at + label.size()));
  };
  const int fine = lid_panels("lid_panel_size = 0.15");
  const int automatic = lid_panels("");
  const int coarse = lid_panels("lid_panel_size = 0.8");
  EXPECT_GT(fine, automatic);
  EXPECT_GT(automatic, coarse);
  EXPECT_GT(coarse, 0);
}

TEST(RunFile, HertzAndPeriodRangesBecomeAscendingOmega) {
  const auto folder = scratch_folder();
  std::ofstream(folder / "hz.toml") << "[mesh]\ngenerator = \"hemisphere\"\n"
                                       "[frequencies]\nunit = \"Hz\"\nstart = 0.2\nstop = 5.0\n"
                                       "count = 25\n[headings]\nstart = 240\nstop = 260\nstep = 5\n";
  const run::RunSpec hz = run::read_run_file(folder / "hz.toml");
  ASSERT_EQ(hz.omega.size(), 25u);
  constexpr double kRoundOff = 1e-12;
  EXPECT_NEAR(hz.omega.front(), 2.0 * std::numbers::pi * 0.2, kRoundOff);
  EXPECT_NEAR(hz.omega.back(), 2.0 * std::numbers::pi * 5.0, kRoundOff);
  EXPECT_EQ(hz.headings_deg, (std::vector<double>{240, 245, 250, 255, 260}));

  std::ofstream(folder / "period.toml") << "[mesh]\ngenerator = \"hemisphere\"\n"
                                           "[frequencies]\nunit = \"s\"\nvalues = [10.0, 5.0, 2.0]\n"
                                           "[headings]\nvalues = [0]\n";
  const run::RunSpec period = run::read_run_file(folder / "period.toml");
  ASSERT_EQ(period.omega.size(), 3u);
  EXPECT_NEAR(period.omega[0], 2.0 * std::numbers::pi / 10.0, kRoundOff);
  EXPECT_NEAR(period.omega[2], 2.0 * std::numbers::pi / 2.0, kRoundOff);
}

TEST(RunFile, RunFileWithoutMeshIsAnErrorNamingTheMeshTable) {
  const auto folder = scratch_folder();
  std::ofstream(folder / "no_mesh.toml") << "[frequencies]\nunit = \"rad/s\"\nvalues = [1.0]\n";
  try {
    run::read_run_file(folder / "no_mesh.toml");
    FAIL() << "a run file without [mesh] was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "mesh");
  }
}

}  // namespace
}  // namespace hydrobem::test
