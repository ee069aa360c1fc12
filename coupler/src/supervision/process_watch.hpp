#pragma once
// Noticing that the partner's processes have gone. MPI does not tell a rank that its partner died
// - a receive would simply wait for the timeout, and in an MPMD job mpirun ends the survivor only
// after odls_base_sigkill_timeout - so after connecting (mpmd, split, mpi_port) the programs
// exchange the host name and pid of every rank (PROCESSES message), and a waiting rank checks
// every 0.5 s whether those on its own host still exist. (TCP reports a closed connection.)
#include <mpi.h>

#include <string>
#include <vector>

namespace fsi::coupler::detail {

class Link;

struct ProcessId {
  std::string host;
  long pid = 0;
};

/// @brief This process's host name and pid.
ProcessId this_process();

/// @brief True when the process runs on this host and no longer exists (unknown otherwise: false).
bool process_gone(const ProcessId& process);

/// @brief Exchange the processes of both programs over link (rank 0s swap the lists, then each
/// broadcasts the partner's). Returns the partner's processes, index = partner rank.
/// @note Collective over comm.
std::vector<ProcessId> exchange_processes(MPI_Comm comm, Link& link, double timeout);

}  // namespace fsi::coupler::detail
