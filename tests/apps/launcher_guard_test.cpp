// Under an MPI launcher only `solve` shares its work among the ranks (apps/main.cpp): any other
// subcommand is refused with a non-zero exit before it does anything, rank 0 alone saying why,
// since every rank would run all of it. The launcher is stood in for by its environment (Open
// MPI's OMPI_COMM_WORLD_SIZE and _RANK, which the child process inherits): nothing joins MPI.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace hydrobem::test {
namespace {

// Open MPI's variables for rank `rank` of 2 while it lives.
class LauncherEnvironment {
 public:
  explicit LauncherEnvironment(int rank) {
    ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
    ::setenv("OMPI_COMM_WORLD_RANK", std::to_string(rank).c_str(), 1);
  }
  ~LauncherEnvironment() {
    ::unsetenv("OMPI_COMM_WORLD_SIZE");
    ::unsetenv("OMPI_COMM_WORLD_RANK");
  }
  LauncherEnvironment(const LauncherEnvironment&) = delete;
  LauncherEnvironment& operator=(const LauncherEnvironment&) = delete;
};

TEST(UnderAnMpiLauncher, OtherSubcommandsThanSolveRefuseAndRankZeroAloneSaysWhy) {
  const auto scratch = scratch_folder();
  const std::string args = "hydrostatics --preset esso-osaka";
  const CommandResult alone = run_hydrobem(args, scratch);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  ASSERT_FALSE(alone.out.empty());
  {
    const LauncherEnvironment rank0(0);
    const CommandResult refused = run_hydrobem(args, scratch);
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_TRUE(refused.out.empty()) << "it ran: " << refused.out;
    EXPECT_NE(refused.err.find("hydrobem: error: `hydrobem hydrostatics` runs in one process"),
              std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("run it without mpirun"), std::string::npos) << refused.err;
  }
  {
    const LauncherEnvironment rank1(1);
    const CommandResult refused = run_hydrobem(args, scratch);
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_TRUE(refused.out.empty()) << "it ran: " << refused.out;
    EXPECT_TRUE(refused.err.empty()) << "rank 1 spoke: " << refused.err;
  }
  {
    const LauncherEnvironment rank0(0);  // --help is no subcommand: it still answers
    EXPECT_EQ(run_hydrobem("--help", scratch).exit_code, 0);
  }
}

}  // namespace
}  // namespace hydrobem::test
