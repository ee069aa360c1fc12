#pragma once
// Global reductions over a communicator. The "owned" variants take a local array laid out as
// HaloExchange expects (owned entries first, block_size values per entry) and reduce over the owned
// entries only, so that every node counts once however many ranks hold it.
//
//   const double unorm = global_norm(mesh.comm, u, mesh.num_owned_nodes, 2);
//
// All functions are collective over comm and return the same value on every rank. Results for a
// given rank count are deterministic; they may differ in the last bits between rank counts, since
// floating-point sums are then grouped differently.
#include <mpi.h>

#include <cstdint>
#include <span>

namespace fsi::common {

/// @brief Sum of a scalar over ranks.
double global_sum(MPI_Comm comm, double value);
/// @brief Sum of an integer over ranks (e.g. a count of owned entries).
std::int64_t global_sum(MPI_Comm comm, std::int64_t value);
/// @brief Sum of 32-bit integers over ranks, in 64 bits (a sum of local counts may not fit in 32).
std::int64_t global_sum(MPI_Comm comm, std::int32_t value);
/// @brief Maximum of a scalar over ranks.
double global_max(MPI_Comm comm, double value);
std::int64_t global_max(MPI_Comm comm, std::int64_t value);
std::int32_t global_max(MPI_Comm comm, std::int32_t value);
/// @brief Minimum of a scalar over ranks.
double global_min(MPI_Comm comm, double value);
std::int64_t global_min(MPI_Comm comm, std::int64_t value);
std::int32_t global_min(MPI_Comm comm, std::int32_t value);

/// @brief Entry-wise sum over ranks of a small array, in place (e.g. a force vector, a few QoIs).
void global_sum_in_place(MPI_Comm comm, std::span<double> values);
/// @brief Entry-wise maximum over ranks, in place.
void global_max_in_place(MPI_Comm comm, std::span<double> values);
/// @brief Entry-wise minimum over ranks, in place.
void global_min_in_place(MPI_Comm comm, std::span<double> values);

/// @brief Sum over owned entries of a_i * b_i (a global dot product). a and b hold at least
/// num_owned * block_size values; entries past the owned ones (ghosts) are ignored.
double global_dot(MPI_Comm comm, std::span<const double> a, std::span<const double> b,
                  std::int32_t num_owned, int block_size);
/// @brief Euclidean norm over owned entries: sqrt(global_dot(a, a)).
double global_norm(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                   int block_size);
/// @brief Maximum absolute value over owned entries (0 when no rank owns an entry; NaN when any
/// owned value is NaN, so that a divergence check cannot miss it).
double global_max_abs(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                      int block_size);
/// @brief Sum over owned entries of all values (e.g. total nodal force, mass, flux).
double global_owned_sum(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                        int block_size);

}  // namespace fsi::common
