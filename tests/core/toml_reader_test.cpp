// The shared TOML reader: typed values, and every bad value an InputError naming the file, the
// line of the value and the dotted key.
#include "core/toml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/core/input_error_of.hpp"

namespace hydrobem {
namespace {

// Writes `text` to a file of its own in the temporary folder and returns its path.
std::filesystem::path write_toml(const std::string& name, const std::string& text) {
  const auto folder = std::filesystem::temp_directory_path() / "hydrobem_toml_reader_test";
  std::filesystem::create_directories(folder);
  const auto path = folder / (name + ".toml");
  std::ofstream(path) << text;
  return path;
}

using test::input_error_of;

void expect_error(const InputError& e, const std::filesystem::path& file, long line, const std::string& key,
                  const std::string& rule) {
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), key) << e.what();
  EXPECT_NE(e.message().find(rule), std::string::npos) << "expected '" << rule << "' in: " << e.what();
}

TEST(TomlReader, ReadsTypedValuesOfNestedTables) {
  const auto path = write_toml("typed",
                               "title = \"barge\"\n"
                               "[environment]\n"
                               "depth = \"infinite\"\n"
                               "rho = 1025\n"
                               "[mass]\n"
                               "cog = [0, 0, -1.5]\n"
                               "inertia = [[1, 0, 0], [0, 2, 0], [0, 0, 3]]\n"
                               "panels = 800.0\n"
                               "lid = true\n"
                               "[[gauges]]\nname = \"WP1\"\n[[gauges]]\nname = \"WP2\"\n");
  const TomlReader r(path);
  const toml::table& root = r.root();
  EXPECT_EQ(r.text(root, "", "title"), "barge");
  const toml::table& env = r.required_table(root, "", "environment");
  EXPECT_TRUE(std::isinf(*r.depth(env, "environment", "depth")));
  EXPECT_EQ(r.positive(env, "environment", "rho", "kg/m^3"), 1025.0);
  EXPECT_FALSE(r.number(env, "environment", "g").has_value());
  const toml::table* mass = r.table(root, "", "mass");
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(*r.vector<3>(*mass, "mass", "cog"), Eigen::Vector3d(0, 0, -1.5));
  EXPECT_EQ(r.matrix(*mass, "mass", "inertia", 3, 3)->diagonal(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.count(*mass, "mass", "panels"), 800u);
  EXPECT_EQ(r.boolean(*mass, "mass", "lid"), true);
  const auto gauges = r.tables(root, "", "gauges");
  ASSERT_EQ(gauges.size(), 2u);
  EXPECT_EQ(r.required_text(*gauges[1], "gauges", "name"), "WP2");
  EXPECT_EQ(*r.relative_path(*gauges[0], "gauges", "name"), path.parent_path() / "WP1");
}

TEST(TomlReader, RejectsAnUnknownKeyNamingItsLineAndTheKnownKeys) {
  const auto path = write_toml("unknown", "[environment]\nrho = 1025\ndepht = 3\n");
  const TomlReader r(path);
  const InputError e =
      input_error_of([&] { r.only_keys(r.required_table(r.root(), "", "environment"), "environment", {"rho", "depth"}); });
  expect_error(e, path, 3, "environment.depht", "unknown key (expected one of: rho, depth)");
}

TEST(TomlReader, RejectsAWrongTypeNamingBothTypes) {
  const auto path = write_toml("type", "[mesh]\npanels = \"many\"\n");
  const TomlReader r(path);
  const toml::table& mesh = r.required_table(r.root(), "", "mesh");
  expect_error(input_error_of([&] { r.number(mesh, "mesh", "panels"); }), path, 2, "mesh.panels",
               "must be a number, not a string");
  expect_error(input_error_of([&] { r.boolean(mesh, "mesh", "panels"); }), path, 2, "mesh.panels",
               "must be true or false, not a string");
  expect_error(input_error_of([&] { r.table(mesh, "mesh", "panels"); }), path, 2, "mesh.panels",
               "must be a table, not a string");
}

TEST(TomlReader, NamesTheElementOfAnArrayThatIsNotANumber) {
  const auto path = write_toml("element", "k = [[1, 2], [3, \"x\"]]\nv = [1, 2]\n");
  const TomlReader r(path);
  expect_error(input_error_of([&] { r.matrix(r.root(), "", "k", 2, 2); }), path, 1, "k[1][1]", "must be a number");
  expect_error(input_error_of([&] { r.vector<3>(r.root(), "", "v"); }), path, 2, "v", "must have 3 numbers, not 2");
  expect_error(input_error_of([&] { r.matrix(r.root(), "", "k", 3, 2); }), path, 1, "k", "3 rows of 2 numbers");
}

TEST(TomlReader, RejectsNonPositiveValuesAndDepthsWithTheUnit) {
  const auto path = write_toml("positive", "rho = -1.5\ndepth = 0\nsea = \"deep\"\nn = 2.5\n");
  const TomlReader r(path);
  const toml::table& root = r.root();
  expect_error(input_error_of([&] { r.positive(root, "", "rho", "kg/m^3"); }), path, 1, "rho", "must be > 0 kg/m^3, not -1.5");
  expect_error(input_error_of([&] { r.depth(root, "", "depth"); }), path, 2, "depth", "must be > 0 m");
  expect_error(input_error_of([&] { r.depth(root, "", "sea"); }), path, 3, "sea", "\"infinite\" or metres > 0");
  expect_error(input_error_of([&] { r.count(root, "", "n"); }), path, 4, "n", "whole number >= 1");
}

TEST(TomlReader, ReportsAMissingKeyAtItsTable) {
  const auto path = write_toml("missing", "title = \"t\"\n\n[record]\nstart_s = 0\n");
  const TomlReader r(path);
  const toml::table& record = r.required_table(r.root(), "", "record");
  expect_error(input_error_of([&] { r.required_number(record, "record", "duration_s"); }), path, 3, "record.duration_s",
               "is required");
  expect_error(input_error_of([&] { r.required_table(r.root(), "", "ship", "mass_kg, cog_m"); }), path, 1, "ship",
               "is required: mass_kg, cog_m");
  expect_error(input_error_of([&] { r.existing_file(r.root(), "", "title"); }), path, 1, "title", "no such file");
}

TEST(TomlReader, PlacesAValidateErrorAtTheTableAndAnEnumErrorAtTheKey) {
  const auto path = write_toml("checked", "[waves]\n\ntype = \"tsunami\"\n");
  const TomlReader r(path);
  const toml::table& waves = r.required_table(r.root(), "", "waves");
  const auto parse = [](const std::string& word) -> int {
    if (word == "regular") return 1;
    throw InputError("", 0, "type", "'" + word + "' is not one of: regular");
  };
  expect_error(input_error_of([&] { r.choice(waves, "waves", "type", parse); }), path, 3, "waves.type", "'tsunami'");
  expect_error(input_error_of([&] { r.checked(waves, "waves", [] { throw InputError("", 0, "ramp", "must be >= 0 s"); }); }),
               path, 1, "waves.ramp", "must be >= 0 s");
}

TEST(TomlReader, RejectsAMissingFileAndInvalidTomlNamingTheLine) {
  const auto missing = std::filesystem::temp_directory_path() / "hydrobem_no_such_file.toml";
  expect_error(input_error_of([&] { TomlReader r(missing); }), missing, 0, "", "no such file");
  const auto path = write_toml("invalid", "a = 1\nb = [1, 2\n");
  const InputError e = input_error_of([&] { TomlReader r(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_GE(e.line(), 2) << e.what();
}

}  // namespace
}  // namespace hydrobem
