#pragma once
// The fixed folder of the experiment and synthesis harnesses, in the scratch folder:
//   tables/case.1, tables/case.3     the hemisphere's first periods (tests/fuzz/fixtures/)
//   experiment/experiment.toml       a valid experiment folder using those tables
//   experiment/decay/roll_01.csv, experiment/runs/T01.csv
// A harness then overwrites the one file it fuzzes.
#include "tests/fuzz/fuzz_support.hpp"

namespace hydrobem::fuzz {

inline void write_experiment_fixture() {
  const auto fixtures = fuzz_fixtures();
  copy_fixture(fixtures / "sphere.1", "tables/case.1");
  copy_fixture(fixtures / "sphere.3", "tables/case.3");
  for (const char* name : {"experiment.toml", "decay/roll_01.csv", "runs/T01.csv"})
    copy_fixture(fixtures / "experiment" / name, std::string("experiment/") + name);
}

}  // namespace hydrobem::fuzz
