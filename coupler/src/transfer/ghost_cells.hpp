#pragma once
// Copies of the cells that other fluid ranks own around this rank's shared nodes (one layer,
// built once). Point location needs them for the ownership rule: a solid node on a face, edge or
// vertex shared by several cells belongs to the containing cell with the smallest global index.
// Every cell that contains a point of an owned cell c shares a vertex with c (conforming mesh), so
// the cells around c's vertices - owned ones and these copies - are all the candidates, and every
// rank evaluates the rule on bit-identical coordinates.
#include <cstdint>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"

namespace fsi::coupler::detail {

struct GhostCells {
  int dim = 0;
  std::vector<std::int64_t> global_cell;  ///< per ghost cell
  std::vector<int> owner;                 ///< owner rank per ghost cell
  std::vector<double> vertices;  ///< (dim+1)*dim per ghost cell, in the owner's vertex order
  common::Adjacency node_cells;  ///< local node -> ghost cells touching it

  std::int32_t size() const { return static_cast<std::int32_t>(global_cell.size()); }
  const double* cell_vertices(std::int32_t g) const {
    return vertices.data() + static_cast<std::size_t>(g) * (dim + 1) * dim;
  }
};

/// @brief Exchange the owned cells around shared nodes with every rank sharing them.
///
/// Ranks sharing a node are found from the halo pattern: each owner tells the holders of its
/// shared nodes who else holds them, so ranks that both hold a node as a ghost meet too.
/// @note Collective over comm (a communicator of mesh's group, private to the caller).
GhostCells exchange_ghost_cells(const common::DistributedMesh& mesh, MPI_Comm comm);

}  // namespace fsi::coupler::detail
