// Halo exchange on distributed meshes: forward copies, reverse sums (node valence), split phase.
#include "fsi/common/halo_exchange.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "mpi_test_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::DistributedMesh;
using common::HaloExchange;
using common::Mesh;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}
int size() {
  return common::comm_size(MPI_COMM_WORLD);
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Mesh> test_meshes() {
  return {unit_square_tri3(8), unit_cube_tet4(3), to_quadratic(unit_cube_tet4(2))};
}

/// A value every rank can compute for (global node, component); exact in binary.
double tag_value(std::int64_t global, int component) {
  return global + 0.25 * component;
}

/// Owned entries tagged, ghosts NaN (so that a ghost the exchange misses stays visibly wrong).
std::vector<double> owned_tags(const DistributedMesh& dm, int block_size) {
  std::vector<double> values(static_cast<std::size_t>(dm.num_local_nodes()) * block_size, kNaN);
  for (std::int32_t i = 0; i < dm.num_owned_nodes; ++i) {
    for (int k = 0; k < block_size; ++k) {
      values[i * block_size + k] = tag_value(dm.global_node[i], k);
    }
  }
  return values;
}

/// Adds 1 at every node of every local cell, for each component: a local partial valence.
std::vector<double> local_valence(const DistributedMesh& dm, int block_size) {
  std::vector<double> values(static_cast<std::size_t>(dm.num_local_nodes()) * block_size, 0.0);
  for (const std::int32_t n : dm.local.cells) {
    for (int k = 0; k < block_size; ++k) {
      values[n * block_size + k] += 1.0 + k;
    }
  }
  return values;
}

TEST(HaloExchange, ForwardGivesGhostsTheOwnersValues) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    HaloExchange halo(dm.halo);
    for (const int block_size : {1, 2, 3}) {
      std::vector<double> values = owned_tags(dm, block_size);
      halo.forward(values, block_size);
      for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
        for (int k = 0; k < block_size; ++k) {
          EXPECT_EQ(values[i * block_size + k], tag_value(dm.global_node[i], k))
              << "local " << i << " (global " << dm.global_node[i] << ") component " << k;
        }
      }
    }
  }
}

TEST(HaloExchange, ReverseSumOfOnesGivesTheNodeValence) {
  for (const Mesh& global : test_meshes()) {
    SCOPED_TRACE(global.source);
    const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
    const std::vector<double> serial = valence(global);
    HaloExchange halo(dm.halo);
    const int block_size = 2;
    std::vector<double> values = local_valence(dm, block_size);
    const std::vector<double> partial = values;
    halo.reverse_sum(values, block_size);
    for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
      for (int k = 0; k < block_size; ++k) {
        const std::size_t e = i * block_size + k;
        if (i < dm.num_owned_nodes) {  // integers: exact
          EXPECT_EQ(values[e], serial[dm.global_node[i]] * (1.0 + k))
              << "global " << dm.global_node[i];
        } else {
          EXPECT_EQ(values[e], partial[e]) << "ghosts keep their partial sums (documented)";
        }
      }
    }
    halo.forward(values, block_size);
    for (std::int32_t i = dm.num_owned_nodes; i < dm.num_local_nodes(); ++i) {
      EXPECT_EQ(values[i * block_size], serial[dm.global_node[i]]);
    }
  }
}

TEST(HaloExchange, SplitPhaseExchangesOverlap) {
  const DistributedMesh dm = common::distribute(unit_cube_tet4(3), MPI_COMM_WORLD);
  HaloExchange first(dm.halo), second(dm.halo);
  std::vector<double> u = owned_tags(dm, 3);
  std::vector<double> f = local_valence(dm, 1);
  first.begin_forward(u, 3);
  second.begin_reverse_sum(f, 1);
  second.end_reverse_sum(f);  // ended in the opposite order to the begins
  first.end_forward(u);
  const std::vector<double> serial = valence(unit_cube_tet4(3));
  for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
    EXPECT_EQ(u[i * 3 + 2], tag_value(dm.global_node[i], 2));
    if (i < dm.num_owned_nodes) {
      EXPECT_EQ(f[i], serial[dm.global_node[i]]);
    }
  }
}

