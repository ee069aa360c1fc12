// The stop agreement's guard against a vanished partner (stop_watchdog.hpp).
#include "fsi/coupler/stop_watchdog.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fsi::coupler {

StopWatchdog::StopWatchdog(std::string program, int (*pending_signal)() noexcept,
                           double min_grace_seconds)
    : program_(std::move(program)),
      pending_signal_(pending_signal),
      min_grace_(min_grace_seconds),
      last_step_(Clock::now().time_since_epoch().count()),
      longest_step_(0) {
  thread_ = std::thread([this] { watch(); });
}

StopWatchdog::~StopWatchdog() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  cancelled_.notify_all();
  thread_.join();
}

void StopWatchdog::step_done() {
  const Clock::rep now = Clock::now().time_since_epoch().count();
  const Clock::rep interval = now - last_step_.exchange(now);
  if (interval > longest_step_.load())
    longest_step_.store(interval);
}

void StopWatchdog::disarm() {
  disarmed_.store(true);
}

void StopWatchdog::watch() {
  std::unique_lock lock(mutex_);
  int signal = 0;
  Clock::time_point since{};
  while (!cancelled_.wait_for(lock, std::chrono::milliseconds(100), [this] { return done_; })) {
    if (disarmed_.load())
      return;
    if (signal == 0) {
      signal = pending_signal_();
      since = Clock::now();
      continue;
    }
    const double longest =
        std::chrono::duration<double>(Clock::duration(longest_step_.load())).count();
    const double grace = std::max(min_grace_, 4.0 * longest);
    if (std::chrono::duration<double>(Clock::now() - since).count() < grace)
      continue;
    // The main thread waits inside the coupling for a partner that does not answer: no exception
    // can reach main(), so report and leave (mpirun then ends the job).
    std::fprintf(stderr,
                 "%s: error: stopped by %s, but the step did not complete within %.3g s: the "
                 "partner program does not answer (it has ended, was killed, or hangs); no new "
                 "checkpoint was written, the last complete one stays valid\n",
                 program_.c_str(),
                 signal == 2    ? "SIGINT"
                 : signal == 15 ? "SIGTERM"
                                : "a signal",
                 grace);
    std::fflush(stderr);
    std::_Exit(128 + signal);
  }
}

}  // namespace fsi::coupler
