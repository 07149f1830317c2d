// libFuzzer harness: a sweep's checkpoint (run/sweep_checkpoint.hpp, read_checkpoint). The first
// byte picks what the rest is: even, the file's bytes as they are (the record framing: torn,
// corrupt and foreign files); odd, unit records (each a 2-byte length, then its bytes) framed
// with valid checksums behind a valid fingerprint, so that the units' decoding is fuzzed too
// (the checksums would stop nearly every mutation before it). The sweep: both limits and three
// frequencies in chains of 2, one heading, 6 modes, 4 panels in 2 symmetry classes, the
// potentials kept.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "core/record_file.hpp"
#include "run/sweep_checkpoint.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace hydrobem;

constexpr std::size_t kChain = 2;

const panel::SweepRequest& request() {
  static const panel::SweepRequest r = [] {
    panel::SweepRequest s;
    s.omega = {0.5, 1.0, 1.5};
    s.headings_deg = {0.0};
    return s;
  }();
  return r;
}

const run::SweepShape& shape() {
  static const run::SweepShape s{6, 1, 4, 2, true};
  return s;
}

const run::SweepFingerprint& fingerprint() {
  static const run::SweepFingerprint f = {{"program", "the fuzz harness", std::string(32, 'p')},
                                          {"frequencies", "3, 0.5 to 1.5 rad/s", std::string(32, 'f')}};
  return f;
}

// The magic and the fingerprint's record, as SweepCheckpoint writes them (once, on the disk).
const std::string& header() {
  static const std::string bytes = [] {
    const auto path = fuzz::scratch_folder() / "header.checkpoint";
    run::SweepCheckpoint(path, false).open(fingerprint(), request(), kChain, shape());
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string file;
  if (data[0] % 2 == 0) {
    file.assign(reinterpret_cast<const char*>(data + 1), size - 1);
  } else {
    file = header();
    for (std::size_t at = 1; at + 2 <= size;) {
      std::uint16_t length;
      std::memcpy(&length, data + at, 2);
      at += 2;
      const std::size_t take = std::min<std::size_t>(length, size - at);
      file += record_bytes(std::string_view(reinterpret_cast<const char*>(data + at), take));
      at += take;
    }
  }
  const auto path = fuzz::write_input("run.checkpoint", reinterpret_cast<const uint8_t*>(file.data()),
                                      file.size());
  fuzz::expect_refusal_or_result(
      [&] { run::read_checkpoint(path, fingerprint(), request(), kChain, shape()); });
  return 0;
}
