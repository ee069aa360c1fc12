// exit_without_finalize: status 1 at once, the error on stderr from the program's first rank, and
// from any other rank after a pause (program_exit.hpp). Run without MPI_Init, as a program that
// fails before it: the other-rank message then carries no rank.
#include <gtest/gtest.h>

#include "fsi/common/program_exit.hpp"

namespace {

TEST(ExitWithoutFinalize, FirstRankReportsAndExitsWithStatusOne) {
  EXPECT_EXIT(fsi::common::exit_without_finalize("fluid", "unknown key 'bogus'", true),
              ::testing::ExitedWithCode(1), "^fluid: error: unknown key 'bogus'\n$");
}

TEST(ExitWithoutFinalize, AnotherRankStillReportsItsOwnError) {
  // The error of a rank other than the first must not be lost (the first may be waiting in a
  // collective call and never report it).
  EXPECT_EXIT(fsi::common::exit_without_finalize("solid", "cannot open the mesh file", false),
              ::testing::ExitedWithCode(1), "^solid: error: cannot open the mesh file\n$");
}

}  // namespace
