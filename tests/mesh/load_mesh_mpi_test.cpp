// load_mesh over a communicator: rank 0 meshes, every rank reads the same mesh, and a meshing
// error reaches every rank as the same Error (no rank left waiting).
#include <gtest/gtest.h>
#include <mpi.h>

#include "fsi/common/gmsh_mesher.hpp"
#include "mesh_test_support.hpp"

namespace {

using namespace fsi::common;

int world_size() {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

MeshSpec square_spec(const std::string& name) {
  MeshSpec spec;
  spec.file = fsi::mesh_test::data_dir() / "unit_square.geo";
  spec.order = 2;
  // One directory per rank count, so that np1 and np2 running at once do not share files; rank 0
  // empties it, then everyone waits.
  const std::string dir = name + ".np" + std::to_string(world_size());
  spec.output_dir = fsi::mesh_test::output_path(dir);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    fsi::mesh_test::output_dir(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  return spec;
}

TEST(LoadMeshMpi, EveryRankGetsTheSameMesh) {
  const Mesh m = load_mesh(square_spec("load_mpi"), MPI_COMM_WORLD);
  EXPECT_EQ(m.cell_type, CellType::tri6);
  long long counts[2] = {m.num_nodes(), m.num_cells()};
  long long min_counts[2], max_counts[2];
  MPI_Allreduce(counts, min_counts, 2, MPI_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(counts, max_counts, 2, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(min_counts[0], max_counts[0]);
  EXPECT_EQ(min_counts[1], max_counts[1]);
  EXPECT_GT(m.num_cells(), 0);
}

TEST(LoadMeshMpi, MeshingErrorReachesEveryRank) {
  MeshSpec spec = square_spec("load_mpi_error");
  spec.parameters = {{"not_a_parameter", 1.0}};
  fsi::mesh_test::expect_error([&] { load_mesh(spec, MPI_COMM_WORLD); },
                               {"unit_square.geo", "parameter 'not_a_parameter'"});
}

}  // namespace
