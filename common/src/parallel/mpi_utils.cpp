#include "fsi/common/mpi_utils.hpp"

#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::common {

int comm_rank(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int comm_size(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

bool all_ranks_true(MPI_Comm comm, bool local_value) {
  int local = local_value ? 1 : 0;
  int all = 0;
  MPI_Allreduce(&local, &all, 1, MPI_INT, MPI_MIN, comm);
  return all == 1;
}

void collective_check(MPI_Comm comm, bool local_ok, const std::string& local_message) {
  const int rank = comm_rank(comm);
  const int size = comm_size(comm);
  // The lowest failing rank, or size when every rank passed: one reduction in the common case.
  int candidate = local_ok ? size : rank;
  int first_failing = size;
  MPI_Allreduce(&candidate, &first_failing, 1, MPI_INT, MPI_MIN, comm);
  if (first_failing == size) {
    return;
  }
  int length = rank == first_failing ? static_cast<int>(local_message.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first_failing, comm);
  std::string message = rank == first_failing ? local_message : std::string(length, '\0');
  MPI_Bcast(message.data(), length, MPI_CHAR, first_failing, comm);
  if (size > 1) {
    message = "rank " + std::to_string(first_failing) + ": " + message;
  }
  throw Error(message);
}

}  // namespace fsi::common
