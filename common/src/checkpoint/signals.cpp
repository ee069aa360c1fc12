// SIGINT/SIGTERM: the handler records the signal; stop_requested() agrees on it over the ranks.
#include "fsi/common/signals.hpp"

#include <csignal>

namespace fsi::common {
namespace {

// volatile std::sig_atomic_t is the one object type a handler may portably write.
volatile std::sig_atomic_t g_pending_signal = 0;

extern "C" void record_stop_signal(int signal) {
  if (g_pending_signal != 0) {
    // Second request: the user insists. Restore the default action and deliver it again
    // (signal() and raise() are async-signal-safe).
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_pending_signal = signal;
}

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = record_stop_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a read() or MPI progress call interrupted by the signal resumes instead of failing
  // with EINTR; the flag is looked at after the step anyway.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int pending_stop_signal() noexcept {
  return g_pending_signal;
}

void clear_stop_signal() noexcept {
  g_pending_signal = 0;
}

std::string StopRequest::name() const {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

StopRequest stop_requested(MPI_Comm comm) {
  int local = g_pending_signal;
  int agreed = 0;
  MPI_Allreduce(&local, &agreed, 1, MPI_INT, MPI_MAX, comm);
  return StopRequest{agreed};
}

}  // namespace fsi::common
