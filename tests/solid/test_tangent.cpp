// The assembled consistent tangent (material + geometric + follower-pressure load stiffness)
// against central differences of the assembled residual, for both materials in 2D and 3D.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "box_mesh.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {
namespace {

BoundaryConditions clamped_left_with_loads(bool pressure) {
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  bc.body_force = {0.3, -2.0, 0.5};
  bc.tractions.push_back({"right", {1e4, -3e4, 2e4}, "test"});
  if (pressure) {
    bc.pressures.push_back({"top", 5e4, "test"});
  }
  return bc;
}

/// A smooth, finite, non-symmetric displacement field (strains ~ 10 %).
std::vector<double> sample_displacement(const SolidModel& model) {
  const auto& X = model.mesh().x;
  const int dim = model.dim();
  std::vector<double> d(model.num_dofs());
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) {
    const double* x = &X[dim * n];
    for (int k = 0; k < dim; ++k) {
      d[dim * n + k] = 0.1 * x[0] * std::sin(1.0 + 2.0 * k + 3.0 * x[1] + (dim == 3 ? x[2] : 0.0)) +
                       0.05 * x[1] * x[0] * (k + 1);
    }
  }
  model.apply_prescribed(1.0, d);
  return d;
}

void check_tangent(const fsi::common::Mesh& mesh, MaterialLaw law, bool pressure) {
  const Material material(law, LameParameters::from_young_poisson(1.4e6, 0.4, "test"));
  const SolidModel model(mesh, material, 1000.0, clamped_left_with_loads(pressure));
  const std::vector<double> d = sample_displacement(model);
  const std::int32_t n = model.num_dofs();
  SparseMatrix K = model.make_matrix();
  std::vector<double> r(n), rp(n), rm(n);
  const double load_factor = 0.7;
  model.residual(d, load_factor, r, &K);
  const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
  const double scale = Kd.cwiseAbs().maxCoeff();
  // Central differences: truncation ~ h^2 |r'''|, round-off ~ eps |r| / h; h = 1e-6 L balances
  // both near 1e-9 of the largest entry, so 1e-6 of it is a safe bound.
  const double h = 1e-6 * model.length_scale();
  double worst = 0.0;
  for (std::int32_t j = 0; j < n; ++j) {
    if (model.prescribed()[j]) {
      continue;
    }
    std::vector<double> dp = d, dm = d;
    dp[j] += h;
    dm[j] -= h;
    model.residual(dp, load_factor, rp, nullptr);
    model.residual(dm, load_factor, rm, nullptr);
    for (std::int32_t i = 0; i < n; ++i) {
      const double fd = (rp[i] - rm[i]) / (2 * h);
      worst = std::max(worst, std::abs(fd - Kd(i, j)));
    }
  }
  EXPECT_LT(worst, 1e-6 * scale) << material_law_name(law) << " dim " << mesh.dim
                                 << (pressure ? " with follower pressure" : "");
  // Prescribed rows and columns are the identity.
  for (std::int32_t j = 0; j < n; ++j) {
    if (model.prescribed()[j]) {
      EXPECT_EQ(Kd(j, j), 1.0);
      EXPECT_EQ(Kd.col(j).cwiseAbs().sum(), 1.0);
      EXPECT_EQ(Kd.row(j).cwiseAbs().sum(), 1.0);
      EXPECT_EQ(r[j], 0.0);
    }
  }
  if (!pressure) {  // dead loads: the tangent is symmetric to round-off
    EXPECT_LT((Kd - Kd.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
}

TEST(SolidTangent, StVenantKirchhoff2D) {
  auto mesh = testing::box_tri6(3, 2, 1.0, 0.5);
  testing::perturb_interior(mesh, 0.1);
  check_tangent(mesh, MaterialLaw::st_venant_kirchhoff, false);
}
TEST(SolidTangent, NeoHookean2D) {
  auto mesh = testing::box_tri6(3, 2, 1.0, 0.5);
  testing::perturb_interior(mesh, 0.1);
  check_tangent(mesh, MaterialLaw::neo_hookean, false);
}
TEST(SolidTangent, StVenantKirchhoff3D) {
  check_tangent(testing::box_tet10(2, 1, 1, 1.0, 0.5, 0.4), MaterialLaw::st_venant_kirchhoff,
                false);
}
TEST(SolidTangent, NeoHookean3D) {
  check_tangent(testing::box_tet10(2, 1, 1, 1.0, 0.5, 0.4), MaterialLaw::neo_hookean, false);
}
TEST(SolidTangent, FollowerPressureLoadStiffness2D) {
  check_tangent(testing::box_tri6(3, 2, 1.0, 0.5), MaterialLaw::neo_hookean, true);
}
TEST(SolidTangent, FollowerPressureLoadStiffness3D) {
  check_tangent(testing::box_tet10(2, 1, 1, 1.0, 0.5, 0.4), MaterialLaw::st_venant_kirchhoff, true);
}

TEST(SolidTangent, InternalForceIsGradientOfStrainEnergy) {
  // f_int = dPsi/dd (Oks et al. 2022, eq. 39 from eq. 34): central differences of the energy.
  for (const MaterialLaw law : {MaterialLaw::st_venant_kirchhoff, MaterialLaw::neo_hookean}) {
    const Material material(law, LameParameters::from_young_poisson(1.4e6, 0.4, "test"));
    const SolidModel model(testing::box_tet10(1, 1, 1, 1.0, 0.5, 0.4), material, 1000.0,
                           clamped_left_with_loads(false));
    const std::vector<double> d = sample_displacement(model);
    std::vector<double> f(model.num_dofs());
    model.internal_force(d, f);
    const double h = 1e-6 * model.length_scale();
    double scale = 0.0, worst = 0.0;
    for (std::int32_t j = 0; j < model.num_dofs(); ++j) {
      std::vector<double> dp = d, dm = d;
      dp[j] += h;
      dm[j] -= h;
      const double fd = (model.strain_energy(dp) - model.strain_energy(dm)) / (2 * h);
      worst = std::max(worst, std::abs(fd - f[j]));
      scale = std::max(scale, std::abs(f[j]));
    }
    EXPECT_LT(worst, 1e-6 * scale) << material_law_name(law);
  }
}

}  // namespace
}  // namespace fsi::solid
