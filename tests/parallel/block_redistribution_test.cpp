// Block redistribution: gather owned node values to rank 0 in global order and scatter them back;
// balanced contiguous blocks; refusal of incomplete or overlapping ownership.
#include "fsi/common/block_redistribution.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::BlockLayout;
using common::BlockRedistribution;
using common::DistributedMesh;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}
int size() {
  return common::comm_size(MPI_COMM_WORLD);
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double tag_value(std::int64_t global, int component) {
  return 3.0 * global - 0.5 * component;
}

TEST(BlockRedistribution, RootGatherAndScatterRoundTrip) {
  const common::Mesh global = to_quadratic(unit_square_tri3(5));
  const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
  const BlockRedistribution to_root = common::root_gather(dm);
  const int bs = 2;
  ASSERT_EQ(to_root.num_block_entries(), rank() == 0 ? global.num_nodes() : 0);
  ASSERT_EQ(to_root.num_owned(), dm.num_owned_nodes);

  std::vector<double> local(static_cast<std::size_t>(dm.num_local_nodes()) * bs, kNaN);
  for (std::int32_t i = 0; i < dm.num_owned_nodes; ++i) {
    for (int k = 0; k < bs; ++k) {
      local[i * bs + k] = tag_value(dm.global_node[i], k);
    }
  }
  std::vector<double> on_root(static_cast<std::size_t>(to_root.num_block_entries()) * bs);
  to_root.to_blocks(local, bs, on_root);
  for (std::int64_t g = 0; g < to_root.num_block_entries(); ++g) {
    for (int k = 0; k < bs; ++k) {
      EXPECT_EQ(on_root[g * bs + k], tag_value(g, k)) << "global " << g;
      on_root[g * bs + k] *= -1.0;  // what a solve on rank 0 would do: new values
    }
  }
  to_root.from_blocks(on_root, bs, local);
  for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
    if (i < dm.num_owned_nodes) {
      EXPECT_EQ(local[i * bs + 1], -tag_value(dm.global_node[i], 1));
    } else {
      EXPECT_TRUE(std::isnan(local[i * bs])) << "ghosts are not written by from_blocks";
    }
  }
}

TEST(BlockRedistribution, BalancedBlocksAreContiguousAndInGlobalOrder) {
  const common::Mesh global = unit_cube_tet4(3);
  const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
  const std::int64_t n = global.num_nodes();
  const BlockRedistribution blocks(MPI_COMM_WORLD, dm.owned_global_nodes(), n,
                                   BlockLayout::balanced);
  EXPECT_EQ(blocks.block_begin(), n * rank() / size());
  EXPECT_EQ(blocks.num_block_entries(), n * (rank() + 1) / size() - n * rank() / size());
  std::vector<std::int64_t> owned(dm.global_node.begin(),
                                  dm.global_node.begin() + dm.num_owned_nodes);
  std::vector<std::int64_t> block(static_cast<std::size_t>(blocks.num_block_entries()));
  blocks.to_blocks(std::span<const std::int64_t>(owned), 1, block);
  for (std::int64_t k = 0; k < blocks.num_block_entries(); ++k) {
    EXPECT_EQ(block[k], blocks.block_begin() + k);
  }
}

TEST(BlockRedistribution, MoreRanksThanEntriesLeavesEmptyBlocks) {
  // One entry in total, owned by the last rank.
  std::vector<std::int64_t> owned;
  if (rank() == size() - 1) {
    owned.push_back(0);
  }
  const BlockRedistribution blocks(MPI_COMM_WORLD, owned, 1, BlockLayout::balanced);
  EXPECT_EQ(blocks.num_block_entries(), rank() == size() - 1 ? 1 : 0);
  std::vector<double> value{42.0};
  std::vector<double> block(static_cast<std::size_t>(blocks.num_block_entries()));
  blocks.to_blocks(std::span<const double>(value.data(), owned.size()), 1, block);
  if (!block.empty()) {
    EXPECT_EQ(block[0], 42.0);
  }
}

void expect_error_containing(const std::vector<std::int64_t>& owned, std::int64_t num_global,
                             const std::string& text) {
  try {
    BlockRedistribution(MPI_COMM_WORLD, owned, num_global, BlockLayout::all_on_root);
    ADD_FAILURE() << "expected fsi::common::Error containing '" << text << "'";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(BlockRedistribution, RefusesIndicesOwnedTwiceMissingOrOutOfRange) {
  expect_error_containing({0, 0}, 1, "global index 0 is owned by " + std::to_string(2 * size()));
  // Rank r owns r: index `size` is owned by nobody.
  expect_error_containing({rank()}, size() + 1,
                          "global index " + std::to_string(size()) + " is owned by 0 ranks");
  expect_error_containing({-1}, 4, "outside [0, 4)");
}

}  // namespace
}  // namespace fsi::test
