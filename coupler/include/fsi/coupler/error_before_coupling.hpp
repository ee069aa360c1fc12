#pragma once
// An error in one program of a coupled run before the two programs have met in the time-step
// agreement (a config, mesh, model or restart error). The partner cannot hear of it through the
// protocol yet: with the mpmd and split transports it waits for this program in a collective call
// of the shared MPI_COMM_WORLD (the connection or the agreement, time_step_agreement.hpp), which
// no message interrupts, and MPI_Finalize would wait for it in turn. So a program that catches
// this error reports it and leaves without MPI_Finalize (program_exit.hpp): mpirun then ends the
// partner's processes within a second or two. Nothing is lost: neither program has stepped yet.
// From the agreement on, errors reach the partner as the protocol's ABORT message instead
// (Participant::abort_partner) and both programs finalize.
#include "fsi/common/error.hpp"

namespace fsi::coupler {

class ErrorBeforeCoupling : public common::Error {
 public:
  using common::Error::Error;
};

}  // namespace fsi::coupler
