// Newton-Raphson on the consistent tangent converges quadratically on a large-deflection bending
// case; load stepping cuts a failing step and recovers.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "box_mesh.hpp"
#include "fsi/solid/static_solver.hpp"

namespace fsi::solid {
namespace {

const LameParameters kLame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");

SolidModel bent_cantilever(MaterialLaw law, double tip_traction) {
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  bc.tractions.push_back({"right", {0.0, tip_traction, 0.0}, "test"});
  return SolidModel(testing::box_tri6(16, 2, 1.0, 0.1), Material(law, kLame), 1000.0, bc);
}

void expect_quadratic(MaterialLaw law) {
  // Tip load P = 100 N/m: linear theory P L^3 / (3 E' I) = 24 % of the length, in one step.
  const SolidModel model = bent_cantilever(law, -1000.0);
  std::vector<double> d(model.num_dofs(), 0.0);
  const NewtonSettings newton;  // defaults: |r| <= 1e-9 |r_0|, |du| <= 1e-10 L
  NewtonReport last;
  solve_static(model, {.steps = 1, .max_cuts = 0}, newton, LinearSolverKind::cholmod, d,
               [&](int, double, std::span<const double>, const NewtonReport& r) { last = r; });
  ASSERT_TRUE(last.converged);
  // The increments measure the error (e_k ~ |du_k+1|). The order log(du_k/du_k-1) /
  // log(du_k-1/du_k-2) is taken where all three are in the asymptotic range (below 1e-3 of the
  // first increment) and above round-off (1e-13 of the length): a consistent tangent gives ~2,
  // an inconsistent one ~1.
  const std::vector<double>& du = last.increment_norms;
  for (std::size_t k = 0; k < du.size(); ++k) {
    std::ostringstream value;
    value << du[k];
    ::testing::Test::RecordProperty("increment_" + std::to_string(k), value.str());
  }
  int checked = 0;
  for (std::size_t k = 2; k < du.size(); ++k) {
    if (du[k - 2] > 1e-3 * du[0] || du[k] < 1e-13 * model.length_scale()) {
      continue;
    }
    const double order = std::log(du[k] / du[k - 1]) / std::log(du[k - 1] / du[k - 2]);
    EXPECT_GT(order, 1.8) << "increment " << k << " of " << material_law_name(law);
    ++checked;
  }
  EXPECT_GE(checked, 1) << "no increments in the asymptotic range";
  EXPECT_LE(last.residual_norms.back(), 1e-9 * last.residual_norms.front());
  const std::int32_t tip = model.mesh().points.at("corner_11");
  EXPECT_LT(d[2 * tip + 1], -0.12);  // a large deflection indeed
  EXPECT_LT(d[2 * tip], -0.01);      // with a visible shortening (geometric nonlinearity)
}

TEST(SolidNewton, QuadraticConvergenceOnBendingStVK) {
  expect_quadratic(MaterialLaw::st_venant_kirchhoff);
}
TEST(SolidNewton, QuadraticConvergenceOnBendingNeoHookean) {
  expect_quadratic(MaterialLaw::neo_hookean);
}

TEST(SolidNewton, LoadStepCutsRecoverFromAFailedStep) {
  // Too large a step for 4 iterations: the solver halves it until it converges, then reaches the
  // full load; the result matches a run with many small steps.
  const SolidModel model = bent_cantilever(MaterialLaw::st_venant_kirchhoff, -6000.0);
  NewtonSettings tight;
  tight.max_iterations = 4;
  std::vector<double> cut(model.num_dofs(), 0.0), fine(model.num_dofs(), 0.0);
  const StaticReport report =
      solve_static(model, {.steps = 1, .max_cuts = 8}, tight, LinearSolverKind::cholmod, cut);
  EXPECT_GT(report.cuts, 0);
  solve_static(model, {.steps = 40}, NewtonSettings{}, LinearSolverKind::cholmod, fine);
  double diff = 0.0;
  for (std::size_t k = 0; k < cut.size(); ++k) diff = std::max(diff, std::abs(cut[k] - fine[k]));
  EXPECT_LT(diff, 1e-8);  // the same equilibrium, to the Newton tolerances
}

TEST(SolidNewton, ExhaustedCutsStopWithTheLastLoadFactor) {
  const SolidModel model = bent_cantilever(MaterialLaw::st_venant_kirchhoff, -6000.0);
  NewtonSettings hopeless;
  hopeless.max_iterations = 1;
  std::vector<double> d(model.num_dofs(), 0.0);
  try {
    solve_static(model, {.steps = 1, .max_cuts = 2}, hopeless, LinearSolverKind::cholmod, d);
    FAIL() << "expected an error";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("static solve stopped at load factor"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("after 2 halvings"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fsi::solid
