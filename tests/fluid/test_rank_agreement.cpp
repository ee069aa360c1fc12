// The same run on 1, 2 and 4 ranks agrees: a channel with a parabolic inflow, no-slip walls and a
// traction-free outlet, 100 steps. Each rank count runs the distributed solver and, on rank 0, the
// serial solver (MPI_COMM_SELF) on the same mesh; the velocities are compared in global node order.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "fluid_test_meshes.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/fluid/fluid_quantities.hpp"
#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {
namespace {

FluidConfig channel_config(PressureSolverType solver, int dim) {
  FluidConfig c;
  c.source = "channel";
  c.fluid.density = 2.0;
  c.fluid.kinematic_viscosity = 0.01;
  BoundaryConditionSpec inlet;
  inlet.tag = "left";
  inlet.type = BoundaryType::velocity;
  inlet.profile = VelocityProfile::parabolic;
  inlet.amplitude = TimeFunction::constant(1.0).with_ramp({Ramp::Kind::cosine, 0.05});
  c.boundary_conditions.push_back(inlet);
  for (auto [tag, type] :
       {std::pair{"bottom", BoundaryType::no_slip}, std::pair{"top", BoundaryType::no_slip},
        std::pair{"right", BoundaryType::traction_free}}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = type;
    c.boundary_conditions.push_back(bc);
  }
  if (dim == 3) {  // symmetry planes in z: slip (meets the no-slip walls at edges: no-slip wins)
    for (const char* tag : {"front", "back"}) {
      BoundaryConditionSpec bc;
      bc.tag = tag;
      bc.type = BoundaryType::slip;
      c.boundary_conditions.push_back(bc);
    }
  }
  c.time.tableau = named_tableau("ssp_rk3");
  c.pressure.type = solver;
  c.pressure.tolerance = 1e-13;  // tight: the comparison is to 1e-10
  c.quantities.forces.push_back({"walls", {"bottom", "top"}, 1.0, 0.5, {}, {}});
  return c;
}

struct Result {
  std::vector<double> velocity;  // global node order (rank 0 only)
  double drag = 0;
};

Result run(const common::Mesh& global, MPI_Comm comm, PressureSolverType type) {
  const common::DistributedMesh mesh = common::distribute(global, comm);
  FluidSolver solver(mesh, channel_config(type, global.dim));
  FluidQuantities quantities(solver, solver.config().quantities);
  for (int s = 0; s < 100; ++s) solver.step(2e-3);
  Result r;
  r.drag = quantities.record(solver)[2];  // columns: time, dt, drag, ...
  // Gather the owned velocities to rank 0 in global order.
  const int d = global.dim, size = common::comm_size(comm);
  std::vector<double> mine;
  for (std::int32_t a = 0; a < mesh.num_owned_nodes; ++a) {
    mine.push_back(static_cast<double>(mesh.global_node[a]));
    for (int k = 0; k < d; ++k) mine.push_back(solver.velocity()[d * a + k]);
  }
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(size), displs(size, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int k = 1; k < size; ++k) displs[k] = displs[k - 1] + counts[k - 1];
  std::vector<double> all(static_cast<std::size_t>(displs.back() + counts.back()));
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, comm);
  if (common::comm_rank(comm) == 0) {
    r.velocity.assign(static_cast<std::size_t>(global.num_nodes() * d), 0.0);
    for (std::size_t q = 0; q < all.size(); q += d + 1) {
      const auto node = static_cast<std::size_t>(all[q]);
      for (int k = 0; k < d; ++k) r.velocity[d * node + k] = all[q + 1 + k];
    }
  }
  return r;
}

void expect_agreement(const common::Mesh& global, PressureSolverType type) {
  const Result parallel = run(global, MPI_COMM_WORLD, type);
  if (common::comm_rank(MPI_COMM_WORLD) != 0)
    return;
  const Result serial = run(global, MPI_COMM_SELF, type);
  double diff = 0, norm = 0;
  for (std::size_t q = 0; q < serial.velocity.size(); ++q) {
    diff = std::max(diff, std::abs(parallel.velocity[q] - serial.velocity[q]));
    norm = std::max(norm, std::abs(serial.velocity[q]));
  }
  std::printf("%d rank(s), %s: max |u_np - u_1| / max |u_1| = %.3e after 100 steps\n",
              common::comm_size(MPI_COMM_WORLD),
              type == PressureSolverType::direct ? "direct" : "amg_cg", diff / norm);
  // Only summation order differs between rank counts; 1e-10 relative leaves room for summation
  // order only.
  EXPECT_LT(diff / norm, 1e-10) << "max |u_np - u_1| / max |u_1|";
  EXPECT_NEAR(parallel.drag, serial.drag, 1e-10 * std::abs(serial.drag));
  EXPECT_GT(norm, 0.5);  // the flow did develop
}

TEST(RankAgreement, DirectSolver2D) {
  expect_agreement(testing::rectangle_mesh(24, 8, 3.0, 1.0), PressureSolverType::direct);
}

TEST(RankAgreement, AmgCgSolver2D) {
  expect_agreement(testing::rectangle_mesh(24, 8, 3.0, 1.0), PressureSolverType::amg_cg);
}

TEST(RankAgreement, DirectSolver3D) {
  expect_agreement(testing::box_mesh(9, 3, 3, 3.0, 1.0, 1.0), PressureSolverType::direct);
}

}  // namespace
}  // namespace fsi::fluid
