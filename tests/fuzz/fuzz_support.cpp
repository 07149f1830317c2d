#include "tests/fuzz/fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.hpp"

namespace hydrobem::fuzz {

const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() /
                ("hydrobem-fuzz-" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(path);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_folder(), ignored);
    });
    return path;
  }();
  return folder;
}

std::filesystem::path write_input(std::string_view name, const uint8_t* data, std::size_t size) {
  const auto path = scratch_folder() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

void copy_fixture(const std::filesystem::path& from, std::string_view name) {
  const auto to = scratch_folder() / name;
  std::filesystem::create_directories(to.parent_path());
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

void expect_refusal_or_result(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    if (e.file().empty()) {
      std::fprintf(stderr, "finding: InputError naming no file: %s\n", e.what());
      std::abort();
    }
  } catch (const NumericalError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: exception other than InputError/NumericalError: %s\n", e.what());
    std::abort();
  }
}

std::filesystem::path test_data() { return HYDROBEM_TEST_DATA; }
std::filesystem::path fuzz_fixtures() { return HYDROBEM_FUZZ_FIXTURES; }

}  // namespace hydrobem::fuzz
