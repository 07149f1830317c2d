// libFuzzer harness: the synthesis spec of `hydrobem synthesize` (diagnosis/synthesize.hpp), with
// the fixed tables and experiment folder of experiment_fixture.hpp for [model] to name
// (tables = "tables/case" or experiment = "experiment").
#include "diagnosis/synthesize.hpp"
#include "tests/fuzz/experiment_fixture.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hydrobem::fuzz::write_experiment_fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("spec.toml", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::diagnosis::read_synthesis_file(path); });
  return 0;
}
