// Inputs found by the libFuzzer harnesses (tests/fuzz/, docs/trust.md), minimized, in
// tests/data/fuzz-regressions/: each must now be refused with an InputError naming the file,
// the line and the field.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "rao/wamit_reader.hpp"
#include "tests/core/input_error_of.hpp"

namespace hydrobem::rao {
namespace {

using hydrobem::test::input_error_of;

const std::filesystem::path kRegressions = std::filesystem::path(HYDROBEM_TEST_DATA) / "fuzz-regressions";

// fuzz_wamit_1: I = 33333 made every table 33333 x 33333 per period (8.9 GB, out of memory).
TEST(FuzzRegression, WamitModeIndexBeyondTheLimitIsRefusedBeforeSizingTables) {
  const auto prefix = kRegressions / "wamit_mode_index_33333";
  const InputError e = input_error_of([&] { read_wamit_tables(prefix, WamitScaling{1025.0, 9.80665, 1.0}); });
  EXPECT_EQ(e.file(), prefix.string() + ".1");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "I");
  EXPECT_NE(e.message().find("1..600"), std::string::npos) << e.message();
}

}  // namespace
}  // namespace hydrobem::rao
