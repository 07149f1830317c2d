// libFuzzer harness: HAMS .pnl hull mesh (meshes/pnl_io.hpp).
#include "meshes/pnl_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("HullMesh.pnl", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::meshes::read_hams_pnl(path); });
  return 0;
}
