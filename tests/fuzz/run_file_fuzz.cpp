// libFuzzer harness: the run file of `hydrobem solve` (run/run_file.hpp).
#include "run/run_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("run.toml", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::run::read_run_file(path); });
  return 0;
}
