// Coupling-only tests in one MPI job split into a fluid and a solid group: fake fluid fields and
// fake solid forces, no physics. Every TEST_P body runs over the three transports (intercomm by
// split, MPI port, TCP socket); ctest runs the binary on 1-4 fluid ranks and 1-2 solid ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "coupling_harness.hpp"
#include "fsi/common/box_mesh.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"

namespace fsi::coupler::test {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Pseudo-random points strictly inside [0,1]^dim plus points on the box boundary.
std::vector<double> scattered_points(int dim, int count, double margin = 0.0) {
  std::vector<double> x;
  std::uint64_t state = 88172645463325252ULL;
  auto next = [&] {  // xorshift64: reproducible on every rank
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < dim; ++k) x.push_back(margin + (1 - 2 * margin) * next());
  }
  return x;
}

// Every vertex, edge midpoint and facet centroid of the box mesh with `cells` per direction:
// dyadic coordinates (cells a power of two), exactly on the shared entities.
std::vector<double> mesh_entity_points(int dim, int cells) {
  std::vector<double> x;
  const int n = 6 * cells;  // lattice of 1/(6 cells): contains midpoints (1/2) and centroids (1/3)
  // Vertices and edge midpoints lie on the 1/(2 cells) lattice; facet centroids of the Kuhn
  // simplices on the 1/(3 cells) lattice. Take both lattices; points off the entities are fine too.
  for (const int step : {3, 2}) {
    const int m = n / step;
    if (dim == 2) {
      for (int j = 0; j <= m; ++j) {
        for (int i = 0; i <= m; ++i) {
          x.push_back(static_cast<double>(i) / m);
          x.push_back(static_cast<double>(j) / m);
        }
      }
    } else {
      for (int k = 0; k <= m; k += 1) {
        for (int j = 0; j <= m; ++j) {
          for (int i = 0; i <= m; ++i) {
            x.push_back(static_cast<double>(i) / m);
            x.push_back(static_cast<double>(j) / m);
            x.push_back(static_cast<double>(k) / m);
          }
        }
      }
    }
  }
  return x;
}

// The solid side of a test: ids interleaved over the solid ranks.
std::vector<std::int64_t> solid_ids(std::int64_t n) {
  std::vector<std::int64_t> ids;
  for (std::int64_t id = world().rank - world().num_fluid; id < n; id += world().num_solid) {
    ids.push_back(id);
  }
  return ids;
}

// Measured figures for docs/validation.md: printed by world rank 0 (the worst over the run is the
// largest value printed for a quantity).
void report(const char* quantity, int dim, double value) {
  if (world().rank == 0) {
    std::printf("[ measured ] %s%s: %.3g (fluid %d, solid %d ranks)\n", quantity,
                dim == 2 ? " 2D" : (dim == 3 ? " 3D" : ""), value, world().num_fluid,
                world().num_solid);
  }
}

class Coupling : public testing::TestWithParam<TransportKind> {
 protected:
  TransportSettings transport(double timeout = 30.0) const {
    return transport_settings(GetParam(), timeout);
  }
};

std::string transport_name(const testing::TestParamInfo<TransportKind>& info) {
  std::string name = transport_kind_name(info.param);
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Transports, Coupling,
                         testing::Values(TransportKind::split, TransportKind::mpi_port,
                                         TransportKind::socket),
                         transport_name);

void expect_linear_field_exact(const RunResult& r, int dim, const RunOptions& o) {
  for (std::size_t step = 0; step < r.interpolated.size(); ++step) {
    const auto& x = r.positions[step];
    double worst = 0;
    for (std::size_t a = 0; a < x.size() / dim; ++a) {
      double u[3];
      linear_velocity(dim, &x[a * dim], static_cast<int>(step), u);
      for (int k = 0; k < dim; ++k) {
        worst = std::max(worst, std::abs(r.interpolated[step][a * dim + k] - u[k]));
      }
    }
    // P1 reproduces linear fields exactly; round-off in barycentric coordinates and the sum of
    // dim+1 terms of size |u| <= 4 costs a few ulps.
    EXPECT_LE(worst, 64 * eps) << "step " << step << " of " << o.steps;
    report("linear field, max |u~ - u(x)| / eps", dim, worst / eps);
  }
}

TEST_P(Coupling, InterpolatesLinearFieldExactly2D) {
  RunOptions o;
  o.dim = 2;
  o.steps = 4;
  o.dt = 0.01;  // nodes move across cells and partitions (|u| < 2): exercises the cached walk
  const auto x = scattered_points(2, 300, 0.1);
  expect_linear_field_exact(run_coupling(transport(), o, x), 2, o);
}

TEST_P(Coupling, InterpolatesLinearFieldExactly3D) {
  RunOptions o;
  o.dim = 3;
  o.cells = 4;
  o.steps = 3;
  o.dt = 0.01;  // |u| < 3: the nodes stay inside the margin
  const auto x = scattered_points(3, 200, 0.1);
  expect_linear_field_exact(run_coupling(transport(), o, x), 3, o);
}

