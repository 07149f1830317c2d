// libFuzzer harness: WAMIT .cfg configuration file and the run parameters taken from it
// (rao/wamit_inputs.hpp).
#include "rao/wamit_inputs.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("case.cfg", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] {
    hydrobem::rao::run_parameters(hydrobem::rao::read_wamit_config(path));
  });
  return 0;
}
