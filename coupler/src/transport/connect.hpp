#pragma once
// The three ways two programs find each other (participant.hpp describes them); each returns this
// program's own communicator and the link to the partner. Collective over world.
#include <mpi.h>

#include <memory>

#include "fsi/coupler/settings.hpp"
#include "transport/link.hpp"

namespace fsi::coupler::detail {

struct Connection {
  MPI_Comm comm = MPI_COMM_NULL;
  std::unique_ptr<Link> link;
};

/// mpmd (by_appnum = true: programs told apart by MPI_APPNUM) or split (by side).
Connection connect_intercomm(MPI_Comm world, Side side, const TransportSettings& transport,
                             bool by_appnum);
Connection connect_mpi_port(MPI_Comm world, Side side, const TransportSettings& transport);
Connection connect_socket(MPI_Comm world, Side side, const TransportSettings& transport);

}  // namespace fsi::coupler::detail
