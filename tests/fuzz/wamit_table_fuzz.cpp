// libFuzzer harness: one of WAMIT's numeric output files read by read_wamit_tables
// (rao/wamit_reader.hpp). One program per file: HYDROBEM_FUZZ_EXTENSION is ".1", ".2", ".3",
// ".4", ".hst" or ".mmx". For every file but the .1 the fuzzed file sits beside a fixed valid
// .1 (tests/fuzz/fixtures/sphere.1: the hemisphere's first periods), as read_wamit_tables needs
// it; a .1 is fuzzed alone.
#include <cstring>

#include "rao/wamit_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (std::strcmp(HYDROBEM_FUZZ_EXTENSION, ".1") != 0)
    hydrobem::fuzz::copy_fixture(hydrobem::fuzz::fuzz_fixtures() / "sphere.1", "case.1");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("case" HYDROBEM_FUZZ_EXTENSION, data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] {
    hydrobem::rao::read_wamit_tables(hydrobem::fuzz::scratch_folder() / "case",
                                     hydrobem::rao::WamitScaling{1025.0, 9.80665, 1.0});
  });
  return 0;
}
