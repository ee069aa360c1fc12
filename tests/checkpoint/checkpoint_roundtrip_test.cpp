// Write a checkpoint of a distributed mesh's fields and read it back on the same ranks: every
// owned and ghost value comes back with the same bits; scalars, strings and identity too.
#include <gtest/gtest.h>

#include "checkpoint_test_utils.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/reductions.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::CheckpointLayout;
using common::CheckpointReader;
using common::CheckpointWriter;

TEST(CheckpointRoundTrip, NodeAndCellArraysComeBackBitExact) {
  for (const bool three_d : {false, true}) {
    const common::Mesh global = three_d ? unit_cube_tet4(3) : unit_square_tri3(7);
    const common::DistributedMesh mesh = common::distribute(global, MPI_COMM_WORLD);
    const auto nodes = CheckpointLayout::nodes(mesh);
    const auto cells = CheckpointLayout::cells(mesh);
    const int dim = global.dim;
    const auto dir = fresh_checkpoint_dir(three_d ? "roundtrip3d" : "roundtrip2d");
    {
      CheckpointWriter w(MPI_COMM_WORLD, dir / "fluid_00000010.h5", {.program = "fluid"}, 10, 0.25);
      w.write("velocity", nodes, field_for(mesh.global_node, dim), dim);
      w.write("pressure", nodes, field_for(mesh.global_node, 1), 1);
      w.write("cell_state", cells, field_for(cells.owned_global, 2), 2);
      w.write("node_ids", nodes, ints_for(mesh.global_node, 3), 3);
      w.commit();
    }
    const CheckpointReader r(MPI_COMM_WORLD, dir / "fluid_00000010.h5", "fluid");
    EXPECT_EQ(r.step(), 10);
    EXPECT_EQ(r.time(), 0.25);
    std::vector<double> u(mesh.global_node.size() * dim), p(mesh.global_node.size());
    std::vector<double> s(cells.local_global.size() * 2);
    std::vector<std::int64_t> ids(mesh.global_node.size() * 3);
    r.read("velocity", nodes, u, dim);
    r.read("pressure", nodes, p, 1);
    r.read("cell_state", cells, s, 2);
    r.read("node_ids", nodes, ids, 3);
    // Ghosts are read from the file too (local_global covers them): compare all local entries.
    EXPECT_EQ(bit_differences(u, field_for(mesh.global_node, dim)), 0);
    EXPECT_EQ(bit_differences(p, field_for(mesh.global_node, 1)), 0);
    EXPECT_EQ(bit_differences(s, field_for(cells.local_global, 2)), 0);
    EXPECT_EQ(ids, ints_for(mesh.global_node, 3));
    if (common::comm_size(MPI_COMM_WORLD) > 1) {
      // The test is only meaningful for ghosts if this partition has some somewhere.
      EXPECT_GT(common::global_sum(MPI_COMM_WORLD, mesh.num_ghost_nodes()), 0);
    }
  }
}

TEST(CheckpointRoundTrip, ScalarsStringsAndIdentity) {
  const auto dir = fresh_checkpoint_dir("scalars");
  const auto path = dir / "solid_00000003.h5";
  {
    CheckpointWriter w(
        MPI_COMM_WORLD, path,
        {.program = "solid", .config_hash = "sha256:abc", .protocol_version = "fsi-coupling 3"}, 3,
        1.0 / 3.0);
    w.set_scalar("dt", 1e-4 / 3.0);
    w.set_scalar("newton_iterations", std::int64_t{-7});
    w.set_scalar("huge", std::int64_t{1} << 62);
    w.set_string("scheme", "rk3-heun");
    w.set_string("empty", "");
    w.commit();
  }
  const CheckpointReader r(MPI_COMM_WORLD, path, "solid");
  EXPECT_EQ(r.identity().program, "solid");
  EXPECT_EQ(r.identity().config_hash, "sha256:abc");
  EXPECT_EQ(r.identity().protocol_version, "fsi-coupling 3");
  EXPECT_EQ(r.step(), 3);
  EXPECT_EQ(r.time(), 1.0 / 3.0);
  EXPECT_EQ(r.scalar_double("dt"), 1e-4 / 3.0);
  EXPECT_EQ(r.scalar_int("newton_iterations"), -7);
  EXPECT_EQ(r.scalar_int("huge"), std::int64_t{1} << 62);
  EXPECT_EQ(r.text("scheme"), "rk3-heun");
  EXPECT_EQ(r.text("empty"), "");
  EXPECT_NO_THROW(r.require_int("huge", std::int64_t{1} << 62, "huge count"));
  EXPECT_FALSE(r.has_array("anything"));
}

TEST(CheckpointRoundTrip, ReplicatedArrayIsReadWholeOnEveryRank) {
  // The solid's state and small coupler arrays: rank 0 writes, every rank reads all entries.
  const auto dir = fresh_checkpoint_dir("replicated");
  const auto layout = CheckpointLayout::replicated(MPI_COMM_WORLD, 11);
  const auto all = layout.local_global;
  {
    CheckpointWriter w(MPI_COMM_WORLD, dir / "solid_00000001.h5", {.program = "solid"}, 1, 0.0);
    // Only rank 0's values are written: the other ranks pass theirs, which must be ignored.
    std::vector<double> mine = field_for(all, 4);
    if (common::comm_rank(MPI_COMM_WORLD) != 0) {
      for (double& v : mine) v = -1.0;
    }
    w.write("displacement", layout, mine, 4);
    w.commit();
  }
  const CheckpointReader r(MPI_COMM_WORLD, dir / "solid_00000001.h5", "solid");
  std::vector<double> back(all.size() * 4);
  r.read("displacement", layout, back, 4);
  EXPECT_EQ(bit_differences(back, field_for(all, 4)), 0);
}

TEST(CheckpointRoundTrip, EmptyArrayAndRanksWithoutEntries) {
  // Fewer entries than ranks: some ranks own nothing and read nothing, which must not hang.
  const auto dir = fresh_checkpoint_dir("tiny");
  const int rank = common::comm_rank(MPI_COMM_WORLD);
  CheckpointLayout one;
  one.num_global = 1;
  if (rank == 0) {
    one.owned_global = {0};
  }
  one.local_global = one.owned_global;
  const CheckpointLayout none = CheckpointLayout::replicated(MPI_COMM_WORLD, 0);
  {
    CheckpointWriter w(MPI_COMM_WORLD, dir / "fluid_00000000.h5", {.program = "fluid"}, 0, 0.0);
    w.write("one", one, std::vector<double>(rank == 0 ? 1 : 0, 42.0), 1);
    w.write("none", none, std::vector<double>{}, 3);
    w.commit();
  }
  const CheckpointReader r(MPI_COMM_WORLD, dir / "fluid_00000000.h5", "fluid");
  std::vector<double> back(one.local_global.size());
  r.read("one", one, back, 1);
  if (rank == 0) {
    EXPECT_EQ(back.at(0), 42.0);
  }
  std::vector<double> nothing;
  EXPECT_NO_THROW(r.read("none", none, nothing, 3));
}

}  // namespace
}  // namespace fsi::test
