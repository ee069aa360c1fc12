// The parabolic inlet profile next to slip walls: in a box whose inlet (x = 0) meets no-slip walls
// at y = 0 and y = ly and slip walls at z = 0 and z = lz (a slab of a 2D channel), the parabola
// spans y only and the inflow is the same on every z plane, as the 2D channel's; with no-slip
// walls on all four sides it spans both axes (a duct).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "fluid_test_meshes.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/fluid/boundary_state.hpp"

namespace fsi::fluid {
namespace {

constexpr double kLy = 0.8, kLz = 0.6, kPeak = 2.0;

/// The largest |u_x - expected(y, z)| over the inlet's nodes that no wall took, for the box with
/// the given condition on its z faces (all ranks).
double worst_inlet_deviation(BoundaryType z_faces, bool parabola_in_z) {
  const auto mesh = common::distribute(testing::box_mesh(3, 4, 5, 2.0, kLy, kLz), MPI_COMM_WORLD);
  common::HaloExchange halo(mesh.halo);
  std::vector<BoundaryConditionSpec> specs;
  for (auto [tag, type] :
       {std::pair{"bottom", BoundaryType::no_slip}, std::pair{"top", BoundaryType::no_slip},
        std::pair{"front", z_faces}, std::pair{"back", z_faces},
        std::pair{"right", BoundaryType::traction_free}}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = type;
    specs.push_back(bc);
  }
  BoundaryConditionSpec inlet;
  inlet.tag = "left";
  inlet.type = BoundaryType::velocity;
  inlet.profile = VelocityProfile::parabolic;
  inlet.amplitude = TimeFunction::constant(kPeak);
  specs.push_back(inlet);
  const BoundaryState bcs(mesh, specs, halo);
  std::vector<double> u(static_cast<std::size_t>(3 * mesh.num_local_nodes()), 0.0);
  bcs.apply_velocity(0.0, u);
  double worst = 0;
  for (std::int32_t a = 0; a < mesh.num_local_nodes(); ++a) {
    const double* x = mesh.local.node(a);
    auto on_plane = [](double v, double plane) { return std::abs(v - plane) < 1e-12; };
    if (!on_plane(x[0], 0.0) || on_plane(x[1], 0.0) || on_plane(x[1], kLy))
      continue;  // off the inlet, or on its no-slip rim
    if (parabola_in_z && (on_plane(x[2], 0.0) || on_plane(x[2], kLz)))
      continue;  // the duct's no-slip rim
    double expected = kPeak * 4 * (x[1] / kLy) * (1 - x[1] / kLy);
    if (parabola_in_z)
      expected *= 4 * (x[2] / kLz) * (1 - x[2] / kLz);
    worst = std::max(worst, std::abs(u[3 * a] - expected));
  }
  return common::global_max(mesh.comm, worst);
}

TEST(ParabolicInlet, SpansOnlyTheAxesWhoseRimIsNoSlip) {
  // The profile is evaluated in closed form at the nodes: exact to a few ulps of the peak.
  const double slab = worst_inlet_deviation(BoundaryType::slip, false);
  const double duct = worst_inlet_deviation(BoundaryType::no_slip, true);
  std::printf(
      "[ measured ] inlet profile, largest deviation: slab (slip z faces) %.3g m/s, duct "
      "%.3g m/s\n",
      slab, duct);
  EXPECT_LT(slab, 1e-14);
  EXPECT_LT(duct, 1e-14);
}

}  // namespace
}  // namespace fsi::fluid
