// libFuzzer harness: an experiment folder's CSV record (experiments/experiment_folder.hpp): the
// fuzzed file is runs/T01.csv of the fixed folder of experiment_fixture.hpp, loaded whole.
#include "experiments/experiment_folder.hpp"
#include "tests/fuzz/experiment_fixture.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hydrobem::fuzz::write_experiment_fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  hydrobem::fuzz::write_input("experiment/runs/T01.csv", data, size);
  hydrobem::fuzz::expect_refusal_or_result([] {
    hydrobem::experiments::load_experiment(hydrobem::fuzz::scratch_folder() / "experiment");
  });
  return 0;
}
