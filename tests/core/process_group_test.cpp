// The processes of a run as libraries see them (core/process_group.hpp): errors cross processes
// with their kind and fields, and an error on any rank stops every rank, rank 0 throwing it.
#include "core/process_group.hpp"

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/cancellation.hpp"
#include "core/error.hpp"

namespace hydrobem {
namespace {

std::string encoded(auto exception) { return encode_error(std::make_exception_ptr(exception)); }

TEST(ErrorMessage, BringsBackEachKindWithItsFields) {
  try {
    throw_encoded_error(encoded(InputError("run.toml", 7, "frequencies.count", "must be >= 2")));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run.toml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.field(), "frequencies.count");
    EXPECT_EQ(e.message(), "must be >= 2");
    EXPECT_STREQ(e.what(), "run.toml:7: frequencies.count: must be >= 2");
  }
  try {
    throw_encoded_error(encoded(Cancelled(3, 9, "frequencies")));
    FAIL();
  } catch (const Cancelled& c) {
    EXPECT_EQ(c.done(), 3u);
    EXPECT_EQ(c.total(), 9u);
    EXPECT_STREQ(c.what(), "cancelled after 3 of 9 frequencies");
  }
  EXPECT_THROW(throw_encoded_error(encoded(NumericalError("singular"))), NumericalError);
  try {
    throw_encoded_error(encoded(std::out_of_range("index 12")));
    FAIL();
  } catch (const Error&) {
    FAIL() << "a foreign exception came back as a hydrobem error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 12");
  }
  EXPECT_NO_THROW(throw_encoded_error(encode_error(nullptr)));
}

TEST(ErrorMessage, TheFirstRanksErrorGoesBeforeCancellations) {
  const std::string none = encode_error(nullptr);
  EXPECT_NO_THROW(throw_first_error({none, none}));
  EXPECT_THROW(throw_first_error({none, encoded(Cancelled(1, 2, "frequencies")),
                                  encoded(NumericalError("no memory")),
                                  encoded(InputError("a", 1, "b", "c"))}),
               NumericalError);
  try {
    throw_first_error({encoded(Cancelled(1, 3, "frequencies")), none,
                       encoded(Cancelled(2, 3, "frequencies"))});
    FAIL();
  } catch (const Cancelled& c) {  // the shares' counts summed
    EXPECT_EQ(c.done(), 3u);
    EXPECT_EQ(c.total(), 6u);
  }
}

// Rank 1 of 2 as it sees the collective: its gather goes to rank 0, rank 0's verdict comes back.
class SecondRank final : public ProcessGroup {
 public:
  explicit SecondRank(std::string verdict) : verdict_(std::move(verdict)) {}
  int rank() const override { return 1; }
  int size() const override { return 2; }
  std::vector<std::string> gather(const std::string&) const override { return {}; }
  std::string broadcast(const std::string&) const override { return verdict_; }

 private:
  std::string verdict_;
};

TEST(ErrorsTogether, StopEveryRankWhenAnyFailed) {
  // One process: its own error, as thrown.
  const SingleProcess alone;
  EXPECT_NO_THROW(throw_errors_together(alone, nullptr));
  EXPECT_THROW(throw_errors_together(alone, std::make_exception_ptr(InputError("f", 2, "g", "h"))),
               InputError);
  // ... the exception itself, not a copy rebuilt from its message (which would be a runtime_error).
  EXPECT_THROW(throw_errors_together(alone, std::make_exception_ptr(std::bad_alloc())),
               std::bad_alloc);
  // Rank 1, well, while rank 0 failed: it stops too.
  const SecondRank after_failure(encoded(InputError("hull.gdf", 3, "panel", "degenerate")));
  EXPECT_THROW(throw_errors_together(after_failure, nullptr), Error);
  // Rank 1 that failed itself: its own error.
  EXPECT_THROW(throw_errors_together(after_failure,
                                     std::make_exception_ptr(NumericalError("singular"))),
               NumericalError);
  // No rank failed.
  EXPECT_NO_THROW(throw_errors_together(SecondRank(""), nullptr));
}

// The launcher's rank from its environment (Open MPI's, then MPICH's and PMIx's), 0 without one.
TEST(LauncherRank, ComesFromTheLaunchersEnvironment) {
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  ::unsetenv("PMI_RANK");
  ::unsetenv("PMIX_RANK");
  EXPECT_EQ(launcher_rank(), 0);
  ::setenv("PMI_RANK", "5", 1);
  EXPECT_EQ(launcher_rank(), 5);
  ::setenv("OMPI_COMM_WORLD_RANK", "3", 1);
  EXPECT_EQ(launcher_rank(), 3);
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  ::unsetenv("PMI_RANK");
}

}  // namespace
}  // namespace hydrobem
