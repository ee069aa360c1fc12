// The pressure problem K_p Phi = b with outlet (Dirichlet) nodes eliminated, through both solvers:
// the solution of a right-hand side made from a known nodal field is that field, and the AMG-CG
// iteration count stays bounded under mesh refinement.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "fluid_test_meshes.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/pressure_system.hpp"

namespace fsi::fluid {
namespace {

double exact(const double* x) {
  return std::cos(1.3 * x[0]) * std::sin(2.1 * x[1] + 0.4) + x[0];
}

struct Outcome {
  double max_error = 0;
  int iterations = 0;
};

// Right side at the right boundary is an outlet: Phi = exact there; the other sides are walls.
Outcome solve(int n, PressureSolverType type, bool with_outlet) {
  const auto mesh = common::distribute(testing::rectangle_mesh(n, n), MPI_COMM_WORLD);
  common::HaloExchange halo(mesh.halo);
  const P1Operators ops(mesh.local, mesh.num_owned_cells);
  std::vector<BoundaryConditionSpec> specs;
  for (const char* tag : {"left", "bottom", "top", "right"}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = (with_outlet && std::string(tag) == "right") ? BoundaryType::traction_free
                                                           : BoundaryType::no_slip;
    specs.push_back(bc);
  }
  const BoundaryState bcs(mesh, specs, halo);
  const auto nl = static_cast<std::size_t>(mesh.num_local_nodes());
  std::vector<double> mass(nl, 0.0);
  ops.add_lumped_mass(mass);
  halo.reverse_sum(mass, 1);
  halo.forward(mass, 1);
  PressureSolverSettings settings;
  settings.type = type;
  settings.tolerance = 1e-12;
  PressureSystem system(mesh, ops, bcs, mass, halo, settings);

  std::vector<double> phi_exact(nl), rhs(nl, 0.0), phi(nl, 0.0);
  for (std::size_t a = 0; a < nl; ++a)
    phi_exact[a] = exact(mesh.local.node(static_cast<std::int32_t>(a)));
  ops.add_laplacian(phi_exact, rhs);  // b = K_p Phi_exact, this rank's cell contributions
  system.solve(rhs, phi_exact, phi);
  Outcome out;
  double shift = 0;  // without an outlet Phi is defined up to a constant (pinned node)
  if (!with_outlet) {
    double sums[2] = {0, 0};
    for (std::int32_t a = 0; a < mesh.num_owned_nodes; ++a) {
      sums[0] += mass[a] * (phi[a] - phi_exact[a]);
      sums[1] += mass[a];
    }
    common::global_sum_in_place(mesh.comm, sums);
    shift = sums[0] / sums[1];
  }
  for (std::size_t a = 0; a < nl; ++a) {
    out.max_error = std::max(out.max_error, std::abs(phi[a] - shift - phi_exact[a]));
  }
  out.max_error = common::global_max(mesh.comm, out.max_error);
  out.iterations = system.solver().stats().last_iterations;
  return out;
}

TEST(PressureSolvers, BothSolversRecoverTheDiscreteSolution) {
  for (bool outlet : {true, false}) {
    for (auto type : {PressureSolverType::direct, PressureSolverType::amg_cg}) {
      const Outcome o = solve(24, type, outlet);
      // Exact in exact arithmetic; the direct solve loses ~cond(K_p) eps ~ 1e-13, AMG-CG stops at
      // a relative residual of 1e-12 (error <= cond * 1e-12 ~ 1e-9 for h = 1/24).
      EXPECT_LT(o.max_error, 1e-8) << (outlet ? "outlet" : "pinned") << " "
                                   << (type == PressureSolverType::direct ? "direct" : "amg_cg");
    }
  }
}

TEST(PressureSolvers, AmgIterationsStayBoundedUnderRefinement) {
  std::vector<int> iterations;
  for (int n : {16, 32, 64, 128}) {
    iterations.push_back(solve(n, PressureSolverType::amg_cg, true).iterations);
    std::printf("h = 1/%d: %d AMG-CG iterations to 1e-12\n", n, iterations.back());
  }
  // Plain CG would need ~2x the iterations per halving of h; AMG keeps them nearly constant.
  EXPECT_LE(iterations.back(), iterations.front() + 6);
  EXPECT_GT(iterations.front(), 0);
}

}  // namespace
}  // namespace fsi::fluid
