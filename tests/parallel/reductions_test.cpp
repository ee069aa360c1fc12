// Global reductions: scalars, small arrays, owned-entry dot products and norms.
#include "fsi/common/reductions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::DistributedMesh;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}
int size() {
  return common::comm_size(MPI_COMM_WORLD);
}

TEST(Reductions, Scalars) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  EXPECT_EQ(common::global_sum(comm, rank() + 1.0), size() * (size() + 1) / 2.0);
  EXPECT_EQ(common::global_sum(comm, std::int64_t{rank()}),
            std::int64_t{size()} * (size() - 1) / 2);
  EXPECT_EQ(common::global_max(comm, -1.0 * rank()), 0.0);
  EXPECT_EQ(common::global_min(comm, -1.0 * rank()), -(size() - 1.0));
  EXPECT_EQ(common::global_max(comm, std::int64_t{rank()}), size() - 1);
  EXPECT_EQ(common::global_min(comm, std::int64_t{rank()} + 3), 3);
  // 32-bit counts: sums widen to 64 bits (no overflow), max/min keep the type.
  const std::int64_t big_sum = common::global_sum(comm, std::int32_t{2'000'000'000});
  EXPECT_EQ(big_sum, std::int64_t{2'000'000'000} * size());
  EXPECT_EQ(common::global_max(comm, rank()), size() - 1);
  EXPECT_EQ(common::global_min(comm, rank()), 0);
}

TEST(Reductions, SmallArraysInPlace) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  std::vector<double> sum{1.0, static_cast<double>(rank())};
  common::global_sum_in_place(comm, sum);
  EXPECT_EQ(sum, (std::vector<double>{1.0 * size(), size() * (size() - 1) / 2.0}));
  std::vector<double> max{static_cast<double>(rank()), -1.0 * rank()};
  common::global_max_in_place(comm, max);
  EXPECT_EQ(max, (std::vector<double>{size() - 1.0, 0.0}));
  std::vector<double> min{static_cast<double>(rank()), -1.0 * rank()};
  common::global_min_in_place(comm, min);
  EXPECT_EQ(min, (std::vector<double>{0.0, -(size() - 1.0)}));
}

// Owned values u = global index, ghosts poisoned: the owned-only reductions must equal the serial
// sums over 0..N-1 exactly (integer-valued doubles below 2^53 add exactly in any order).
TEST(Reductions, OwnedEntriesCountOnce) {
  const common::Mesh global = unit_cube_tet4(3);
  const DistributedMesh dm = common::distribute(global, MPI_COMM_WORLD);
  const int bs = 2;
  std::vector<double> u(static_cast<std::size_t>(dm.num_local_nodes()) * bs, 1e300);
  for (std::int32_t i = 0; i < dm.num_owned_nodes; ++i) {
    u[i * bs] = static_cast<double>(dm.global_node[i]);
    u[i * bs + 1] = -2.0 * static_cast<double>(dm.global_node[i]);
  }
  const double n = global.num_nodes();
  const double sum_g = n * (n - 1) / 2, sum_g2 = (n - 1) * n * (2 * n - 1) / 6;
  const MPI_Comm comm = MPI_COMM_WORLD;
  EXPECT_EQ(common::global_owned_sum(comm, u, dm.num_owned_nodes, bs), sum_g - 2 * sum_g);
  EXPECT_EQ(common::global_dot(comm, u, u, dm.num_owned_nodes, bs), 5 * sum_g2);
  EXPECT_EQ(common::global_norm(comm, u, dm.num_owned_nodes, bs), std::sqrt(5 * sum_g2));
  EXPECT_EQ(common::global_max_abs(comm, u, dm.num_owned_nodes, bs), 2 * (n - 1));
}

TEST(Reductions, MaxAbsReportsNaNOnEveryRank) {
  std::vector<double> u{1.0, -3.0, 2.0};
  if (rank() == size() - 1) {
    u[1] = std::numeric_limits<double>::quiet_NaN();
  }
  EXPECT_TRUE(std::isnan(common::global_max_abs(MPI_COMM_WORLD, u, 3, 1)));
  // A NaN past the owned entries (a ghost) is ignored.
  EXPECT_EQ(common::global_max_abs(MPI_COMM_WORLD, u, 1, 1), 1.0);
}

}  // namespace
}  // namespace fsi::test
