// Restart on a different rank count: arrays are stored in the global numbering, so a checkpoint
// written by k ranks is read by P ranks (and the reverse) with every value's bits unchanged. Each
// pair (k written, P read) runs inside one test job by splitting MPI_COMM_WORLD.
#include <gtest/gtest.h>

#include "checkpoint_test_utils.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::CheckpointLayout;
using common::CheckpointReader;
using common::CheckpointWriter;

/// The first k ranks of MPI_COMM_WORLD (MPI_COMM_NULL on the others).
MPI_Comm first_ranks(int k) {
  MPI_Comm sub = MPI_COMM_NULL;
  const int rank = common::comm_rank(MPI_COMM_WORLD);
  MPI_Comm_split(MPI_COMM_WORLD, rank < k ? 0 : MPI_UNDEFINED, rank, &sub);
  return sub;
}

void write_state(MPI_Comm comm, const common::Mesh& global, const std::filesystem::path& path) {
  const common::DistributedMesh mesh = common::distribute(global, comm);
  CheckpointWriter w(comm, path, {.program = "fluid"}, 5, 0.5);
  w.write("velocity", CheckpointLayout::nodes(mesh), field_for(mesh.global_node, global.dim),
          global.dim);
  w.write("cell_state", CheckpointLayout::cells(mesh),
          field_for(CheckpointLayout::cells(mesh).owned_global, 1), 1);
  w.commit();
}

/// Number of values (over comm) whose bits differ from the exact field after reading `path`.
std::int64_t read_and_compare(MPI_Comm comm, const common::Mesh& global,
                              const std::filesystem::path& path) {
  const common::DistributedMesh mesh = common::distribute(global, comm);
  const auto nodes = CheckpointLayout::nodes(mesh);
  const auto cells = CheckpointLayout::cells(mesh);
  const CheckpointReader r(comm, path, "fluid");
  std::vector<double> u(nodes.local_global.size() * global.dim), s(cells.local_global.size());
  r.read("velocity", nodes, u, global.dim);
  r.read("cell_state", cells, s, 1);
  std::int64_t differ = bit_differences(u, field_for(nodes.local_global, global.dim)) +
                        bit_differences(s, field_for(cells.local_global, 1));
  std::int64_t total = 0;
  MPI_Allreduce(&differ, &total, 1, MPI_INT64_T, MPI_SUM, comm);
  return total;
}

TEST(CheckpointRankCount, WrittenOnKRanksReadOnAllAndBack) {
  const int size = common::comm_size(MPI_COMM_WORLD);
  for (const bool three_d : {false, true}) {
    const common::Mesh global = three_d ? unit_cube_tet4(3) : unit_square_tri3(8);
    const auto dir = fresh_checkpoint_dir(three_d ? "ranks3d" : "ranks2d");
    for (int k = 1; k <= size; ++k) {
      const MPI_Comm sub = first_ranks(k);
      const auto by_k = dir / ("fluid_written_by_" + std::to_string(k) + ".h5");
      const auto by_all = dir / ("fluid_read_by_" + std::to_string(k) + ".h5");
      // k ranks write, all ranks read.
      if (sub != MPI_COMM_NULL) {
        write_state(sub, global, by_k);
      }
      EXPECT_EQ(read_and_compare(MPI_COMM_WORLD, global, by_k), 0)
          << "written on " << k << " rank(s), read on " << size;
      // All ranks write, k ranks read.
      write_state(MPI_COMM_WORLD, global, by_all);
      if (sub != MPI_COMM_NULL) {
        EXPECT_EQ(read_and_compare(sub, global, by_all), 0)
            << "written on " << size << " rank(s), read on " << k;
        MPI_Comm sub_copy = sub;
        MPI_Comm_free(&sub_copy);
      }
    }
  }
}

}  // namespace
}  // namespace fsi::test
