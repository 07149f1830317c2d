// libFuzzer harness: NEMOH .dat solver mesh (meshes/pnl_io.hpp).
#include "meshes/pnl_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("mesh.dat", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::meshes::read_nemoh_dat(path); });
  return 0;
}
