// main() for MPI GoogleTest binaries.
//
// Every rank runs every test. Rank 0 prints the usual GoogleTest report; the other ranks are silent
// unless they fail. Two rules keep a failing rank from hanging the others:
//  * a fatal failure (ASSERT_*) on any rank prints its message with the rank and aborts the whole
//  job
//    with MPI_Abort: the ranks still waiting in a collective are killed, the test fails;
//  * non-fatal failures (EXPECT_*) are counted per test and reduced at the end of each test, so
//  rank 0
//    reports "FAILED on N rank(s)"; the exit code is the maximum over ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

namespace {

class MpiFailureListener : public testing::EmptyTestEventListener {
 public:
  explicit MpiFailureListener(int rank) : rank_(rank) {}

  void OnTestPartResult(const testing::TestPartResult& result) override {
    if (!result.failed()) {
      return;
    }
    ++failures_in_test_;
    if (rank_ != 0) {
      std::fprintf(stderr, "[rank %d] %s:%d: failure\n%s\n", rank_,
                   result.file_name() ? result.file_name() : "?", result.line_number(),
                   result.message());
      std::fflush(stderr);
    }
    if (result.fatally_failed()) {
      std::fprintf(stderr, "[rank %d] fatal test failure: aborting all ranks\n", rank_);
      std::fflush(stderr);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }

  void OnTestEnd(const testing::TestInfo& info) override {
    int local = failures_in_test_ > 0 ? 1 : 0;
    int ranks_failed = 0;
    MPI_Allreduce(&local, &ranks_failed, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (ranks_failed > 0 && rank_ == 0) {
      // The exit code (MPI_MAX over ranks, below) fails the test; say where it failed.
      std::fprintf(stderr, "[FAILED on %d rank(s)] %s.%s\n", ranks_failed, info.test_suite_name(),
                   info.name());
      std::fflush(stderr);
    }
    failures_in_test_ = 0;
  }

 private:
  int rank_;
  int failures_in_test_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  auto& listeners = testing::UnitTest::GetInstance()->listeners();
  if (rank != 0) {
    delete listeners.Release(listeners.default_result_printer());
  }
  listeners.Append(new MpiFailureListener(rank));

  const int local_result = RUN_ALL_TESTS();
  int global_result = 0;
  MPI_Allreduce(&local_result, &global_result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return global_result;
}