void expect_adjointness(const RunResult& r) {
  for (std::size_t step = 0; step < r.ju_f.size(); ++step) {
    // <J u, f> = <u, J^T f>: the same products N_b(x_A) u_b . f_A summed in two orders, so they
    // agree to round-off relative to sum_A |u~_A| |f_A|.
    EXPECT_NEAR(r.ju_f[step], r.u_jtf[step], 64 * eps * r.scale[step]) << "step " << step;
    report("adjoint, |<Ju,f> - <u,J^T f>| / (eps sum |u~||f|)", 0,
           std::abs(r.ju_f[step] - r.u_jtf[step]) / (eps * r.scale[step]));
  }
}

RunOptions conservation_options(int dim) {
  RunOptions o;
  o.dim = dim;
  o.cells = dim == 2 ? 8 : 4;
  o.steps = 2;
  // A velocity that is not linear, so that the adjoint identity is not trivially exact.
  o.velocity = [dim](const double* x, int step, double* u) {
    for (int k = 0; k < dim; ++k) u[k] = std::sin(3 * x[0] + 2 * k + step) * std::cos(5 * x[1]);
  };
  return o;
}

TEST_P(Coupling, SpreadingConservesTotalForceAndIsTheAdjoint) {
  for (const int dim : {2, 3}) {
    const RunOptions o = conservation_options(dim);
    const auto x = scattered_points(dim, 150);
    const RunResult r = run_coupling(transport(), o, x);
    for (int step = 0; step < o.steps; ++step) {
      std::vector<double> solid_total(dim, 0.0), fluid_total(dim, 0.0);
      double magnitude = 0;
      for (std::size_t a = 0; a < x.size() / dim; ++a) {
        double f[3];
        // The default force of the harness at the positions actually sent.
        for (int k = 0; k < dim; ++k) {
          f[k] = std::sin(1.3 * static_cast<double>(a) + 0.7 * k) +
                 0.25 * r.positions[step][a * dim + k];
          solid_total[k] += f[k];
          magnitude += std::abs(f[k]);
        }
      }
      for (std::size_t b = 0; b < r.fluid_force[step].size() / dim; ++b) {
        for (int k = 0; k < dim; ++k) fluid_total[k] += r.fluid_force[step][b * dim + k];
      }
      for (int k = 0; k < dim; ++k) {
        // Each f_A is split into dim+1 parts summing to f_A up to an ulp, then everything is
        // re-added in another order: round-off of the order of eps times the sum of |f|.
        EXPECT_NEAR(fluid_total[k], solid_total[k], 16 * eps * magnitude)
            << "dim " << dim << " step " << step << " component " << k;
        report("total force, |sum F - sum f| / (eps sum |f|)", dim,
               std::abs(fluid_total[k] - solid_total[k]) / (eps * magnitude));
      }
    }
    expect_adjointness(r);
  }
}

TEST_P(Coupling, NodesOnVerticesEdgesAndFacetsAreOwnedOnce) {
  for (const int dim : {2, 3}) {
    RunOptions o;
    o.dim = dim;
    o.cells = dim == 2 ? 8 : 2;
    const auto x = mesh_entity_points(dim, o.cells);
    const RunResult r = run_coupling(transport(), o, x);
    const auto wrong =
        std::count_if(r.owner_count.begin(), r.owner_count.end(), [](int c) { return c != 1; });
    EXPECT_EQ(wrong, 0) << "dim " << dim << ": solid nodes not owned by exactly one fluid rank";
    expect_linear_field_exact(r, dim, o);
  }
}

TEST_P(Coupling, NodeOutsideTheMeshStopsBothSides) {
  RunOptions o;
  std::vector<double> x = scattered_points(2, 20);
  x[2 * 7] = 1.5;  // node 7 at (1.5, y)
  x[2 * 7 + 1] = 0.25;
  const std::string error = error_text([&] { run_coupling(transport(), o, x); });
  EXPECT_NE(error.find("solid node 7 at (1.5, 0.25)"), std::string::npos) << error;
  EXPECT_NE(error.find("outside the fluid mesh"), std::string::npos) << error;
  if (world().side == Side::solid) {
    EXPECT_NE(error.find("the fluid program stopped the coupling"), std::string::npos) << error;
  }
}

TEST_P(Coupling, NearestPolicyTakesNodesJustOutside) {
  RunOptions o;
  o.fluid.location.outside = OutsidePolicy::nearest;
  o.fluid.location.outside_distance = 1e-3;
  std::vector<double> x = scattered_points(2, 20);
  x[2 * 3] = 1.0 + 5e-4;  // half the allowed distance beyond the right edge
  x[2 * 3 + 1] = 0.3;
  x[2 * 4] = 0.6;
  x[2 * 4 + 1] = -2e-4;  // below the bottom edge
  const RunResult r = run_coupling(transport(), o, x);
  EXPECT_EQ(std::count(r.owner_count.begin(), r.owner_count.end(), 1),
            static_cast<long>(r.owner_count.size()));
  // The nodes take the velocity of the nearest point of the mesh (the linear field there).
  const double clamped[2][2] = {{1.0, 0.3}, {0.6, 0.0}};
  for (int i = 0; i < 2; ++i) {
    double u[2];
    linear_velocity(2, clamped[i], 0, u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(r.interpolated[0][2 * (3 + i) + k], u[k], 64 * eps) << "node " << 3 + i;
    }
  }
  // With a node too far out, the policy still refuses.
  x[2 * 3] = 1.1;
  const std::string error = error_text([&] { run_coupling(transport(), o, x); });
  EXPECT_NE(error.find("no cell within outside_distance"), std::string::npos) << error;
}

