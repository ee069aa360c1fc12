// A second SIGTERM while the first is pending kills the process (the default action), so that a
// program stuck before its next stop check can still be ended. Runs in a forked child, without
// MPI, since the child must die.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "fsi/common/signals.hpp"

namespace {

int child_status_after(int first, int second) {
  const pid_t child = fork();
  if (child == 0) {
    fsi::common::install_stop_signal_handlers();
    std::raise(first);
    if (fsi::common::pending_stop_signal() != first) {
      _exit(3);  // the first signal was not recorded
    }
    std::raise(second);
    _exit(0);  // survived the second signal: wrong
  }
  int status = 0;
  waitpid(child, &status, 0);
  return status;
}

TEST(SignalEscalation, SecondSigtermKills) {
  const int status = child_status_after(SIGTERM, SIGTERM);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}

TEST(SignalEscalation, SigintAfterSigtermKillsWithSigint) {
  const int status = child_status_after(SIGTERM, SIGINT);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

}  // namespace
