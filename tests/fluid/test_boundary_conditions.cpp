// Boundary conditions bound to a mesh: flow-rate scaling (the flux of the P1 interpolant is Q(t)
// exactly), parabolic peaks, ramps, slip, and a pressure-driven channel against Poiseuille's law.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numbers>

#include "fluid_test_meshes.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/fluid/boundary_state.hpp"
#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {
namespace {

// Flux of u through the facets of `tag` (outward normal), summed over ranks.
double flux(const common::DistributedMesh& mesh, const std::string& tag,
            std::span<const double> u) {
  const common::Mesh& m = mesh.local;
  const int d = m.dim, id = m.boundary_tag(tag);
  double q = 0;
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    if (m.facet_tag[f] != id)
      continue;
    const std::int32_t* v = m.facet(f);
    // Axis-aligned test meshes: |facet| and the normal from the facet's extent.
    double measure = 1, mean_un = 0;
    std::vector<double> lo(d, 1e300), hi(d, -1e300);
    for (int a = 0; a < d; ++a) {
      for (int k = 0; k < d; ++k) {
        lo[k] = std::min(lo[k], m.node(v[a])[k]);
        hi[k] = std::max(hi[k], m.node(v[a])[k]);
      }
    }
    int normal_axis = 0;
    for (int k = 0; k < d; ++k) {
      if (hi[k] - lo[k] < 1e-12)
        normal_axis = k;
    }
    for (int k = 0; k < d; ++k) {
      if (k != normal_axis)
        measure *= hi[k] - lo[k];
    }
    if (d == 3)
      measure *= 0.5;  // the boundary squares are split in two triangles
    const double sign = lo[normal_axis] < 1e-12 ? -1.0 : 1.0;  // x = 0 faces point to -x
    for (int a = 0; a < d; ++a) mean_un += sign * u[d * v[a] + normal_axis] / d;
    q += measure * mean_un;
  }
  return common::global_sum(mesh.comm, q);
}

std::vector<BoundaryConditionSpec> walls_except(const std::string& tag, int dim) {
  std::vector<BoundaryConditionSpec> specs;
  std::vector<std::string> tags = {"left", "right", "bottom", "top"};
  if (dim == 3)
    tags.insert(tags.end(), {"front", "back"});
  for (const auto& t : tags) {
    if (t == tag)
      continue;
    BoundaryConditionSpec bc;
    bc.tag = t;
    bc.type = t == "right" ? BoundaryType::traction_free : BoundaryType::no_slip;
    specs.push_back(bc);
  }
  return specs;
}

TEST(BoundaryConditions, FlowRateIsTheFluxOfTheInterpolant) {
  const std::vector<common::Mesh> meshes = {testing::rectangle_mesh(6, 7, 2.0, 0.8),
                                            testing::box_mesh(3, 4, 5, 2.0, 0.8, 0.6)};
  for (const auto& global : meshes) {
    const auto mesh = common::distribute(global, MPI_COMM_WORLD);
    common::HaloExchange halo(mesh.halo);
    for (auto profile : {VelocityProfile::uniform, VelocityProfile::parabolic}) {
      auto specs = walls_except("left", global.dim);
      BoundaryConditionSpec inlet;
      inlet.tag = "left";
      inlet.type = BoundaryType::velocity;
      inlet.profile = profile;
      inlet.amplitude_kind = VelocityAmplitude::flow_rate;
      inlet.amplitude = TimeFunction::table({0.0, 1.0}, {0.0, 0.3}, false, "test");
      specs.push_back(inlet);
      const BoundaryState bcs(mesh, specs, halo);
      std::vector<double> u(static_cast<std::size_t>(mesh.num_local_nodes() * global.dim), 0.0);
      bcs.apply_velocity(0.5, u);  // Q(0.5) = 0.15 into the domain
      // Exact for P1 data (facet means of linear functions); the walls' no-slip wins at the
      // inlet's edge nodes, and the scaling accounts for that.
      EXPECT_NEAR(flux(mesh, "left", u), -0.15, 1e-14) << global.source;
    }
  }
}

