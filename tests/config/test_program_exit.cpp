// exit_without_finalize: status 1 at once, the error on stderr from the program's first rank, and
// from another rank as its scope says (program_exit.hpp). Run without MPI_Init, as a program that
// fails before it: the other-rank message then carries no rank.
#include <gtest/gtest.h>

#include "fsi/common/program_exit.hpp"

namespace {

using fsi::common::ErrorScope;
using fsi::common::exit_without_finalize;

TEST(ExitWithoutFinalize, FirstRankReportsAndExitsWithStatusOne) {
  EXPECT_EXIT(exit_without_finalize("fluid", "unknown key 'bogus'", true, ErrorScope::maybe_local),
              ::testing::ExitedWithCode(1), "^fluid: error: unknown key 'bogus'\n$");
  EXPECT_EXIT(exit_without_finalize("fluid", "the solid is gone", true, ErrorScope::collective),
              ::testing::ExitedWithCode(1), "^fluid: error: the solid is gone\n$");
}

TEST(ExitWithoutFinalize, AnotherRankStillReportsAnErrorThatMayBeItsOwn) {
  // The error of a rank other than the first must not be lost (the first may be waiting in a
  // collective call and never report it).
  EXPECT_EXIT(
      exit_without_finalize("solid", "cannot open the mesh file", false, ErrorScope::maybe_local),
      ::testing::ExitedWithCode(1), "^solid: error: cannot open the mesh file\n$");
}

TEST(ExitWithoutFinalize, AnotherRankLeavesSilentlyOnACollectiveError) {
  EXPECT_EXIT(exit_without_finalize("solid", "the fluid is gone", false, ErrorScope::collective),
              ::testing::ExitedWithCode(1), "^$");
}

}  // namespace
