// FSI mode (Oks et al. 2022, Algorithm 1, lines 11-12): moving the nodes with a velocity field and
// reading the forces back. A bar stretched by a dead end traction to static equilibrium is reached
// again in FSI mode by advancing with the velocity d_static / (n dt); its forces f = f_ext - f_int
// then equal minus the static internal force, i.e. minus the nodal end loads.
#include <gtest/gtest.h>

#include <cmath>

#include "box_mesh.hpp"
#include "fsi/solid/fsi_solid.hpp"
#include "fsi/solid/static_solver.hpp"

namespace fsi::solid {
namespace {

const LameParameters kLame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");

TEST(SolidFsiMode, StretchedBarForceEqualsStaticInternalForce) {
  BoundaryConditions static_bc;
  static_bc.dirichlet.push_back({"left", {true, false, false}, {0, 0, 0}, "test"});
  static_bc.dirichlet.push_back({"bottom", {false, true, false}, {0, 0, 0}, "test"});
  static_bc.tractions.push_back({"right", {2e5, 0, 0}, "test"});
  const fsi::common::Mesh mesh = testing::box_tri6(6, 2, 1.0, 0.2);
  const Material material(MaterialLaw::neo_hookean, kLame);
  const SolidModel static_model(mesh, material, 1000.0, static_bc);
  std::vector<double> d_static(static_model.num_dofs(), 0.0);
  solve_static(static_model, {.steps = 2}, NewtonSettings{}, LinearSolverKind::cholmod, d_static);
  std::vector<double> f_int(static_model.num_dofs());
  static_model.internal_force(d_static, f_int);

  // FSI mode: the same supports, no loads (the fluid would bring them).
  BoundaryConditions fsi_bc;
  fsi_bc.dirichlet = static_bc.dirichlet;
  const SolidModel fsi_model(mesh, material, 1000.0, fsi_bc, /*allow_floating=*/true);
  FsiSolid solid(fsi_model);
  const int steps = 10;
  const double dt = 1e-3;
  std::vector<double> v(d_static.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = d_static[k] / (steps * dt);
  for (int n = 0; n < steps; ++n) solid.advance(v, dt);
  EXPECT_EQ(solid.steps(), steps);
  EXPECT_NEAR(solid.time(), steps * dt, 1e-15);

  // d accumulated from 10 increments equals d_static to round-off (1e-16 relative per step).
  double scale = 0.0, worst = 0.0, worst_load = 0.0;
  std::vector<double> f_load(d_static.size(), 0.0);
  static_model.external_force(d_static, 1.0, f_load);
  for (std::size_t k = 0; k < v.size(); ++k) scale = std::max(scale, std::abs(f_int[k]));
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (fsi_model.prescribed()[k]) {
      EXPECT_EQ(solid.forces()[k], 0.0);  // reactions are not forces on the fluid
      EXPECT_NEAR(solid.reaction_forces()[k], -f_int[k], 1e-9 * scale);
      continue;
    }
    worst = std::max(worst, std::abs(solid.forces()[k] + f_int[k]));
    worst_load = std::max(worst_load, std::abs(solid.forces()[k] + f_load[k]));
  }
  // Same state, same kernel: equal up to the round-off of the accumulated displacement.
  EXPECT_LT(worst, 1e-9 * scale);
  // Static equilibrium f_int = f_ext holds to the Newton tolerance (1e-9 of the first residual).
  EXPECT_LT(worst_load, 1e-8 * scale);
  EXPECT_NEAR(solid.elastic_energy(), static_model.strain_energy(d_static),
              1e-12 * static_model.strain_energy(d_static));
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_NEAR(solid.positions()[k], mesh.x[k] + d_static[k], 1e-14);
  }
}

TEST(SolidFsiMode, HeldNodesStayAndInversionKeepsTheLastGoodState) {
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  const fsi::common::Mesh mesh = testing::box_tri6(4, 1, 1.0, 0.25);
  const SolidModel model(mesh, Material(MaterialLaw::st_venant_kirchhoff, kLame), 1000.0, bc, true);
  FsiSolid solid(model);
  std::vector<double> v(model.num_dofs(), 0.1);  // uniform translation: held nodes must not move
  solid.advance(v, 0.01);
  for (const std::int32_t n : mesh.boundary_nodes("left")) {
    EXPECT_EQ(solid.displacement()[2 * n], 0.0);
    EXPECT_EQ(solid.displacement()[2 * n + 1], 0.0);
  }
  const std::vector<double> before(solid.displacement().begin(), solid.displacement().end());
  // Crush the bar: x-velocity -5 (x/L) m/s for 1 s maps x to -4x, an inverted configuration.
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) {
    v[2 * n] = -5.0 * mesh.x[2 * n];
    v[2 * n + 1] = 0.0;
  }
  try {
    solid.advance(v, 1.0);
    FAIL() << "expected an inverted element";
  } catch (const InvertedElementError& e) {
    EXPECT_NE(std::string(e.what()).find("is inverted: det F = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in the reference mesh box_tri6"), std::string::npos);
  }
  EXPECT_EQ(solid.steps(), 1);
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_EQ(solid.displacement()[k], before[k]);
}

TEST(SolidFsiMode, RefusesBadVelocities) {
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  const SolidModel model(testing::box_tri6(2, 1, 1.0, 0.25),
                         Material(MaterialLaw::neo_hookean, kLame), 1000.0, bc, true);
  FsiSolid solid(model);
  std::vector<double> short_v(3, 0.0);
  EXPECT_THROW(solid.advance(short_v, 0.01), fsi::common::Error);
  std::vector<double> v(model.num_dofs(), 0.0);
  v[7] = std::nan("");
  EXPECT_THROW(solid.advance(v, 0.01), fsi::common::Error);
  v[7] = 0.0;
  EXPECT_THROW(solid.advance(v, 0.0), fsi::common::Error);
}

}  // namespace
}  // namespace fsi::solid
