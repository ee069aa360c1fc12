// distribute() and replicated(): ownership rule, local numbering, counts, tags, on 1 to 4 ranks.
#include "fsi/common/distributed_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "fsi/common/error.hpp"
#include "fsi/common/partition.hpp"
#include "mpi_test_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::DistributedMesh;
using common::Mesh;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}
int size() {
  return common::comm_size(MPI_COMM_WORLD);
}

std::vector<Mesh> test_meshes() {
  return {unit_square_tri3(8), unit_cube_tet4(3), to_quadratic(unit_square_tri3(4)),
          to_quadratic(unit_cube_tet4(2))};
}

/// The documented ownership rule, computed independently: lowest part among the touching cells.
std::vector<int> expected_owner(const Mesh& mesh, const std::vector<int>& part) {
  std::vector<int> owner(mesh.num_nodes(), std::numeric_limits<int>::max());
  const int npc = common::nodes_per_cell(mesh.cell_type);
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    for (int j = 0; j < npc; ++j) {
      owner[mesh.cell(c)[j]] = std::min(owner[mesh.cell(c)[j]], part[c]);
    }
  }
  return owner;
}

TEST(Distribute, OwnershipFollowsTheLowestRankRule) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    const auto part = common::partition_cells(global, size());  // deterministic: same as rank 0's
    const auto owner = expected_owner(global, part);
    ASSERT_EQ(dm.global_node.size(), static_cast<std::size_t>(dm.num_local_nodes()));
    ASSERT_EQ(dm.ghost_owner.size(), static_cast<std::size_t>(dm.num_ghost_nodes()));
    for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
      const std::int64_t g = dm.global_node[i];
      if (i < dm.num_owned_nodes) {
        EXPECT_EQ(owner[g], rank()) << "owned node " << i << " global " << g;
      } else {
        EXPECT_EQ(owner[g], dm.ghost_owner[i - dm.num_owned_nodes]) << "ghost global " << g;
        EXPECT_NE(owner[g], rank());
      }
    }
    const auto my_cells = std::count(part.begin(), part.end(), rank());
    EXPECT_EQ(dm.local.num_cells(), my_cells);
    EXPECT_EQ(dm.num_owned_cells, my_cells);
    for (std::int32_t c = 0; c < dm.local.num_cells(); ++c) {
      EXPECT_EQ(part[dm.global_cell[c]], rank());
    }
  }
}

TEST(Distribute, LocalNumberingIsSortedAsDocumented) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    const auto owned_end = dm.global_node.begin() + dm.num_owned_nodes;
    EXPECT_TRUE(std::is_sorted(dm.global_node.begin(), owned_end));
    for (std::int32_t k = 1; k < dm.num_ghost_nodes(); ++k) {
      const auto before = std::make_pair(dm.ghost_owner[k - 1], owned_end[k - 1]);
      const auto after = std::make_pair(dm.ghost_owner[k], owned_end[k]);
      EXPECT_LT(before, after) << "ghosts not sorted by (owner, global index)";
    }
    EXPECT_TRUE(std::is_sorted(dm.global_cell.begin(), dm.global_cell.end()));
  }
}

TEST(Distribute, LocalMeshReproducesTheGlobalCellsAndCoordinates) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    const Mesh& local = dm.local;
    EXPECT_EQ(local.dim, global.dim);
    EXPECT_EQ(local.cell_type, global.cell_type);
    EXPECT_EQ(local.boundary_tags, global.boundary_tags);
    EXPECT_EQ(local.region_tags, global.region_tags);
    for (std::int32_t i = 0; i < local.num_nodes(); ++i) {
      for (int d = 0; d < global.dim; ++d) {
        EXPECT_EQ(local.node(i)[d], global.node(dm.global_node[i])[d]);
      }
    }
    const int npc = common::nodes_per_cell(global.cell_type);
    for (std::int32_t c = 0; c < local.num_cells(); ++c) {
      const auto gc = static_cast<std::int32_t>(dm.global_cell[c]);
      for (int j = 0; j < npc; ++j) {
        EXPECT_EQ(dm.global_node[local.cell(c)[j]], global.cell(gc)[j]);
      }
      EXPECT_EQ(local.cell_region[c], global.cell_region[gc]);
    }
  }
}

