#pragma once
// The PROCESSES message (docs/coupling-protocol.md): right after connecting on the MPI transports,
// the two programs swap the host and pid of every rank, which the MPI links then watch
// (supervision/process_watch.hpp) so that a partner that died is noticed before the timeout.
#include <mpi.h>

#include <vector>

#include "supervision/process_watch.hpp"
#include "transport/link.hpp"

namespace fsi::coupler::detail {

/// @brief Exchange the processes of both programs over link (rank 0s swap the lists, then each
/// broadcasts the partner's). Returns the partner's processes, index = partner rank.
/// @note Collective over comm.
std::vector<ProcessId> exchange_processes(MPI_Comm comm, Link& link, double timeout);

}  // namespace fsi::coupler::detail
