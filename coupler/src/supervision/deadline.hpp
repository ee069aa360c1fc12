#pragma once
// Deadlines for every wait on the partner (a partner that never answers is an error, not a hang),
// and a polling back-off that leaves the CPU to other processes on oversubscribed machines.
#include <algorithm>
#include <chrono>
#include <thread>

namespace fsi::coupler::detail {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(double seconds)
      : end_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(std::max(seconds, 0.0)))),
        seconds_(seconds) {}
  bool expired() const { return Clock::now() >= end_; }
  /// Milliseconds left, rounded up, at least 0 (for poll()).
  int remaining_ms() const {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end_ - Clock::now());
    return static_cast<int>(std::clamp<long long>(left.count() + 1, 0, 1LL << 30));
  }
  double seconds() const { return seconds_; }

 private:
  Clock::time_point end_;
  double seconds_;
};

/// @brief Spin a little, then sleep with a growing interval (up to 1 ms) between polls.
class Backoff {
 public:
  void pause() {
    if (++polls_ < 64) {
      std::this_thread::yield();
      return;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
    sleep_us_ = std::min(sleep_us_ * 2, 1000);
  }

 private:
  int polls_ = 0;
  int sleep_us_ = 10;
};

}  // namespace fsi::coupler::detail
