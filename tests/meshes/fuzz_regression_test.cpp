// Inputs found by the libFuzzer harnesses (tests/fuzz/, docs/trust.md), minimized, in
// tests/data/fuzz-regressions/: each must now be refused with an InputError naming the file,
// the line and the field, in well under the time a hang would take.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/pnl_io.hpp"
#include "tests/core/input_error_of.hpp"

namespace hydrobem::meshes {
namespace {

using hydrobem::test::input_error_of;

const std::filesystem::path kRegressions = std::filesystem::path(HYDROBEM_TEST_DATA) / "fuzz-regressions";

// fuzz_ply: assimp 5.2 read this forever (a header without end_header).
TEST(FuzzRegression, PlyHeaderWithoutEndHeaderIsRefusedNotReadForever) {
  const std::string path = (kRegressions / "ply_without_end_header.ply").string();
  const InputError e = input_error_of([&] { read_mesh(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.field(), "end_header");
  EXPECT_EQ(e.line(), 5);  // the last line read looking for it
}

// fuzz_stl: a carriage return inside a number of an ASCII STL. assimp throws (and leaks its
// partial scene: tests/fuzz/lsan.supp); hydrobem must pass the refusal on, naming the file.
TEST(FuzzRegression, StlWithABrokenNumberIsRefusedNamingTheFile) {
  const std::string path = (kRegressions / "stl_carriage_return_in_number.stl").string();
  const InputError e = input_error_of([&] { read_mesh(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(e.message().find("real number"), std::string::npos) << e.message();
}

// fuzz_ply: a face index that overflows int crashed assimp's post-processing (SEGV).
TEST(FuzzRegression, PlyFaceIndexBeyondTheVerticesIsRefusedNotACrash) {
  const std::string path = (kRegressions / "ply_face_index_overflow.ply").string();
  const InputError e = input_error_of([&] { read_mesh(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(e.message().find("out of range"), std::string::npos) << e.message();
}

// fuzz_ply: a first line "plyply" skipped the header check (it wanted "ply") but not assimp's
// PLY importer, which crashed (SEGV) on the broken header after it.
TEST(FuzzRegression, PlyWithABrokenMagicLineIsRefusedNotACrash) {
  const std::string path = (kRegressions / "ply_broken_magic.ply").string();
  const InputError e = input_error_of([&] { read_mesh(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.field(), "magic");
}

// fuzz_nemoh: a node line of separators only (",,,,") split into no fields, and the reader took
// the first of none (undefined behaviour, caught by UBSan).
TEST(FuzzRegression, NemohNodeLineWithoutFieldsIsRefusedNamingTheLine) {
  const std::string path = (kRegressions / "nemoh_node_line_of_commas.dat").string();
  const InputError e = input_error_of([&] { read_nemoh_dat(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.field(), "node number");
  EXPECT_EQ(e.line(), 2);
}

}  // namespace
}  // namespace hydrobem::meshes
