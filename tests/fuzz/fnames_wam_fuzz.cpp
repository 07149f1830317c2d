// libFuzzer harness: WAMIT fnames.wam and the input set it names (rao/wamit_inputs.hpp), in a
// fixed folder holding the hemisphere's sphere.cfg, sphere.pot, sphere.frc and sphere.gdf, so
// that a valid list reads the whole set.
#include "rao/wamit_inputs.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto from = hydrobem::fuzz::test_data() / "wamit" / "01_hemisphere_R1_deep_quarter";
  for (const char* name : {"sphere.cfg", "sphere.pot", "sphere.frc"}) hydrobem::fuzz::copy_fixture(from / name, name);
  hydrobem::fuzz::copy_fixture(from / "sphere.GDF", "sphere.gdf");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("fnames.wam", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::rao::read_wamit_input_set(path); });
  return 0;
}
