#pragma once
// The two ways the partner program's end reaches this one as an error.
//
// PartnerGone: the partner's processes have vanished (crashed or killed) while this one waited for
// it (the process watch, coupler/src/process_watch.hpp). Thrown on every rank of this program
// alike. A program that catches it should report and leave without MPI_Finalize: in an MPMD job
// the finalize would wait for the dead processes until mpirun ends the job, which can take a
// minute (odls_base_sigkill_timeout). Its outputs are already closed by then: the error unwound
// through the loops that own them.
//
// PartnerStopped: the partner sent ABORT with its reason; both programs then finalize normally.
#include "fsi/common/error.hpp"

namespace fsi::coupler {

/// @brief The partner's processes are gone (above).
class PartnerGone : public common::Error {
 public:
  using common::Error::Error;
};

/// @brief The error thrown when the partner sent ABORT (its reason in what()): the partner
/// already knows, so it is not told again (partner_notice.hpp).
class PartnerStopped : public common::Error {
 public:
  using common::Error::Error;
};

}  // namespace fsi::coupler
