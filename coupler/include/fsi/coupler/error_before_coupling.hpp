#pragma once
// An error in one program of a coupled run before the two programs have met in the time-step
// agreement (a config, mesh, model or restart error). The partner cannot hear of it through the
// protocol yet: with the mpmd and split transports it waits for this program in a collective call
// of the shared MPI_COMM_WORLD (the connection or the agreement, time_step_agreement.hpp), which
// no message interrupts, and MPI_Finalize would wait for it in turn. So a program that catches
// this error reports it and leaves without MPI_Finalize (program_exit.hpp): mpirun then ends the
// partner's processes, SIGTERM first and SIGKILL odls_base_sigkill_timeout seconds later (the
// partner installs its stop handler only after the agreement, so SIGTERM ends it at once).
// Nothing is lost: neither program has stepped yet. From the agreement on, errors reach the
// partner as the protocol's ABORT message instead (Participant::abort_partner) and both programs
// finalize; so do all errors with the mpi_port and socket transports, whose partner is another
// job and waits on the link, where ABORT is heard.
//
//   return coupler::run_coupled_program([&](coupler::CouplingStage& stage) {
//     read the configs; stage.transport = ...; Participant me(...);
//     return coupler::tell_partner_on_error(me, coupler::Teller::every_rank, [&] {
//       ...; stage.partner_listens = true; agree_time_step(...); ...
//     });
//   });
#include <optional>

#include "fsi/common/error.hpp"
#include "fsi/common/run_stopped.hpp"
#include "fsi/coupler/partner_gone.hpp"
#include "fsi/coupler/settings.hpp"

namespace fsi::coupler {

class ErrorBeforeCoupling : public common::Error {
 public:
  using common::Error::Error;
};

/// @brief How far a coupled program has come, for its error path.
struct CouplingStage {
  std::optional<TransportKind> transport;  ///< known once the config is read
  bool partner_listens = false;            ///< set right before the time-step agreement
};

/// @brief Run a coupled program's body; an Error it throws before `stage.partner_listens` is set
/// leaves as ErrorBeforeCoupling (unless the transport is known to share no world).
template <class Body>
int run_coupled_program(Body&& body) {
  CouplingStage stage;
  try {
    return body(stage);
  } catch (const common::RunStopped&) {
    throw;
  } catch (const PartnerGone&) {
    throw;
  } catch (const common::Error& e) {
    // An unknown transport (the config did not read) is taken as a shared world: the partner
    // may be waiting in it.
    const bool shared_world = !stage.transport || shares_world(*stage.transport);
    if (stage.partner_listens || !shared_world)
      throw;
    throw ErrorBeforeCoupling(e.what());
  }
}

}  // namespace fsi::coupler
