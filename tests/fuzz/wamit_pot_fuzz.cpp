// libFuzzer harness: WAMIT .pot potential control file (rao/wamit_inputs.hpp), in both layouts
// (the first byte picks IALTPOT: odd = old one-body, even = standard), and its PER list converted
// to rad/s as a run does (IPERIN 1..4 from the second byte).
#include "rao/wamit_inputs.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const auto layout = data[0] % 2 ? hydrobem::rao::PotLayout::OldOneBody : hydrobem::rao::PotLayout::Standard;
  const int iperin = 1 + data[1] % 4;
  const auto path = hydrobem::fuzz::write_input("case.pot", data + 2, size - 2);
  hydrobem::fuzz::expect_refusal_or_result([&] {
    const auto pot = hydrobem::rao::read_potential_control(path, layout);
    hydrobem::rao::omega_from_pot_values(pot, iperin, 9.80665);
  });
  return 0;
}
