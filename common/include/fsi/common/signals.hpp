#pragma once
// Stopping a run cleanly on SIGINT (Ctrl-C) or SIGTERM (a batch system's time limit, `kill`).
//
// The handler only records the signal in an async-signal-safe flag; the program looks at it once
// per step, through a collective, so that every rank stops after the same step:
//
//   install_stop_signal_handlers();            // once, after MPI_Init
//   for (...) {
//     step();
//     if (const StopRequest stop = stop_requested(comm)) {
//       write_checkpoint();
//       FSI_FAIL("stopped by " << stop.name() << " after step " << n);   // exit non-zero
//     }
//   }
//
// A second SIGINT/SIGTERM while the first is still pending restores the default action and
// re-raises it, so an impatient Ctrl-C Ctrl-C still kills a program that is stuck.
#include <mpi.h>

#include <string>

namespace fsi::common {

/// @brief Install the SIGINT and SIGTERM handlers (idempotent; not collective).
void install_stop_signal_handlers();

/// @brief The signal this process has received and not yet cleared, or 0 (not collective,
/// async-signal-safe to call).
int pending_stop_signal() noexcept;

/// @brief Forget a received signal (for a test that raises one; not collective).
void clear_stop_signal() noexcept;

/// @brief The agreed outcome of a stop check: the signal number (0: keep running).
struct StopRequest {
  int signal = 0;
  explicit operator bool() const { return signal != 0; }
  /// @brief "SIGTERM", "SIGINT", or "signal N".
  std::string name() const;
};

/// @brief Whether any rank of comm has received SIGINT/SIGTERM; the same answer on every rank (the
/// largest signal number when ranks saw different ones). One MPI_Allreduce: call once per step.
/// @note Collective over comm.
StopRequest stop_requested(MPI_Comm comm);

}  // namespace fsi::common