TEST(HaloExchange, MovedExchangeKeepsWorking) {
  const DistributedMesh dm = common::distribute(unit_square_tri3(6), MPI_COMM_WORLD);
  HaloExchange original(dm.halo);
  std::vector<double> u = owned_tags(dm, 1);
  original.begin_forward(u, 1);
  HaloExchange moved(std::move(original));  // in flight: the buffers move with it
  moved.end_forward(u);
  for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
    EXPECT_EQ(u[i], tag_value(dm.global_node[i], 0));
  }
}

TEST(HaloExchange, ReplicatedMeshBroadcastsAndSumsIntoRankZero) {
  const Mesh global = unit_square_tri3(3);
  const DistributedMesh dm = common::replicated(global, MPI_COMM_WORLD);
  HaloExchange halo(dm.halo);
  std::vector<double> u(global.num_nodes(), rank() == 0 ? 7.5 : kNaN);
  halo.forward(u, 1);
  EXPECT_EQ(u, std::vector<double>(global.num_nodes(), 7.5));
  std::vector<double> ones(global.num_nodes(), 1.0);
  halo.reverse_sum(ones, 1);
  if (rank() == 0) {
    EXPECT_EQ(ones, std::vector<double>(global.num_nodes(), static_cast<double>(size())));
  }
}

// The fluid program runs on a communicator split from the world (MPMD coupling): everything must
// use the mesh's communicator, never MPI_COMM_WORLD.
TEST(HaloExchange, WorksOnASplitCommunicator) {
  MPI_Comm half = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, rank() % 2, rank(), &half);
  {
    const Mesh global = unit_square_tri3(6);
    const DistributedMesh dm = common::distribute(global, half);
    HaloExchange halo(dm.halo);
    std::vector<double> f = local_valence(dm, 1);
    halo.reverse_sum(f, 1);
    const std::vector<double> serial = valence(global);
    for (std::int32_t i = 0; i < dm.num_owned_nodes; ++i) {
      EXPECT_EQ(f[i], serial[dm.global_node[i]]);
    }
    const auto owned = all_gather(half, {dm.num_owned_nodes});
    std::int64_t total = 0;
    for (const std::int64_t n : owned) {
      total += n;
    }
    EXPECT_EQ(total, global.num_nodes());
  }
  MPI_Comm_free(&half);
}

TEST(HaloPattern, RefusesASelfOwnedGhostOnEveryRank) {
  const std::vector<std::int64_t> global{0, 1};
  const std::vector<int> owner{rank()};  // a ghost "owned" by its own rank
  try {
    common::make_halo_pattern(MPI_COMM_WORLD, 1, global, owner);
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("as its owner"), std::string::npos) << e.what();
  }
}

TEST(HaloPattern, RefusesAGhostItsOwnerDoesNotOwn) {
  if (size() == 1) {
    GTEST_SKIP() << "needs two ranks";
  }
  // Every rank owns global index 10 + rank; rank 1 also asks rank 0 for index 999.
  std::vector<std::int64_t> global{10 + rank()};
  std::vector<int> owner;
  if (rank() == 1) {
    global.push_back(999);
    owner.push_back(0);
  }
  try {
    common::make_halo_pattern(MPI_COMM_WORLD, 1, global, owner);
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("999"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not own"), std::string::npos) << e.what();
  }
}

TEST(HaloPattern, NeighboursAreSymmetric) {
  const DistributedMesh dm = common::distribute(unit_cube_tet4(3), MPI_COMM_WORLD);
  const std::vector<int> mine = dm.halo.neighbour_ranks();
  // r is my neighbour iff I am r's: compare the full adjacency matrix gathered on every rank.
  std::vector<std::int64_t> row(size(), 0);
  for (const int r : mine) {
    row[r] = 1;
  }
  const auto matrix = all_gather(MPI_COMM_WORLD, row);
  for (int a = 0; a < size(); ++a) {
    for (int b = 0; b < size(); ++b) {
      EXPECT_EQ(matrix[a * size() + b], matrix[b * size() + a]) << a << " " << b;
    }
    EXPECT_EQ(matrix[a * size() + a], 0);
  }
}

}  // namespace
}  // namespace fsi::test
