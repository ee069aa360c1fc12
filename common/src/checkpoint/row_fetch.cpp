#include "row_fetch.hpp"

#include <algorithm>
#include <string>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) {
    displs[r] = displs[r - 1] + counts[r - 1];
  }
  return displs;
}

std::vector<int> times(std::vector<int> v, int factor) {
  for (int& x : v) {
    x *= factor;
  }
  return v;
}

template <class T>
void fetch_rows_impl(MPI_Comm comm, std::int64_t num_global, int columns,
                     std::span<const T> block_rows, std::span<const std::int64_t> wanted,
                     std::span<T> out) {
  const int size = comm_size(comm);
  const int rank = comm_rank(comm);
  const auto width = static_cast<std::size_t>(columns);
  std::string problem;
  for (std::size_t i = 0; i < wanted.size() && problem.empty(); ++i) {
    if (wanted[i] < 0 || wanted[i] >= num_global) {
      problem = "checkpoint: local entry " + std::to_string(i) + " asks for global row " +
                std::to_string(wanted[i]) + ", outside [0, " + std::to_string(num_global) + ")";
    }
  }
  collective_check(comm, problem.empty(), problem);
  FSI_ASSERT(out.size() == wanted.size() * width, "fetch_rows: output size");

  std::vector<std::int64_t> starts(static_cast<std::size_t>(size) + 1);
  for (int r = 0; r <= size; ++r) {
    starts[r] = balanced_block_begin(num_global, r, size);
  }
  // Requests sorted by the rank holding the row (counting sort keeps the order within a rank).
  std::vector<int> holder(wanted.size());
  std::vector<int> send_counts(static_cast<std::size_t>(size), 0);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    holder[i] = static_cast<int>(std::upper_bound(starts.begin(), starts.end(), wanted[i]) -
                                 starts.begin()) -
                1;
    ++send_counts[holder[i]];
  }
  const std::vector<int> send_displs = displacements(send_counts);
  std::vector<int> next = send_displs;
  std::vector<std::int64_t> requests(wanted.size());
  std::vector<std::size_t> request_of(wanted.size());  // k-th request answers wanted[request_of[k]]
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const int k = next[holder[i]]++;
    requests[k] = wanted[i];
    request_of[k] = i;
  }
  std::vector<int> recv_counts(static_cast<std::size_t>(size), 0);
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  const std::vector<int> recv_displs = displacements(recv_counts);
  std::vector<std::int64_t> asked(
      static_cast<std::size_t>(recv_displs.back() + recv_counts.back()));
  MPI_Alltoallv(requests.data(), send_counts.data(), send_displs.data(), MPI_INT64_T, asked.data(),
                recv_counts.data(), recv_displs.data(), MPI_INT64_T, comm);

  std::vector<T> answers(asked.size() * width);
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const auto row = static_cast<std::size_t>(asked[k] - starts[rank]);
    FSI_ASSERT(row < block_rows.size() / width, "fetch_rows: row " << asked[k] << " not held");
    std::copy_n(block_rows.data() + row * width, width, answers.data() + k * width);
  }
  std::vector<T> received(wanted.size() * width);
  MPI_Alltoallv(answers.data(), times(recv_counts, columns).data(),
                times(recv_displs, columns).data(), mpi_datatype<T>(), received.data(),
                times(send_counts, columns).data(), times(send_displs, columns).data(),
                mpi_datatype<T>(), comm);
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    std::copy_n(received.data() + k * width, width, out.data() + request_of[k] * width);
  }
}

}  // namespace

std::int64_t balanced_block_begin(std::int64_t num_global, int rank, int size) {
  // The same split as BlockLayout::balanced, so a write and a read on one rank count match.
  return num_global * rank / size;
}

void fetch_rows(MPI_Comm comm, std::int64_t num_global, int columns,
                std::span<const double> block_rows, std::span<const std::int64_t> wanted,
                std::span<double> out) {
  fetch_rows_impl(comm, num_global, columns, block_rows, wanted, out);
}

void fetch_rows(MPI_Comm comm, std::int64_t num_global, int columns,
                std::span<const std::int64_t> block_rows, std::span<const std::int64_t> wanted,
                std::span<std::int64_t> out) {
  fetch_rows_impl(comm, num_global, columns, block_rows, wanted, out);
}

}  // namespace fsi::common
