#pragma once
// Small MPI helpers shared by the parallel and I/O areas: rank/size queries, the MPI datatype of a
// C++ scalar, and collective checks (STYLE.md, "MPI discipline": reduce the outcome of a check
// before throwing, so that one rank never throws while the others wait in a collective).
#include <mpi.h>

#include <cstdint>
#include <string>

namespace fsi::common {

/// @brief Rank of the calling process in comm.
int comm_rank(MPI_Comm comm);
/// @brief Number of processes in comm.
int comm_size(MPI_Comm comm);

/// @brief MPI datatype of a C++ scalar type (double, float, std::int32_t, std::int64_t, char).
template <class T>
MPI_Datatype mpi_datatype();
template <>
inline MPI_Datatype mpi_datatype<double>() {
  return MPI_DOUBLE;
}
template <>
inline MPI_Datatype mpi_datatype<float>() {
  return MPI_FLOAT;
}
template <>
inline MPI_Datatype mpi_datatype<std::int32_t>() {
  return MPI_INT32_T;
}
template <>
inline MPI_Datatype mpi_datatype<std::int64_t>() {
  return MPI_INT64_T;
}
template <>
inline MPI_Datatype mpi_datatype<char>() {
  return MPI_CHAR;
}

/// @brief Throw the same fsi::common::Error on every rank when the check failed on any rank.
///
/// Each rank passes the outcome of its own check and, when it failed, the message it would have
/// thrown. The message of the lowest failing rank is broadcast, prefixed with "rank R: " on
/// multi-rank communicators, and thrown on all ranks; when every rank passed, nothing happens.
/// @note Collective over comm.
void collective_check(MPI_Comm comm, bool local_ok, const std::string& local_message);

/// collective_check for a failed write of the run's output: throws OutputFailed (on every rank).
void collective_output_check(MPI_Comm comm, bool local_ok, const std::string& local_message);

/// @brief True on every rank when local_value is true on every rank (logical AND over comm).
/// @note Collective over comm.
bool all_ranks_true(MPI_Comm comm, bool local_value);

}  // namespace fsi::common
