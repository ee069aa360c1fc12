#pragma once
// When a call of a connected program fails on this side, tell the partner before the error goes
// on (Participant::abort_partner), so that both programs stop with the same reason instead of one
// of them waiting for a timeout. Used by the coupling library around each exchange, and by the
// drivers around their whole connected run.
//
// Nobody is told when the partner already knows or cannot hear: an agreed stop (RunStopped), the
// partner's own ABORT (PartnerStopped: an echo would only be a stale message on the link) and a
// partner whose processes are gone (PartnerGone).
#include <exception>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/run_stopped.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/partner_gone.hpp"

namespace fsi::coupler {

/// @brief Which ranks of this program tell the partner.
enum class Teller {
  /// rank 0 speaks for the program: for failures known to be collective (the same error on every
  /// rank), so the partner gets one ABORT
  first_rank,
  /// every rank that fails: for code where an error may arise on some ranks only (the partner
  /// reports the first ABORT it receives)
  every_rank,
};

/// @brief Run `body()`; any exception it throws is told to the partner by `teller` ranks (unless
/// the partner knows already, above), then rethrown.
template <class Body>
decltype(auto) tell_partner_on_error(Participant& me, Teller teller, Body&& body) {
  try {
    return body();
  } catch (const common::RunStopped&) {
    throw;  // an agreed stop: the coupling has ended cleanly, the partner stops too
  } catch (const PartnerStopped&) {
    throw;
  } catch (const PartnerGone&) {
    throw;
  } catch (const std::exception& e) {
    if (teller == Teller::every_rank || common::comm_rank(me.comm()) == 0)
      me.abort_partner(e.what());
    throw;
  }
}

}  // namespace fsi::coupler
