#pragma once
// One program of a coupled run and its connection to the other program.
//
//   MPI_Init(...);
//   fsi::coupler::Participant me(MPI_COMM_WORLD, fsi::coupler::Side::fluid, transport);
//   MPI_Comm comm = me.comm();          // this program's own communicator: use it for everything
//   ... build the mesh on comm, then FluidCoupling (fluid_coupling.hpp) or SolidCoupling ...
//   on error, in main():  me.abort_partner(error.what());  then exit non-zero
//
// Construction connects the two programs (transport.kind):
//  * mpmd: both programs run in one MPI_COMM_WORLD; MPI_APPNUM tells them apart, MPI_Comm_split
//    gives each its communicator and MPI_Intercomm_create joins them. A world with a single program
//    (the partner was not launched) is an error saying how to launch, on every rank.
//  * mpi_port: the fluid opens a port (MPI_Open_port), publishes its name in transport.address_file
//    and accepts (MPI_Comm_accept); the solid waits for a fresh file and connects
//    (MPI_Comm_connect). Separate mpirun jobs need Open MPI's ompi-server
//    (docs/coupling-protocol.md, "MPI ports").
//  * socket: TCP on transport.host, one connection per (fluid rank, solid rank) pair.
// A partner that does not arrive within transport.connect_timeout is an error, never a hang.
#include <mpi.h>

#include <memory>
#include <string>

#include "fsi/coupler/settings.hpp"

namespace fsi::coupler {

namespace detail {
class Link;
}

/// @brief This program's side of a coupled run: its own communicator and the link to the partner.
class Participant {
 public:
  /// @brief Find the partner and connect to it (see the file comment for each transport).
  ///
  /// Throws fsi::common::Error on every rank of this program when the partner cannot be reached
  /// within transport.connect_timeout, when an MPMD world does not hold exactly two programs, or
  /// when a port/address file is missing, malformed or stale (left by a run that has ended).
  /// The blocking MPI_Comm_accept / MPI_Comm_connect calls cannot be interrupted by MPI; a watchdog
  /// ends the process with a message if they have not returned after connect_timeout.
  /// @note Collective over world (for mpmd: over both programs).
  Participant(MPI_Comm world, Side side, const TransportSettings& transport);
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  /// Frees the communicators. Does not wait for the partner: call finalize() on the coupling first.
  ~Participant();

  /// @brief This program's own communicator (for mpmd a part of MPI_COMM_WORLD, otherwise a
  /// duplicate of world). Use it instead of MPI_COMM_WORLD for everything in this program.
  MPI_Comm comm() const { return comm_; }
  Side side() const { return side_; }
  /// @brief Number of ranks of the partner program.
  int partner_size() const;
  const TransportSettings& transport() const { return transport_; }

  /// @brief Best effort: tell every rank of the partner that this program stops, and why.
  ///
  /// Sends the protocol's ABORT message (docs/coupling-protocol.md) to every partner rank and waits
  /// at most about one second for the sends to leave. Never throws; safe to call from main()'s
  /// catch block on any subset of ranks, also when the link is already broken. Sends once per
  /// rank: a later call (an error passing through a second handler on its way out) does nothing,
  /// so the partner never finds a stale ABORT behind the one it reported.
  void abort_partner(const std::string& message) noexcept;

  /// @brief The message link to the partner (used by FluidCoupling / SolidCoupling).
  detail::Link& link();

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  Side side_;
  TransportSettings transport_;
  std::unique_ptr<detail::Link> link_;
  bool told_partner_ = false;  ///< abort_partner has sent its ABORT
};

}  // namespace fsi::coupler