TEST(Distribute, OwnedCountsSumToTheGlobalCounts) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    EXPECT_EQ(dm.num_global_nodes, global.num_nodes());
    EXPECT_EQ(dm.num_global_cells, global.num_cells());
    auto owned_nodes = all_gather(
        MPI_COMM_WORLD, {dm.global_node.begin(), dm.global_node.begin() + dm.num_owned_nodes});
    std::sort(owned_nodes.begin(), owned_nodes.end());
    std::vector<std::int64_t> all_nodes(global.num_nodes());
    std::iota(all_nodes.begin(), all_nodes.end(), 0);
    EXPECT_EQ(owned_nodes, all_nodes) << "each node must be owned by exactly one rank";

    auto cells = all_gather(MPI_COMM_WORLD, dm.global_cell);
    std::sort(cells.begin(), cells.end());
    std::vector<std::int64_t> all_cells(global.num_cells());
    std::iota(all_cells.begin(), all_cells.end(), 0);
    EXPECT_EQ(cells, all_cells) << "each cell must be on exactly one rank";

    // Facets: each tagged facet on exactly one rank, with its tag, bounding a local cell.
    std::vector<std::int64_t> facet_tags(dm.local.facet_tag.begin(), dm.local.facet_tag.end());
    auto all_tags = all_gather(MPI_COMM_WORLD, facet_tags);
    std::sort(all_tags.begin(), all_tags.end());
    std::vector<std::int64_t> expected_tags(global.facet_tag.begin(), global.facet_tag.end());
    std::sort(expected_tags.begin(), expected_tags.end());
    EXPECT_EQ(all_tags, expected_tags);
    const common::FacetCells facet_cells = common::facet_to_cell(dm.local);  // throws if orphaned
    EXPECT_EQ(facet_cells.cell.size(), dm.local.facet_tag.size());

    // Named points: on every rank holding the node, owned on exactly one.
    for (const auto& [name, node] : global.points) {
      const auto it = dm.local.points.find(name);
      const bool owned_here = it != dm.local.points.end() && it->second < dm.num_owned_nodes;
      if (it != dm.local.points.end()) {
        EXPECT_EQ(dm.global_node[it->second], node) << name;
      }
      const auto owners = all_gather(MPI_COMM_WORLD, {owned_here ? 1 : 0});
      EXPECT_EQ(std::accumulate(owners.begin(), owners.end(), std::int64_t{0}), 1) << name;
    }
  }
}

TEST(Distribute, OneRankKeepsTheInputNumbering) {
  MPI_Comm self = MPI_COMM_SELF;
  for (const Mesh& global : test_meshes()) {
    const DistributedMesh dm = common::distribute(global, self);
    EXPECT_EQ(dm.num_owned_nodes, global.num_nodes());
    EXPECT_EQ(dm.num_ghost_nodes(), 0);
    EXPECT_EQ(dm.local.x, global.x);
    EXPECT_EQ(dm.local.cells, global.cells);
    EXPECT_EQ(dm.local.facets, global.facets);
    EXPECT_EQ(dm.local.points, global.points);
    EXPECT_TRUE(dm.halo.send_ranks.empty() && dm.halo.recv_ranks.empty());
  }
}

TEST(Distribute, UntouchedNodesAreOwnedByRankZero) {
  Mesh global = unit_square_tri3(4);
  global.x.insert(global.x.end(), {5.0, 5.0});  // a stray geometry point no cell uses
  global.points["stray"] = global.num_nodes() - 1;
  const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
  const bool here = dm.local.points.count("stray") == 1;
  EXPECT_EQ(here, rank() == 0);
  if (here) {
    EXPECT_LT(dm.local.points.at("stray"), dm.num_owned_nodes);
  }
}

TEST(Distribute, RefusesDifferentMeshesOnDifferentRanks) {
  if (size() == 1) {
    GTEST_SKIP() << "needs two ranks";
  }
  const Mesh global = unit_square_tri3(rank() == 0 ? 3 : 4);
  try {
    common::distribute(global, MPI_COMM_WORLD);
    ADD_FAILURE() << "expected fsi::common::Error on every rank";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("same mesh on every rank"), std::string::npos) << e.what();
  }
}

TEST(Replicated, RankZeroOwnsEverything) {
  const Mesh global = unit_cube_tet4(2);
  const DistributedMesh dm = common::replicated(global, MPI_COMM_WORLD);
  EXPECT_EQ(dm.local.x, global.x);
  EXPECT_EQ(dm.local.cells, global.cells);
  EXPECT_EQ(dm.num_owned_nodes, rank() == 0 ? global.num_nodes() : 0);
  EXPECT_EQ(dm.num_owned_cells, rank() == 0 ? global.num_cells() : 0);
  EXPECT_EQ(dm.ghost_owner, std::vector<int>(rank() == 0 ? 0 : global.num_nodes(), 0));
}

}  // namespace
}  // namespace fsi::test
