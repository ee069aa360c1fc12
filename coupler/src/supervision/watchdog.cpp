// Watchdog for uninterruptible MPI calls (watchdog.hpp).
#include "supervision/watchdog.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace fsi::coupler::detail {

Watchdog::Watchdog(double seconds, std::string message) {
  thread_ = std::thread([this, seconds, message = std::move(message)] {
    std::unique_lock lock(mutex_);
    const bool cancelled =
        cancelled_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return done_; });
    if (!cancelled) {
      // The main thread is stuck inside MPI: no exception can reach main(), so report and leave.
      std::fprintf(stderr, "error: %s\n", message.c_str());
      std::fflush(stderr);
      std::_Exit(1);
    }
  });
}

Watchdog::~Watchdog() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  cancelled_.notify_all();
  thread_.join();
}

}  // namespace fsi::coupler::detail
