#pragma once
// Internal to the checkpoint area: decisions taken on rank 0 (which file, which directory) and
// sent to every rank, so that all ranks act on the same answer.
#include <mpi.h>

#include <string>

namespace fsi::common {

/// @brief Rank 0's `text` on every rank. @note Collective over comm.
std::string broadcast_from_root(MPI_Comm comm, std::string text);

}  // namespace fsi::common
