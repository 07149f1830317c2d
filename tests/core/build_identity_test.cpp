// The build's identity (core/build_identity.hpp): the version and the linker's GNU build ID of
// the program it is linked into, what a sweep's checkpoint is bound to.
#include "core/build_identity.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace hydrobem {
namespace {

TEST(BuildIdentity, NamesTheVersionAndTheLinkersBuildId) {
  const std::string identity = build_identity();
  const std::string prefix = "hydrobem 0.1.0, build ";
  ASSERT_EQ(identity.rfind(prefix, 0), 0u) << identity;
  const std::string id = identity.substr(prefix.size());
  // GNU ld's default --build-id is a SHA-1: 20 bytes, 40 hexadecimal digits.
  EXPECT_EQ(id.size(), 40u) << identity;
  for (char c : id) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c))) << identity;
  EXPECT_EQ(build_identity(), identity);
  // The same as binutils' readelf reads from this test program's notes.
  const std::string command =
      "readelf -n /proc/" + std::to_string(::getpid()) + "/exe 2>/dev/null";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string notes;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) notes += buffer;
  ::pclose(pipe);
  EXPECT_NE(notes.find("Build ID: " + id + "\n"), std::string::npos) << notes;
}

}  // namespace
}  // namespace hydrobem
