#include <numeric>

#include "fsi/common/checkpoint.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {

CheckpointLayout CheckpointLayout::nodes(const DistributedMesh& mesh) {
  CheckpointLayout layout;
  const auto owned = mesh.owned_global_nodes();
  layout.owned_global.assign(owned.begin(), owned.end());
  layout.local_global = mesh.global_node;
  layout.num_global = mesh.num_global_nodes;
  return layout;
}

CheckpointLayout CheckpointLayout::cells(const DistributedMesh& mesh) {
  // Cell state (e.g. a cell-wise scalar) lives on owned cells only: read back the same set.
  CheckpointLayout layout;
  const auto owned = mesh.owned_global_cells();
  layout.owned_global.assign(owned.begin(), owned.end());
  layout.local_global = layout.owned_global;
  layout.num_global = mesh.num_global_cells;
  return layout;
}

CheckpointLayout CheckpointLayout::replicated(MPI_Comm comm, std::int64_t n) {
  CheckpointLayout layout;
  layout.local_global.resize(static_cast<std::size_t>(n));
  std::iota(layout.local_global.begin(), layout.local_global.end(), std::int64_t{0});
  if (comm_rank(comm) == 0) {
    layout.owned_global = layout.local_global;
  }
  layout.num_global = n;
  return layout;
}

}  // namespace fsi::common
