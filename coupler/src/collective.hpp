#pragma once
// Run a step that may throw on some ranks, then make its outcome collective: every rank throws the
// same fsi::common::Error when any rank failed (STYLE.md, "MPI discipline"), so no rank is left
// waiting in a later collective.
#include <mpi.h>

#include <string>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::coupler::detail {

template <class Step>
void collectively(MPI_Comm comm, Step&& step) {
  bool ok = true;
  std::string message;
  try {
    step();
  } catch (const common::Error& e) {
    ok = false;
    message = e.what();
  }
  common::collective_check(comm, ok, message);
}

template <class Step>
void on_root_collectively(MPI_Comm comm, Step&& step) {
  collectively(comm, [&] {
    if (common::comm_rank(comm) == 0)
      step();
  });
}

}  // namespace fsi::coupler::detail
