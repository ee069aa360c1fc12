#pragma once
// Noticing that the partner's processes have gone. MPI does not tell a rank that its partner died
// - a receive would simply wait for the timeout, and in an MPMD job mpirun ends the survivor only
// after odls_base_sigkill_timeout - so after connecting (mpmd, split, mpi_port) the programs
// exchange the host name and pid of every rank (PROCESSES message, transport/process_exchange.hpp),
// and a waiting rank checks every 0.5 s whether those on its own host still exist. (TCP reports a
// closed connection.)
#include <string>

namespace fsi::coupler::detail {

struct ProcessId {
  std::string host;
  long pid = 0;
};

/// @brief This process's host name and pid.
ProcessId this_process();

/// @brief True when the process runs on this host and no longer exists (unknown otherwise: false).
bool process_gone(const ProcessId& process);

}  // namespace fsi::coupler::detail
