// libFuzzer harness: an experiment folder's experiment.toml (experiments/experiment_folder.hpp),
// loaded with the fixed records and tables of experiment_fixture.hpp.
#include "experiments/experiment_folder.hpp"
#include "tests/fuzz/experiment_fixture.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hydrobem::fuzz::write_experiment_fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  hydrobem::fuzz::write_input("experiment/experiment.toml", data, size);
  hydrobem::fuzz::expect_refusal_or_result([] {
    hydrobem::experiments::load_experiment(hydrobem::fuzz::scratch_folder() / "experiment");
  });
  return 0;
}
