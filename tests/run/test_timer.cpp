// Phase timers with a scripted clock (never the wall clock): nesting, order, reduction, table.
#include <gtest/gtest.h>
#include <mpi.h>

#include <stdexcept>

#include "fsi/common/error.hpp"
#include "fsi/common/timer.hpp"

namespace {

using fsi::common::ScopedTimer;
using fsi::common::TimerRow;
using fsi::common::Timers;

struct ScriptedClock {
  double now = 0.0;
  Timers::Clock function() {
    return [this] { return now; };
  }
};

int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int size_of(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

TEST(Timers, NestedPhasesAreCountedAndListedUnderTheirParent) {
  ScriptedClock clock;
  Timers timers(clock.function());
  for (int step = 0; step < 2; ++step) {
    ScopedTimer outer(timers, "step");
    clock.now += 1.0;
    {
      ScopedTimer inner(timers, "pressure");
      clock.now += 2.0;
    }
    {
      ScopedTimer inner(timers, "velocity");
      clock.now += 0.5;
    }
  }
  timers.start("output");  // a top-level phase started after the children of "step"
  clock.now += 0.5;
  timers.stop();
  {
    ScopedTimer late(timers, "step");
    ScopedTimer child(timers, "assembly");  // first seen after "output": still listed under "step"
    clock.now += 1.0;
  }
  const std::vector<TimerRow> rows = timers.local_rows();
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].path, "step");
  EXPECT_EQ(rows[1].path, "step/pressure");
  EXPECT_EQ(rows[2].path, "step/velocity");
  EXPECT_EQ(rows[3].path, "step/assembly");
  EXPECT_EQ(rows[4].path, "output");
  EXPECT_EQ(rows[0].depth, 0);
  EXPECT_EQ(rows[1].depth, 1);
  EXPECT_EQ(rows[0].calls, 3);
  EXPECT_EQ(rows[1].calls, 2);
  // Sums of small binary fractions: exact in floating point.
  EXPECT_EQ(rows[0].total_s, 8.0);
  EXPECT_EQ(rows[1].total_s, 4.0);
  EXPECT_EQ(rows[1].mean_s, 2.0);
  EXPECT_EQ(rows[4].total_s, 0.5);
  EXPECT_EQ(timers.wall_s(), 8.5);
  EXPECT_DOUBLE_EQ(rows[0].percent_of_wall, 100.0 * 8.0 / 8.5);
}

TEST(Timers, ScopedTimerStopsWhenAnExceptionLeavesTheScope) {
  ScriptedClock clock;
  Timers timers(clock.function());
  try {
    ScopedTimer t(timers, "failing");
    clock.now += 1.0;
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  timers.start("next");  // top level again: not nested under "failing"
  timers.stop();
  const std::vector<TimerRow> rows = timers.local_rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].calls, 1);
  EXPECT_EQ(rows[0].total_s, 1.0);
  EXPECT_EQ(rows[1].path, "next");
}

TEST(Timers, MisuseIsAnInternalError) {
  Timers timers;
  EXPECT_THROW(timers.stop(), fsi::common::InternalError);
  EXPECT_THROW(timers.start("a/b"), fsi::common::InternalError);
  EXPECT_THROW(timers.start(""), fsi::common::InternalError);
}

TEST(Timers, RowsAreReducedOverRanks) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  const int size = size_of(comm);
  ScriptedClock clock;
  Timers timers(clock.function());
  {
    ScopedTimer solve(timers, "solve");
    clock.now += 1.0 + rank;  // rank r spends 1 + r seconds
  }
  if (rank == size - 1) {
    ScopedTimer only_here(timers, "output");  // a phase only the last rank has
    clock.now += 0.25;
  }
  const std::vector<TimerRow> rows = timers.rows(comm);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].path, "solve");
  EXPECT_EQ(rows[0].calls, 1);
  EXPECT_EQ(rows[0].total_s, static_cast<double>(size));
  const double mean_over_ranks = (size + 1) / 2.0;  // mean of 1..size
  EXPECT_DOUBLE_EQ(rows[0].imbalance, size / mean_over_ranks);
  EXPECT_EQ(rows[1].path, "output");
  EXPECT_EQ(rows[1].total_s, 0.25);
  EXPECT_DOUBLE_EQ(rows[1].imbalance, static_cast<double>(size));
  const std::string table = timers.table(comm);
  EXPECT_NE(table.find("solve"), std::string::npos);
  EXPECT_NE(table.find("output"), std::string::npos);
}

TEST(Timers, TableFormat) {
  std::vector<TimerRow> rows(2);
  rows[0] = {"step", 0, 10, 5.0, 0.5, 50.0, 1.0};
  rows[1] = {"step/pressure solve", 1, 10, 2.5, 0.25, 25.0, 1.25};
  EXPECT_EQ(fsi::common::format_timer_table(rows, 10.0),
            "phase                 calls      total s       mean s  % wall  max/avg\n"
            "step                     10       5.0000          0.5    50.0     1.00\n"
            "  pressure solve         10       2.5000         0.25    25.0     1.25\n"
            "wall time 10.0000 s (calls and totals: maximum over ranks)\n");
}

}  // namespace
