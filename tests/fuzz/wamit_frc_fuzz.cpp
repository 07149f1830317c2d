// libFuzzer harness: WAMIT .frc force control file (rao/wamit_inputs.hpp), in both layouts (the
// first byte picks IALTFRC: odd = radii of gyration, even = mass matrices).
#include "rao/wamit_inputs.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto layout = data[0] % 2 ? hydrobem::rao::FrcLayout::GyrationRadii : hydrobem::rao::FrcLayout::MassMatrices;
  const auto path = hydrobem::fuzz::write_input("case.frc", data + 1, size - 1);
  hydrobem::fuzz::expect_refusal_or_result([&] { hydrobem::rao::read_force_control(path, layout); });
  return 0;
}
