#include "fsi/common/distributed_mesh.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/partition.hpp"

namespace fsi::common {
namespace {

/// Every rank must pass the same mesh: compare its sizes over ranks (the reduced values are the
/// same everywhere, so every rank throws or none does).
void check_same_mesh_on_all_ranks(const Mesh& global, MPI_Comm comm) {
  const std::int64_t local[5] = {global.dim, static_cast<std::int64_t>(global.cell_type),
                                 global.num_nodes(), global.num_cells(), global.num_facets()};
  std::int64_t low[5], high[5];
  MPI_Allreduce(local, low, 5, MPI_INT64_T, MPI_MIN, comm);
  MPI_Allreduce(local, high, 5, MPI_INT64_T, MPI_MAX, comm);
  FSI_CHECK(std::equal(low, low + 5, high),
            global.source << ": distribute() needs the same mesh on every rank, but the ranks "
                             "passed meshes of "
                          << low[2] << " to " << high[2] << " nodes and " << low[3] << " to "
                          << high[3] << " cells (dimension " << low[0] << " to " << high[0] << ")");
}

/// The METIS partition, computed on rank 0 only (one METIS call per job) and broadcast.
std::vector<int> partition_on_root(const Mesh& global, MPI_Comm comm) {
  const int size = comm_size(comm);
  std::vector<int> part(static_cast<std::size_t>(global.num_cells()), 0);
  if (size == 1) {
    return part;
  }
  std::string problem;
  if (comm_rank(comm) == 0) {
    try {
      part = partition_cells(global, size);
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  collective_check(comm, problem.empty(), problem);
  MPI_Bcast(part.data(), static_cast<int>(part.size()), MPI_INT, 0, comm);
  return part;
}

/// Owner of each node: the lowest part among the cells touching it; rank 0 for untouched nodes.
std::vector<int> node_owners(const Mesh& global, const std::vector<int>& part) {
  constexpr int untouched = std::numeric_limits<int>::max();
  std::vector<int> owner(static_cast<std::size_t>(global.num_nodes()), untouched);
  const int npc = nodes_per_cell(global.cell_type);
  for (std::int32_t c = 0; c < global.num_cells(); ++c) {
    for (int j = 0; j < npc; ++j) {
      int& o = owner[global.cell(c)[j]];
      o = std::min(o, part[c]);
    }
  }
  std::replace(owner.begin(), owner.end(), untouched, 0);
  return owner;
}

/// Local node numbering of one rank: owned nodes by ascending global index, then ghosts by
/// (owner, global index).
struct NodeNumbering {
  std::vector<std::int64_t> global_node;
  std::int32_t num_owned = 0;
  std::vector<int> ghost_owner;
  std::vector<std::int32_t> local_of_global;  ///< -1 for nodes not on this rank
};

NodeNumbering number_nodes(const Mesh& global, const std::vector<int>& part,
                           const std::vector<int>& owner, int rank) {
  const std::int32_t num_nodes = global.num_nodes();
  std::vector<char> is_local(static_cast<std::size_t>(num_nodes), 0);
  const int npc = nodes_per_cell(global.cell_type);
  for (std::int32_t c = 0; c < global.num_cells(); ++c) {
    if (part[c] == rank) {
      for (int j = 0; j < npc; ++j) {
        is_local[global.cell(c)[j]] = 1;
      }
    }
  }
  NodeNumbering numbering;
  std::vector<std::int32_t> ghosts;
  for (std::int32_t n = 0; n < num_nodes; ++n) {
    if (owner[n] == rank) {  // includes the untouched nodes on rank 0
      numbering.global_node.push_back(n);
    } else if (is_local[n] != 0) {
      ghosts.push_back(n);
    }
  }
  numbering.num_owned = static_cast<std::int32_t>(numbering.global_node.size());
  std::stable_sort(ghosts.begin(), ghosts.end(),
                   [&](std::int32_t a, std::int32_t b) { return owner[a] < owner[b]; });
  for (const std::int32_t n : ghosts) {
    numbering.global_node.push_back(n);
    numbering.ghost_owner.push_back(owner[n]);
  }
  numbering.local_of_global.assign(static_cast<std::size_t>(num_nodes), -1);
  for (std::size_t i = 0; i < numbering.global_node.size(); ++i) {
    numbering.local_of_global[numbering.global_node[i]] = static_cast<std::int32_t>(i);
  }
  return numbering;
}

/// This rank's part of the mesh in local numbering (see DistributedMesh::local).
Mesh extract_local_mesh(const Mesh& global, const std::vector<int>& part, int rank,
                        const NodeNumbering& numbering, std::vector<std::int64_t>& global_cell) {
  Mesh local;
  local.dim = global.dim;
  local.cell_type = global.cell_type;
  local.boundary_tags = global.boundary_tags;
  local.region_tags = global.region_tags;
  local.source = global.source;
  const auto& to_local = numbering.local_of_global;

  local.x.reserve(numbering.global_node.size() * global.dim);
  for (const std::int64_t n : numbering.global_node) {
    const double* xn = global.node(static_cast<std::int32_t>(n));
    local.x.insert(local.x.end(), xn, xn + global.dim);
  }
  const int npc = nodes_per_cell(global.cell_type);
  const bool has_regions =
      global.cell_region.size() == static_cast<std::size_t>(global.num_cells());
  for (std::int32_t c = 0; c < global.num_cells(); ++c) {
    if (part[c] != rank) {
      continue;
    }
    global_cell.push_back(c);
    for (int j = 0; j < npc; ++j) {
      local.cells.push_back(to_local[global.cell(c)[j]]);
    }
    if (has_regions) {
      local.cell_region.push_back(global.cell_region[c]);
    }
  }
  // A tagged facet goes with the cell facet_to_cell assigns it (the lower-index cell of an
  // interface facet), so that no facet is counted on two ranks.
  if (global.num_facets() > 0) {
    const FacetCells facet_cells = facet_to_cell(global);
    const int npf = nodes_per_facet(global.cell_type);
    for (std::int32_t f = 0; f < global.num_facets(); ++f) {
      if (part[facet_cells.cell[f]] != rank) {
        continue;
      }
      for (int j = 0; j < npf; ++j) {
        local.facets.push_back(to_local[global.facet(f)[j]]);
      }
      local.facet_tag.push_back(global.facet_tag[f]);
    }
  }
  for (const auto& [name, node] : global.points) {
    if (to_local[node] >= 0) {
      local.points.emplace(name, to_local[node]);
    }
  }
  return local;
}

}  // namespace

DistributedMesh distribute(const Mesh& global, MPI_Comm comm) {
  check_same_mesh_on_all_ranks(global, comm);
  const int rank = comm_rank(comm);
  const std::vector<int> part = partition_on_root(global, comm);
  const std::vector<int> owner = node_owners(global, part);
  NodeNumbering numbering = number_nodes(global, part, owner, rank);

  DistributedMesh mesh;
  mesh.comm = comm;
  mesh.local = extract_local_mesh(global, part, rank, numbering, mesh.global_cell);
  mesh.num_owned_nodes = numbering.num_owned;
  mesh.num_owned_cells = mesh.local.num_cells();
  mesh.global_node = std::move(numbering.global_node);
  mesh.ghost_owner = std::move(numbering.ghost_owner);
  mesh.num_global_nodes = global.num_nodes();
  mesh.num_global_cells = global.num_cells();
  mesh.halo = make_halo_pattern(comm, mesh.num_owned_nodes, mesh.global_node, mesh.ghost_owner);
  return mesh;
}

DistributedMesh replicated(const Mesh& global, MPI_Comm comm) {
  check_same_mesh_on_all_ranks(global, comm);
  const bool is_root = comm_rank(comm) == 0;
  DistributedMesh mesh;
  mesh.comm = comm;
  mesh.local = global;
  mesh.num_global_nodes = global.num_nodes();
  mesh.num_global_cells = global.num_cells();
  mesh.num_owned_nodes = is_root ? global.num_nodes() : 0;
  mesh.num_owned_cells = is_root ? global.num_cells() : 0;
  mesh.global_node.resize(static_cast<std::size_t>(global.num_nodes()));
  std::iota(mesh.global_node.begin(), mesh.global_node.end(), std::int64_t{0});
  mesh.global_cell.resize(static_cast<std::size_t>(global.num_cells()));
  std::iota(mesh.global_cell.begin(), mesh.global_cell.end(), std::int64_t{0});
  if (!is_root) {
    mesh.ghost_owner.assign(static_cast<std::size_t>(global.num_nodes()), 0);
  }
  mesh.halo = make_halo_pattern(comm, mesh.num_owned_nodes, mesh.global_node, mesh.ghost_owner);
  return mesh;
}

}  // namespace fsi::common
