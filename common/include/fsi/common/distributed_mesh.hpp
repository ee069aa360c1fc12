#pragma once
// A mesh distributed over the ranks of a communicator: each rank holds the cells METIS gave it (its
// owned cells) and every node they touch. Nodes are owned by exactly one rank; the other ranks that
// touch a node hold it as a ghost. Serial runs are the one-part case of the same code.
//
// Node ownership rule: a node is owned by the lowest rank among those whose cells touch it. Nodes
// that no cell touches (stray geometry points) are owned by rank 0, so that the owned nodes of all
// ranks are exactly the input mesh's nodes.
//
// Local numbering (deterministic, the same on every run with the same mesh and rank count):
//   cells:  owned cells in increasing global cell index;
//   nodes:  owned nodes in increasing global index, then ghosts sorted by (owner rank, global
//   index).
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "fsi/common/halo_exchange.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::common {

/// @brief A mesh distributed over comm (see the file comment for ownership and numbering).
struct DistributedMesh {
  MPI_Comm comm = MPI_COMM_NULL;  ///< the program's communicator (not necessarily MPI_COMM_WORLD)
  /// This rank's cells and every node they touch, in local numbering; the tagged facets that bound
  /// owned cells (a tagged interface facet, between two cells, only on the rank of the cell
  /// facet_to_cell() picks, so that no facet is counted twice); the named points whose node is
  /// local (owned or ghost: a point with points.at(name) < num_owned_nodes is owned here, and on
  /// exactly one rank). Tag maps and source are copied from the input mesh.
  Mesh local;
  /// Local nodes [0, num_owned_nodes) are owned, the rest are ghosts.
  std::int32_t num_owned_nodes = 0;
  /// Local cells [0, num_owned_cells) are owned: all of them after distribute(), all on rank 0 and
  /// none elsewhere after replicated().
  std::int32_t num_owned_cells = 0;
  std::vector<std::int64_t> global_node;  ///< local -> global node index (the input's numbering)
  std::vector<std::int64_t> global_cell;  ///< local -> global cell index
  std::int64_t num_global_nodes = 0;
  std::int64_t num_global_cells = 0;
  std::vector<int> ghost_owner;  ///< owner rank of each ghost (index: local node - num_owned_nodes)
  HaloPattern halo;              ///< the node halo pattern: HaloExchange exchange(mesh.halo)

  std::int32_t num_local_nodes() const { return local.num_nodes(); }
  std::int32_t num_ghost_nodes() const { return num_local_nodes() - num_owned_nodes; }
  /// @brief Global indices of the owned nodes (the first num_owned_nodes entries of global_node).
  std::span<const std::int64_t> owned_global_nodes() const {
    return {global_node.data(), static_cast<std::size_t>(num_owned_nodes)};
  }
  /// @brief Global indices of the owned cells.
  std::span<const std::int64_t> owned_global_cells() const {
    return {global_cell.data(), static_cast<std::size_t>(num_owned_cells)};
  }
};

/// @brief Distribute a mesh held whole on every rank over the ranks of comm.
///
/// Every rank passes the same global mesh. Rank 0 computes partition_cells(global, size) (METIS
/// k-way on the dual graph, deterministic) and broadcasts it; every rank then extracts its part,
/// the ownership and the local numbering described above, and the halo pattern is built. With one
/// rank no METIS call is made and local == global (same numbering). Throws fsi::common::Error on
/// every rank when the ranks' meshes differ in size or type.
/// @note Collective over comm.
DistributedMesh distribute(const Mesh& global, MPI_Comm comm);

/// @brief Keep the whole mesh on every rank (for small meshes needed everywhere, e.g. the solid
/// surface on every fluid rank).
///
/// Local numbering equals the global numbering on every rank. Rank 0 owns every node and cell; on
/// the other ranks every node is a ghost owned by rank 0 and no cell is owned. So a forward
/// exchange broadcasts rank 0's values, a reverse sum adds every rank's contributions into rank 0,
/// and reductions over owned entries count each node once.
/// @note Collective over comm.
DistributedMesh replicated(const Mesh& global, MPI_Comm comm);

}  // namespace fsi::common
