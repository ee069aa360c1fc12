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

namespace {

/// The message of the lowest failing rank, prefixed with its rank, on every rank; "" when every
/// rank passed. One reduction in the common case.
std::string first_failure(MPI_Comm comm, bool local_ok, const std::string& local_message) {
  const int rank = comm_rank(comm);
  const int size = comm_size(comm);
  int candidate = local_ok ? size : rank;
  int first_failing = size;
  MPI_Allreduce(&candidate, &first_failing, 1, MPI_INT, MPI_MIN, comm);
  if (first_failing == size) {
    return "";
  }
  int length = rank == first_failing ? static_cast<int>(local_message.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first_failing, comm);
  std::string message = rank == first_failing ? local_message : std::string(length, '\0');
  MPI_Bcast(message.data(), length, MPI_CHAR, first_failing, comm);
  if (size > 1) {
    message = "rank " + std::to_string(first_failing) + ": " + message;
  }
  return message.empty() ? std::string("(a check failed without a message)") : message;
}

}  // namespace

void collective_check(MPI_Comm comm, bool local_ok, const std::string& local_message) {
  if (std::string message = first_failure(comm, local_ok, local_message); !message.empty())
    throw Error(message);
}

void collective_output_check(MPI_Comm comm, bool local_ok, const std::string& local_message) {
  if (std::string message = first_failure(comm, local_ok, local_message); !message.empty())
    throw OutputFailed(message, true);
}

}  // namespace fsi::common
