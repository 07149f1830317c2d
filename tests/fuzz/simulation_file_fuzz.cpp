// libFuzzer harness: the simulation file of `hydrobem simulate` (timedomain/simulation_file.hpp).
#include "timedomain/simulation_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("simulation.toml", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::timedomain::read_simulation_file(path); });
  return 0;
}
