#pragma once
// What every libFuzzer harness of tests/fuzz/ shares: a private scratch folder for the fuzzed
// file (the readers take paths), fixtures copied into it, and the rule a harness enforces.
//
// The rule (docs/trust.md): a reader given any bytes either returns or throws
// hydrobem::InputError naming the file it was given, or hydrobem::NumericalError. Anything else
// is a finding and aborts, so libFuzzer saves the input: another exception type (std::out_of_range,
// toml++'s parse_error, hydrobem::Error from an internal check), an InputError that names no
// file, and of course a crash, a hang, a leak or undefined behaviour (the sanitizers).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>

namespace hydrobem::fuzz {

// <TMPDIR>/hydrobem-fuzz-<pid>/, created on first use, removed at a normal exit (libFuzzer's
// own end skips that: scripts/fuzz.sh gives each run its own TMPDIR and removes it).
const std::filesystem::path& scratch_folder();

// Writes the bytes to scratch_folder() / name (creating folders) and returns the path.
std::filesystem::path write_input(std::string_view name, const uint8_t* data, std::size_t size);

// Copies `from` (a file of the test data) to scratch_folder() / name.
void copy_fixture(const std::filesystem::path& from, std::string_view name);

// Runs `read` under the rule above.
void expect_refusal_or_result(const std::function<void()>& read);

// The test data folder (tests/data) and the fuzz fixtures (tests/fuzz/fixtures).
std::filesystem::path test_data();
std::filesystem::path fuzz_fixtures();

}  // namespace hydrobem::fuzz
