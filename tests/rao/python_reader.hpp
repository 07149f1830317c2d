#pragma once
// Runs the Python readers of tests/rao/ (re-implementations of how other tools read our files)
// and returns what they print. Shared by the tests that compare our files as those tools see
// them: netcdf_xarray_test.cpp (xarray, BEMIO's readCAPYTAINE) and wamit_out_writer_test.cpp
// (BEMIO's readWAMIT).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace hydrobem::test_python {

// The Debian interpreter, which has the Debian numpy and xarray (a python3 first on PATH may not).
inline const char* const kPython = "/usr/bin/python3";

// True when the interpreter exists and imports every module of `imports` ("xarray, netCDF4").
inline bool available(const std::string& imports) {
  const std::string command = std::string(kPython) + " -c 'import " + imports + "' 2>/dev/null";
  return std::filesystem::exists(kPython) && std::system(command.c_str()) == 0;
}

// Standard output of `python3 script arguments`.
inline std::string run(const std::filesystem::path& script, const std::string& arguments) {
  const std::string command = std::string(kPython) + " " + script.string() + " " + arguments;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  return out;
}

}  // namespace hydrobem::test_python
