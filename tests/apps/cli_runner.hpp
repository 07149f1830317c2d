#pragma once
// Runs the hydrobem program in a test and captures what it prints, gives each test its own
// scratch folder, and reads back the files a run wrote.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hydrobem::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh, empty folder named after the running test, under the system's temporary folder.
inline std::filesystem::path scratch_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto folder = std::filesystem::temp_directory_path() / "hydrobem_apps_tests" /
                      (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// Runs `hydrobem ARGS` (arguments already quoted for the shell) with stdout and stderr captured.
inline CommandResult run_hydrobem(const std::string& args, const std::filesystem::path& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = std::string("\"") + HYDROBEM_BINARY + "\" " + args + " >\"" +
                              out.string() + "\" 2>\"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

// The regular files under `folder` (none when it does not exist).
inline std::vector<std::filesystem::path> files_under(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::exists(folder)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  return files;
}

// The bytes of every file under `folder`, by path.
inline std::map<std::filesystem::path, std::string> snapshot(const std::filesystem::path& folder) {
  std::map<std::filesystem::path, std::string> bytes;
  for (const auto& f : files_under(folder)) {
    std::ifstream in(f, std::ios::binary);
    bytes[f] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return bytes;
}

inline std::filesystem::path test_data(const std::string& relative) {
  return std::filesystem::path(HYDROBEM_TEST_DATA) / relative;
}

}  // namespace hydrobem::test