TEST(BoundaryConditions, ParabolicPeakRampAndDirection) {
  const auto mesh = common::distribute(testing::rectangle_mesh(4, 4, 1.0, 1.0), MPI_COMM_WORLD);
  common::HaloExchange halo(mesh.halo);
  auto specs = walls_except("left", 2);
  BoundaryConditionSpec inlet;
  inlet.tag = "left";
  inlet.type = BoundaryType::velocity;
  inlet.profile = VelocityProfile::parabolic;
  inlet.amplitude = TimeFunction::constant(2.0).with_ramp({Ramp::Kind::cosine, 2.0});
  specs.push_back(inlet);
  const BoundaryState bcs(mesh, specs, halo);
  std::vector<double> u(static_cast<std::size_t>(2 * mesh.num_local_nodes()), 0.0);
  bcs.apply_velocity(0.5, u);
  const double ramp = 0.5 * (1 - std::cos(std::numbers::pi * 0.5 / 2.0));
  for (std::int32_t a = 0; a < mesh.num_local_nodes(); ++a) {
    const double* x = mesh.local.node(a);
    if (x[0] != 0.0)
      continue;
    // Inward normal of x = 0 is +x; the peak 2 m/s at y = 0.5.
    EXPECT_NEAR(u[2 * a], 2.0 * ramp * 4 * x[1] * (1 - x[1]), 1e-14);
    EXPECT_EQ(u[2 * a + 1], 0.0);
  }
  EXPECT_NEAR(bcs.max_boundary_speed(), 2.0, 1e-14);
}

TEST(BoundaryConditions, SlipRemovesTheNormalComponentOnly) {
  const auto mesh = common::distribute(testing::box_mesh(3, 3, 3), MPI_COMM_WORLD);
  common::HaloExchange halo(mesh.halo);
  std::vector<BoundaryConditionSpec> specs;
  for (const char* tag : {"left", "right", "bottom", "top", "front", "back"}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = std::string(tag) == "right" ? BoundaryType::traction_free : BoundaryType::slip;
    specs.push_back(bc);
  }
  const BoundaryState bcs(mesh, specs, halo);
  std::vector<double> u(static_cast<std::size_t>(3 * mesh.num_local_nodes()), 1.0);
  bcs.apply_slip(u);
  for (std::int32_t a = 0; a < mesh.num_local_nodes(); ++a) {
    const double* x = mesh.local.node(a);
    for (int k = 0; k < 3; ++k) {
      const bool on_slip_plane = (k == 0 && x[0] == 0.0) || (k > 0 && (x[k] == 0.0 || x[k] == 1.0));
      // Normal components vanish on every slip plane the node lies on (edges: two, corners: three).
      EXPECT_NEAR(u[3 * a + k], on_slip_plane ? 0.0 : 1.0, 1e-14) << "node " << a << " axis " << k;
    }
  }
}

TEST(BoundaryConditions, PressureDrivenChannelApproachesPoiseuille) {
  // Channel [0, 2] x [0, 1], p = 1 Pa at x = 0, 0 at x = 2, no-slip walls, rho = 1, nu = 1:
  // u_max = (dp / L) H^2 / (8 rho nu) = 0.0625 m/s on the centre line.
  const auto mesh = common::distribute(testing::rectangle_mesh(16, 8, 2.0, 1.0), MPI_COMM_WORLD);
  FluidConfig c;
  c.source = "pressure channel";
  c.fluid.kinematic_viscosity = 1.0;
  for (auto [tag, type] :
       {std::pair{"bottom", BoundaryType::no_slip}, std::pair{"top", BoundaryType::no_slip},
        std::pair{"left", BoundaryType::pressure},
        std::pair{"right", BoundaryType::traction_free}}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = type;
    bc.amplitude = TimeFunction::constant(type == BoundaryType::pressure ? 1.0 : 0.0);
    c.boundary_conditions.push_back(bc);
  }
  c.time.tableau = named_tableau("ssp_rk3");
  FluidSolver solver(mesh, c);
  while (solver.time() < 2.0) solver.step(0.8 * solver.stable_step_for_speed(0.1).combined);
  double u_centre = 0;
  for (std::int32_t a = 0; a < mesh.num_owned_nodes; ++a) {
    const double* x = mesh.local.node(a);
    if (std::abs(x[0] - 1.0) < 1e-12 && std::abs(x[1] - 0.5) < 1e-12)
      u_centre = solver.velocity()[2 * a];
  }
  u_centre = common::global_sum(mesh.comm, u_centre);
  // P1 on 8 cells across the channel: a few per cent (measured below 2 %).
  EXPECT_NEAR(u_centre, 0.0625, 0.03 * 0.0625);
}

}  // namespace
}  // namespace fsi::fluid
