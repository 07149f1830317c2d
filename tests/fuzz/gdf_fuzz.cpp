// libFuzzer harness: WAMIT .gdf geometry (meshes/gdf_io.hpp).
#include "meshes/gdf_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("input.gdf", data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::meshes::read_gdf(path); });
  return 0;
}
