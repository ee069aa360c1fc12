#include "fsi/common/reductions.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

template <class T>
T all_reduce(MPI_Comm comm, T value, MPI_Op op) {
  T result{};
  MPI_Allreduce(&value, &result, 1, mpi_datatype<T>(), op, comm);
  return result;
}

void all_reduce_in_place(MPI_Comm comm, std::span<double> values, MPI_Op op) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, op, comm);
}

/// The owned prefix of a node array; the array must hold at least the owned entries.
std::span<const double> owned_prefix(std::span<const double> values, std::int32_t num_owned,
                                     int block_size) {
  const std::size_t n = static_cast<std::size_t>(num_owned) * static_cast<std::size_t>(block_size);
  FSI_ASSERT(num_owned >= 0 && block_size >= 1 && values.size() >= n,
             "array of " << values.size() << " values, expected at least " << num_owned << " x "
                         << block_size);
  return values.first(n);
}

}  // namespace

double global_sum(MPI_Comm comm, double value) {
  return all_reduce(comm, value, MPI_SUM);
}
std::int64_t global_sum(MPI_Comm comm, std::int64_t value) {
  return all_reduce(comm, value, MPI_SUM);
}
std::int64_t global_sum(MPI_Comm comm, std::int32_t value) {
  return all_reduce(comm, std::int64_t{value}, MPI_SUM);
}
std::int32_t global_max(MPI_Comm comm, std::int32_t value) {
  return all_reduce(comm, value, MPI_MAX);
}
std::int32_t global_min(MPI_Comm comm, std::int32_t value) {
  return all_reduce(comm, value, MPI_MIN);
}
double global_max(MPI_Comm comm, double value) {
  return all_reduce(comm, value, MPI_MAX);
}
std::int64_t global_max(MPI_Comm comm, std::int64_t value) {
  return all_reduce(comm, value, MPI_MAX);
}
double global_min(MPI_Comm comm, double value) {
  return all_reduce(comm, value, MPI_MIN);
}
std::int64_t global_min(MPI_Comm comm, std::int64_t value) {
  return all_reduce(comm, value, MPI_MIN);
}

void global_sum_in_place(MPI_Comm comm, std::span<double> values) {
  all_reduce_in_place(comm, values, MPI_SUM);
}
void global_max_in_place(MPI_Comm comm, std::span<double> values) {
  all_reduce_in_place(comm, values, MPI_MAX);
}
void global_min_in_place(MPI_Comm comm, std::span<double> values) {
  all_reduce_in_place(comm, values, MPI_MIN);
}

double global_dot(MPI_Comm comm, std::span<const double> a, std::span<const double> b,
                  std::int32_t num_owned, int block_size) {
  const auto a_owned = owned_prefix(a, num_owned, block_size);
  const auto b_owned = owned_prefix(b, num_owned, block_size);
  double local = 0;
  for (std::size_t i = 0; i < a_owned.size(); ++i) {
    local += a_owned[i] * b_owned[i];
  }
  return global_sum(comm, local);
}

double global_norm(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                   int block_size) {
  return std::sqrt(global_dot(comm, a, a, num_owned, block_size));
}

double global_max_abs(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                      int block_size) {
  // NaN must not vanish in the maximum (std::max and MPI_MAX both drop it), since this is what
  // divergence monitors call: a NaN anywhere makes the result NaN on every rank.
  double local[2] = {0, 0};  // max |a|, 1 if some owned value is NaN
  for (const double v : owned_prefix(a, num_owned, block_size)) {
    if (std::isnan(v)) {
      local[1] = 1;
    } else {
      local[0] = std::max(local[0], std::abs(v));
    }
  }
  global_max_in_place(comm, local);
  return local[1] > 0 ? std::numeric_limits<double>::quiet_NaN() : local[0];
}

double global_owned_sum(MPI_Comm comm, std::span<const double> a, std::int32_t num_owned,
                        int block_size) {
  double local = 0;
  for (const double v : owned_prefix(a, num_owned, block_size)) {
    local += v;
  }
  return global_sum(comm, local);
}

}  // namespace fsi::common
