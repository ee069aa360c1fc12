#pragma once
// Helpers for the MPI tests of tests/parallel and tests/io.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "fsi/common/mpi_utils.hpp"

namespace fsi::test {

/// Concatenation over ranks (in rank order) of each rank's vector, on every rank.
inline std::vector<std::int64_t> all_gather(MPI_Comm comm, const std::vector<std::int64_t>& mine) {
  const int size = common::comm_size(comm);
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(size), displs(size, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r) {
    displs[r] = displs[r - 1] + counts[r - 1];
  }
  std::vector<std::int64_t> all(static_cast<std::size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                 MPI_INT64_T, comm);
  return all;
}

}  // namespace fsi::test
