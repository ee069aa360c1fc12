#pragma once
// Run a step that may throw on some ranks, then make its outcome collective: every rank throws the
// same error when any rank failed (STYLE.md, "MPI discipline"), so no rank is left waiting in a
// later collective. The message is the lowest failing rank's; when that failure was the partner's
// ABORT, every rank throws PartnerStopped (so that nobody echoes it back); when the partner's
// processes have gone, every rank throws PartnerGone.
#include <mpi.h>

#include <string>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/partner_gone.hpp"

namespace fsi::coupler::detail {

/// @brief Throw on every rank when any rank failed (failure: 0 none, 1 error, 2 partner stopped,
/// 3 partner gone).
/// @note Collective over comm.
void agree_on_failure(MPI_Comm comm, int failure, const std::string& message);

template <class Step>
void collectively(MPI_Comm comm, Step&& step) {
  int failure = 0;
  std::string message;
  try {
    step();
  } catch (const PartnerStopped& e) {
    failure = 2;
    message = e.what();
  } catch (const PartnerGone& e) {
    failure = 3;
    message = e.what();
  } catch (const common::Error& e) {
    failure = 1;
    message = e.what();
  }
  agree_on_failure(comm, failure, message);
}

template <class Step>
void on_root_collectively(MPI_Comm comm, Step&& step) {
  collectively(comm, [&] {
    if (common::comm_rank(comm) == 0)
      step();
  });
}

}  // namespace fsi::coupler::detail
