// deep_water_table_generator OUTPUT.cpp: fits the deep-water kernel's tables
// (green/deep_water_tables.hpp) and writes them as the source file the library compiles, every
// double in hexadecimal floating point (std::hexfloat: exact). Run by the build only
// (green/CMakeLists.txt); written to OUTPUT.cpp.tmp, then renamed, so that a failed run leaves
// no half-written source behind.
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ios>
#include <stdexcept>
#include <stdexcept>

#include "green/deep_water_tables.hpp"

int main(int argc, char** argv) {
  using namespace hydrobem::green::detail;
  if (argc != 2) {
    std::cerr << "usage: deep_water_table_generator OUTPUT.cpp\n";
    return 1;
  }
  try {
    const auto tables = fit_deep_water_tables();
    std::array<double, deep_water_table_doubles> raw;
    std::memcpy(raw.data(), static_cast<const void*>(tables.get()), sizeof(DeepWaterTables));
    const std::filesystem::path output = argv[1];
    const std::filesystem::path temporary = output.string() + ".tmp";
    {
      std::ofstream out(temporary);
      out << "// Generated at build time by green/deep_water_table_generator.cpp: the deep-water\n"
             "// kernel's tables (green/deep_water_tables.hpp), fitted. Do not edit.\n"
             "#include \"green/deep_water_tables.hpp\"\n\n"
             "namespace hydrobem::green::detail {\n\n"
             "alignas(64) const std::array<double, deep_water_table_doubles> deep_water_table_data = {\n"
          << std::hexfloat;
      for (std::size_t i = 0; i < raw.size(); ++i) out << raw[i] << (i % 4 == 3 ? ",\n" : ", ");
      out << "};\n\n}  // namespace hydrobem::green::detail\n";
      if (!out) throw std::runtime_error("cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, output);
  } catch (const std::exception& e) {
    std::cerr << "deep_water_table_generator: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