TEST_P(Coupling, HandshakeMismatchesAreReportedOnBothSides) {
  const auto x = scattered_points(2, 10);
  {
    RunOptions o;
    o.fluid.shared.set("dt", 1e-5);
    o.solid.shared.set("dt", 2e-5);
    o.solid.shared.set("t_end", 1.0);
    const std::string error = error_text([&] { run_coupling(transport(), o, x); });
    EXPECT_NE(error.find("shared setting 'dt': fluid 1e-05, solid 2e-05"), std::string::npos)
        << error;
    EXPECT_NE(error.find("shared setting 't_end': fluid (not set), solid 1"), std::string::npos)
        << error;
  }
  {
    RunOptions o;
    o.fluid.expected_solid_nodes = 11;
    const std::string error = error_text([&] { run_coupling(transport(), o, x); });
    EXPECT_NE(error.find("solid node count: fluid expects 11, solid has 10"), std::string::npos)
        << error;
  }
  {
    // Dimension: a 3D solid against the 2D fluid mesh. Needs both sides to disagree on dim, so
    // the solid side runs its own constructor with dim 3.
    const auto me = connect(transport());
    const std::string error = error_text([&] {
      if (world().side == Side::fluid) {
        const auto global = fsi::common::box_mesh({.dim = 2, .cells = {4, 4, 1}});
        const auto mesh = common::distribute(global, me->comm());
        FluidCoupling coupling(*me, mesh, FluidCouplingSettings{});
      } else {
        SolidCoupling coupling(*me, 3, solid_ids(6), SolidCouplingSettings{});
      }
    });
    EXPECT_NE(error.find("dimension: fluid 2, solid 3"), std::string::npos) << error;
  }
}

TEST_P(Coupling, PartnerAbortStopsTheOtherSideWithItsReason) {
  const auto me = connect(transport());
  const std::string error = error_text([&] {
    if (world().side == Side::fluid) {
      const auto global = fsi::common::box_mesh({.dim = 2, .cells = {4, 4, 1}});
      const auto mesh = common::distribute(global, me->comm());
      FluidCoupling coupling(*me, mesh, FluidCouplingSettings{});
      coupling.receive();  // the solid aborts instead of sending step 0
    } else {
      SolidCoupling coupling(*me, 2, solid_ids(6), SolidCouplingSettings{});
      me->abort_partner("solid: Newton did not converge at t = 0.1");
      FSI_FAIL("solid stopped");
    }
  });
  if (world().side == Side::fluid) {
    EXPECT_NE(error.find("the solid program stopped the coupling"), std::string::npos) << error;
    EXPECT_NE(error.find("Newton did not converge at t = 0.1"), std::string::npos) << error;
  }
}

TEST_P(Coupling, SilentPartnerIsATimeoutNotAHang) {
  const auto global = fsi::common::box_mesh({.dim = 2, .cells = {4, 4, 1}});
  const std::vector<std::int64_t> ids =
      world().side == Side::solid ? solid_ids(6) : std::vector<std::int64_t>{};
  const std::vector<double> x(ids.size() * 2, 0.5), f(ids.size() * 2, 1.0);
  std::vector<double> u(ids.size() * 2);
  {
    // The solid connects, then never sends step 0: the fluid times out and says what it awaited.
    const auto me = connect(transport(1.0));
    const std::string error = error_text([&] {
      if (world().side == Side::fluid) {
        const auto mesh = common::distribute(global, me->comm());
        FluidCoupling coupling(*me, mesh, FluidCouplingSettings{});
        coupling.receive();
      } else {
        SolidCoupling coupling(*me, 2, ids, SolidCouplingSettings{});
      }
    });
    if (world().side == Side::fluid) {
      EXPECT_NE(error.find("timed out after 1 s waiting for the positions and forces of step 0"),
                std::string::npos)
          << error;
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  {
    // The fluid receives step 0 and never answers: the solid times out.
    const auto me = connect(transport(1.0));
    const std::string error = error_text([&] {
      if (world().side == Side::fluid) {
        const auto mesh = common::distribute(global, me->comm());
        FluidCoupling coupling(*me, mesh, FluidCouplingSettings{});
        coupling.receive();
      } else {
        SolidCoupling coupling(*me, 2, ids, SolidCouplingSettings{});
        coupling.send(x, f);
        coupling.receive_velocities(u);
      }
    });
    if (world().side == Side::solid) {
      EXPECT_NE(error.find("timed out after 1 s waiting for the velocities of step 0 from fluid"),
                std::string::npos)
          << error;
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
}

}  // namespace
}  // namespace fsi::coupler::test
