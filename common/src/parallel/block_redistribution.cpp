#include "fsi/common/block_redistribution.hpp"

#include <algorithm>
#include <cstddef>
#include <sstream>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

/// First global index of each rank's block, plus num_global at the end (size + 1 entries).
std::vector<std::int64_t> block_starts(std::int64_t num_global, int size, BlockLayout layout) {
  std::vector<std::int64_t> starts(static_cast<std::size_t>(size) + 1, num_global);
  for (int r = 0; r <= size; ++r) {
    starts[r] = layout == BlockLayout::balanced ? num_global * r / size : (r == 0 ? 0 : num_global);
  }
  return starts;
}

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) {
    displs[r] = displs[r - 1] + counts[r - 1];
  }
  return displs;
}

std::vector<int> scaled(const std::vector<int>& v, int factor) {
  std::vector<int> out(v);
  for (int& x : out) {
    x *= factor;
  }
  return out;
}

/// Message naming the first out-of-range owned global index, or empty.
std::string check_range(std::span<const std::int64_t> owned_global, std::int64_t num_global) {
  for (std::size_t i = 0; i < owned_global.size(); ++i) {
    if (owned_global[i] < 0 || owned_global[i] >= num_global) {
      std::ostringstream os;
      os << "block redistribution: owned entry " << i << " has global index " << owned_global[i]
         << ", outside [0, " << num_global << ")";
      return os.str();
    }
  }
  return {};
}

}  // namespace

BlockRedistribution::BlockRedistribution(MPI_Comm comm, std::span<const std::int64_t> owned_global,
                                         std::int64_t num_global, BlockLayout layout)
    : comm_(comm), num_global_(num_global) {
  const int size = comm_size(comm);
  const int rank = comm_rank(comm);
  const std::string range_problem = check_range(owned_global, num_global);
  collective_check(comm, range_problem.empty(), range_problem);

  const std::vector<std::int64_t> starts = block_starts(num_global, size, layout);
  block_begin_ = starts[rank];
  // Destination of each owned entry; a counting sort by destination gives the send order.
  std::vector<int> destination(owned_global.size());
  send_counts_.assign(static_cast<std::size_t>(size), 0);
  for (std::size_t i = 0; i < owned_global.size(); ++i) {
    const auto it = std::upper_bound(starts.begin(), starts.end(), owned_global[i]);
    destination[i] = static_cast<int>(it - starts.begin()) - 1;
    ++send_counts_[destination[i]];
  }
  send_displs_ = displacements(send_counts_);
  send_permutation_.resize(owned_global.size());
  std::vector<std::int64_t> send_global(owned_global.size());
  std::vector<int> next = send_displs_;
  for (std::size_t i = 0; i < owned_global.size(); ++i) {
    const int k = next[destination[i]]++;
    send_permutation_[k] = static_cast<std::int32_t>(i);
    send_global[k] = owned_global[i];
  }

  recv_counts_.assign(static_cast<std::size_t>(size), 0);
  MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, comm);
  recv_displs_ = displacements(recv_counts_);
  recv_slot_.resize(static_cast<std::size_t>(recv_displs_.back() + recv_counts_.back()));
  MPI_Alltoallv(send_global.data(), send_counts_.data(), send_displs_.data(), MPI_INT64_T,
                recv_slot_.data(), recv_counts_.data(), recv_displs_.data(), MPI_INT64_T, comm);

  // Each entry of this rank's block must arrive exactly once.
  const std::int64_t block_size = starts[rank + 1] - starts[rank];
  std::vector<int> arrivals(static_cast<std::size_t>(block_size), 0);
  for (std::int64_t& slot : recv_slot_) {
    slot -= block_begin_;
    ++arrivals[slot];
  }
  std::string problem;
  for (std::int64_t s = 0; s < block_size && problem.empty(); ++s) {
    if (arrivals[s] != 1) {
      problem = "block redistribution: global index " + std::to_string(block_begin_ + s) +
                " is owned by " + std::to_string(arrivals[s]) + " ranks (expected exactly one)";
    }
  }
  collective_check(comm, problem.empty(), problem);
}

template <class T>
void BlockRedistribution::forward_impl(std::span<const T> owned_values, int block_size,
                                       std::span<T> block_values) const {
  const auto bs = static_cast<std::size_t>(block_size);
  FSI_ASSERT(block_size >= 1 && owned_values.size() >= send_permutation_.size() * bs &&
                 block_values.size() == recv_slot_.size() * bs,
             "block redistribution: " << owned_values.size() << " owned and " << block_values.size()
                                      << " block values for " << send_permutation_.size()
                                      << " owned and " << recv_slot_.size() << " block entries x "
                                      << block_size);
  std::vector<T> send(send_permutation_.size() * bs);
  for (std::size_t k = 0; k < send_permutation_.size(); ++k) {
    std::copy_n(owned_values.data() + send_permutation_[k] * bs, bs, send.data() + k * bs);
  }
  std::vector<T> recv(recv_slot_.size() * bs);
  MPI_Alltoallv(send.data(), scaled(send_counts_, block_size).data(),
                scaled(send_displs_, block_size).data(), mpi_datatype<T>(), recv.data(),
                scaled(recv_counts_, block_size).data(), scaled(recv_displs_, block_size).data(),
                mpi_datatype<T>(), comm_);
  for (std::size_t k = 0; k < recv_slot_.size(); ++k) {
    std::copy_n(recv.data() + k * bs, bs, block_values.data() + recv_slot_[k] * bs);
  }
}

void BlockRedistribution::to_blocks(std::span<const double> owned_values, int block_size,
                                    std::span<double> block_values) const {
  forward_impl(owned_values, block_size, block_values);
}

void BlockRedistribution::to_blocks(std::span<const std::int64_t> owned_values, int block_size,
                                    std::span<std::int64_t> block_values) const {
  forward_impl(owned_values, block_size, block_values);
}

void BlockRedistribution::from_blocks(std::span<const double> block_values, int block_size,
                                      std::span<double> owned_values) const {
  const auto bs = static_cast<std::size_t>(block_size);
  FSI_ASSERT(block_size >= 1 && owned_values.size() >= send_permutation_.size() * bs &&
                 block_values.size() == recv_slot_.size() * bs,
             "block redistribution: " << owned_values.size() << " owned and " << block_values.size()
                                      << " block values for " << send_permutation_.size()
                                      << " owned and " << recv_slot_.size() << " block entries x "
                                      << block_size);
  // The exact reverse of to_blocks: block entries go back along the paths they came.
  std::vector<double> send(recv_slot_.size() * bs);
  for (std::size_t k = 0; k < recv_slot_.size(); ++k) {
    std::copy_n(block_values.data() + recv_slot_[k] * bs, bs, send.data() + k * bs);
  }
  std::vector<double> recv(send_permutation_.size() * bs);
  MPI_Alltoallv(send.data(), scaled(recv_counts_, block_size).data(),
                scaled(recv_displs_, block_size).data(), MPI_DOUBLE, recv.data(),
                scaled(send_counts_, block_size).data(), scaled(send_displs_, block_size).data(),
                MPI_DOUBLE, comm_);
  for (std::size_t k = 0; k < send_permutation_.size(); ++k) {
    std::copy_n(recv.data() + k * bs, bs, owned_values.data() + send_permutation_[k] * bs);
  }
}

BlockRedistribution root_gather(const DistributedMesh& mesh) {
  return BlockRedistribution(mesh.comm, mesh.owned_global_nodes(), mesh.num_global_nodes,
                             BlockLayout::all_on_root);
}

}  // namespace fsi::common
