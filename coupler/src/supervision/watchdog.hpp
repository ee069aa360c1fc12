#pragma once
// A guard for calls that MPI cannot time out (MPI_Comm_accept, MPI_Comm_connect): when the call
// has not returned by the deadline, print the message and end the process with exit code 1, which
// makes mpirun stop the job. Cancelled by destruction when the call returns in time.
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace fsi::coupler::detail {

class Watchdog {
 public:
  Watchdog(double seconds, std::string message);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  Watchdog(Watchdog&&) = delete;
  Watchdog& operator=(Watchdog&&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cancelled_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace fsi::coupler::detail
