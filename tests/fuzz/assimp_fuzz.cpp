// libFuzzer harness: STL, OBJ or PLY through the assimp wrapper (meshes/assimp_io.hpp), through
// read_mesh as `mesh info` reads them. One program per format: HYDROBEM_FUZZ_EXTENSION is the
// file extension (".stl", ".obj", ".ply"), which is how assimp picks its importer.
#include "meshes/mesh_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto path = hydrobem::fuzz::write_input("input" HYDROBEM_FUZZ_EXTENSION, data, size);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::meshes::read_mesh(path); });
  return 0;
}
