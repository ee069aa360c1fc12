#pragma once
// Moving owned values between the owner layout and a global-index block layout.
//
// Owner layout: each rank holds the entries it owns, in its local order, with owned_global[i] the
// global index of local entry i (as DistributedMesh::owned_global_nodes()). Block layout: rank r
// holds the global entries [block_begin(r), block_begin(r+1)) in global order. Two block layouts
// are offered: balanced contiguous blocks (for collective HDF5 writes) and everything on rank 0
// (for the pressure direct solver, which assembles and factors on rank 0).
//
//   BlockRedistribution to_root = root_gather(mesh);                 // once
//   std::vector<double> p_global(to_root.num_block_entries());      // N on rank 0, 0 elsewhere
//   to_root.to_blocks(p, 1, p_global);                              // gather owned p to rank 0
//   ... solve on rank 0 ...
//   to_root.from_blocks(p_global, 1, p);                            // owned entries of p updated
//   halo.forward(p, 1);                                              // ghosts too
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

namespace fsi::common {

struct DistributedMesh;

enum class BlockLayout {
  balanced,     ///< rank r holds [r*N/P, (r+1)*N/P) (integer division): contiguous, nearly equal
                ///< blocks
  all_on_root,  ///< rank 0 holds all N entries, the others none
};

/// @brief A plan (built once) for moving owned values to a block layout and back.
class BlockRedistribution {
 public:
  /// @brief Build the plan. Each global index in [0, num_global) must be owned by exactly one rank;
  /// throws fsi::common::Error on every rank otherwise (naming an index missing or owned twice).
  /// @note Collective over comm.
  BlockRedistribution(MPI_Comm comm, std::span<const std::int64_t> owned_global,
                      std::int64_t num_global, BlockLayout layout);

  /// @brief Owner layout -> block layout. owned_values: num_owned() * block_size values (extra
  /// trailing values, e.g. ghosts, are ignored); block_values: num_block_entries() * block_size.
  /// @note Collective over comm.
  void to_blocks(std::span<const double> owned_values, int block_size,
                 std::span<double> block_values) const;
  /// @brief Block layout -> owner layout (writes the first num_owned() * block_size values).
  /// @note Collective over comm.
  void from_blocks(std::span<const double> block_values, int block_size,
                   std::span<double> owned_values) const;
  /// @brief Same as to_blocks for 64-bit integers (e.g. cell connectivity in global node ids).
  void to_blocks(std::span<const std::int64_t> owned_values, int block_size,
                 std::span<std::int64_t> block_values) const;

  std::int64_t num_global() const { return num_global_; }
  std::int32_t num_owned() const { return static_cast<std::int32_t>(send_permutation_.size()); }
  /// @brief First global index held by this rank in the block layout.
  std::int64_t block_begin() const { return block_begin_; }
  /// @brief Number of global entries held by this rank in the block layout.
  std::int64_t num_block_entries() const { return static_cast<std::int64_t>(recv_slot_.size()); }

 private:
  template <class T>
  void forward_impl(std::span<const T> owned_values, int block_size,
                    std::span<T> block_values) const;

  MPI_Comm comm_;
  std::int64_t num_global_ = 0;
  std::int64_t block_begin_ = 0;
  std::vector<std::int32_t>
      send_permutation_;  ///< k-th value sent is owned entry send_permutation_[k]
  std::vector<int> send_counts_, send_displs_;  ///< entries per destination rank
  std::vector<std::int64_t> recv_slot_;  ///< k-th value received goes to block entry recv_slot_[k]
  std::vector<int> recv_counts_, recv_displs_;
};

/// @brief Plan gathering a distributed mesh's owned node values to rank 0 in global node order.
/// @note Collective over mesh.comm.
BlockRedistribution root_gather(const DistributedMesh& mesh);

}  // namespace fsi::common
