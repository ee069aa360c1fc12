#pragma once
// Halo exchange of nodal values between the owner of a node and the ranks holding it as a ghost.
//
// Local entries are numbered owned first, ghosts after: [0, num_owned) owned, [num_owned,
// num_owned + num_ghosts) ghosts. A value array holds block_size consecutive doubles per entry
// (block_size = components per node, e.g. 2 for a 2D velocity).
//
//   HaloExchange halo(mesh.halo);              // once; owns its MPI buffers and requests
//   halo.begin_forward(u, 2);                  // owners -> ghosts
//   ... work that does not touch u ...
//   halo.end_forward(u);                       // ghosts of u now hold the owner's values
//
//   assemble into f over local cells (owned and ghost nodes receive contributions)
//   halo.begin_reverse_sum(f, 1);
//   halo.end_reverse_sum(f);                   // owners of f hold the total over all ranks
//
// Messages travel on a duplicate of the pattern's communicator, so they never match the caller's
// own point-to-point traffic. Exchanges of one pattern must be begun in the same order on every
// rank (the ordinary SPMD situation); one HaloExchange object carries one exchange at a time, use
// two objects (sharing one pattern) to overlap two exchanges.
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace fsi::common {

/// @brief Who sends which local entries to whom; built once, shared by every exchange on it.
///
/// "Send" is the forward direction (owner -> ghost holder): for each rank in send_ranks, the owned
/// local indices send_indices[send_offsets[k] .. send_offsets[k+1]) go to send_ranks[k], in the
/// order in which that rank lists them as ghosts. "Receive" is the ghost side: for each rank in
/// recv_ranks (the owners of this rank's ghosts), the ghost local indices
/// recv_indices[recv_offsets[k] .. recv_offsets[k+1]). The reverse sum runs the same maps
/// backwards.
struct HaloPattern {
  /// A duplicate of the caller's communicator, freed when the last copy of the pattern goes.
  MPI_Comm comm = MPI_COMM_NULL;
  std::int32_t num_owned = 0;
  std::int32_t num_ghosts = 0;
  std::vector<int> send_ranks;  ///< sorted ascending
  std::vector<std::int32_t> send_offsets{0};
  std::vector<std::int32_t> send_indices;
  std::vector<int> recv_ranks;  ///< sorted ascending
  std::vector<std::int32_t> recv_offsets{0};
  std::vector<std::int32_t> recv_indices;
  std::shared_ptr<MPI_Comm> comm_owner;  ///< keeps comm alive; frees it when the last copy goes

  std::int32_t num_local() const { return num_owned + num_ghosts; }
  /// @brief Ranks this rank exchanges with in either direction, sorted ascending, unique.
  std::vector<int> neighbour_ranks() const;
};

/// @brief Build the halo pattern from each rank's ghosts: their global indices and owner ranks.
///
/// global_index has one entry per local entry (owned then ghosts); ghost_owner one per ghost. Each
/// rank tells the owner of each of its ghosts which global indices it needs (one MPI_Alltoall of
/// counts, then point-to-point messages to the owners only). Throws fsi::common::Error on every
/// rank when a rank asks an owner for a global index the owner does not own, or names itself or an
/// invalid rank as an owner.
/// @note Collective over comm.
HaloPattern make_halo_pattern(MPI_Comm comm, std::int32_t num_owned,
                              std::span<const std::int64_t> global_index,
                              std::span<const int> ghost_owner);

/// @brief Split-phase halo exchange over one HaloPattern, with its own buffers and requests.
///
/// The values span passed to begin_* must be the same (same data, same size) as the one passed to
/// the matching end_*, of size pattern.num_local() * block_size, and the caller must not modify the
/// entries being sent until end_* returns. Each call is collective over the pattern's neighbours.
class HaloExchange {
 public:
  explicit HaloExchange(HaloPattern pattern);
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;
  HaloExchange(HaloExchange&& other) noexcept;
  HaloExchange& operator=(HaloExchange&&) = delete;
  /// Destroying an object with an exchange in flight (only on an error path) frees the requests
  /// without waiting and leaks the buffers MPI may still be using, rather than hang or corrupt
  /// memory.
  ~HaloExchange();

  /// @brief Start copying each owner's values to its ghosts: packs the owned entries, posts
  /// MPI_Irecv/MPI_Isend to the neighbours and returns.
  void begin_forward(std::span<const double> values, int block_size);
  /// @brief Wait for the forward messages and write them into the ghost entries of values.
  void end_forward(std::span<double> values);
  /// @brief Convenience: begin_forward + end_forward.
  void forward(std::span<double> values, int block_size);

  /// @brief Start adding each ghost's contribution into its owner: packs the ghost entries and
  /// posts the messages (ghosts -> owners).
  void begin_reverse_sum(std::span<const double> values, int block_size);
  /// @brief Wait, then add the received contributions into the owned entries, neighbour by
  /// neighbour in ascending rank order (so the floating-point result does not depend on message
  /// arrival). Ghost entries are left unchanged: they still hold this rank's partial contribution,
  /// not the total; call forward() afterwards when ghosts must hold the owner's total.
  void end_reverse_sum(std::span<double> values);
  /// @brief Convenience: begin_reverse_sum + end_reverse_sum.
  void reverse_sum(std::span<double> values, int block_size);

  const HaloPattern& pattern() const { return pattern_; }

 private:
  enum class Phase { idle, forward, reverse };
  void post(const std::vector<int>& to_ranks, const std::vector<std::int32_t>& to_offsets,
            const std::vector<int>& from_ranks, const std::vector<std::int32_t>& from_offsets);
  void wait_all();

  HaloPattern pattern_;
  Phase phase_ = Phase::idle;
  int block_size_ = 0;
  std::size_t values_size_ = 0;
  std::vector<double> send_buffer_;
  std::vector<double> recv_buffer_;
  std::vector<MPI_Request> requests_;
};

}  // namespace fsi::common
