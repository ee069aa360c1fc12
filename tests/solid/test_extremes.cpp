// Stability at the extremes: a cantilever curled past 90 degrees by a follower pressure, nearly
// incompressible material (nu -> 0.499) and Young's moduli from 1e3 to 1e9 Pa. Each case either
// converges or stops with a clear diagnosis.
#include <gtest/gtest.h>

#include <cmath>

#include "box_mesh.hpp"
#include "fsi/solid/static_solver.hpp"

namespace fsi::solid {
namespace {

constexpr double kL = 1.0, kH = 0.05;

/// Angle (rad) of the tip face's direction, measured from its undeformed direction e_y, sign of a
/// clockwise (downward) rotation positive.
double tip_rotation(const SolidModel& model, std::span<const double> d) {
  const auto& pts = model.mesh().points;
  const std::int32_t lo = pts.at("corner_10"), hi = pts.at("corner_11");
  const double dx = (model.mesh().x[2 * hi] + d[2 * hi]) - (model.mesh().x[2 * lo] + d[2 * lo]);
  const double dy =
      (model.mesh().x[2 * hi + 1] + d[2 * hi + 1]) - (model.mesh().x[2 * lo + 1] + d[2 * lo + 1]);
  // e_y -> 0; e_x (tip face turned a quarter clockwise) -> pi/2; in [0, 2 pi) for a curl.
  const double angle = std::atan2(dx, dy);
  return angle < 0.0 ? angle + 2.0 * M_PI : angle;
}

/// Tip rotation of a cantilever under a follower pressure on its top face. Linear theory: a
/// follower load q normal to the beam turns its tip by q L^3 / (6 E' I); q = 1.5 E' H^3 / L^3 asks
/// for 1.5 rad (86 degrees); the follower load keeps bending it past 90 degrees, where a dead load
/// would stop: this exercises the follower load stiffness at finite rotations.
double curl_cantilever(int nx, int ny) {
  const LameParameters lame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");
  const double E_plane = lame.young() / (1.0 - lame.poisson() * lame.poisson());
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  bc.pressures.push_back({"top", 1.5 * E_plane * std::pow(kH / kL, 3), "test"});
  const SolidModel model(testing::box_tri6(nx, ny, kL, kH),
                         Material(MaterialLaw::neo_hookean, lame), 1000.0, bc);
  std::vector<double> d(model.num_dofs(), 0.0);
  const StaticReport report =
      solve_static(model, {.steps = 20}, NewtonSettings{}, LinearSolverKind::umfpack, d);
  const double angle = tip_rotation(model, d);
  EXPECT_GT(angle, M_PI / 2) << "tip rotation " << angle * 180 / M_PI << " degrees";
  EXPECT_LE(report.newton_iterations, 20 * 8);  // a few iterations per load step
  return angle;
}

TEST(SolidExtremes, CantileverCurledPastNinetyDegreesByAFollowerPressure) {
  // The curled state is the discrete solution, not a Newton accident: twice finer, the same angle
  // to within a degree.
  const double coarse = curl_cantilever(40, 2);
  const double fine = curl_cantilever(80, 4);
  ::testing::Test::RecordProperty("tip_rotation_deg_40x2", std::to_string(coarse * 180 / M_PI));
  ::testing::Test::RecordProperty("tip_rotation_deg_80x4", std::to_string(fine * 180 / M_PI));
  EXPECT_NEAR(coarse, fine, M_PI / 180);
}

/// Tip deflection of the cantilever under a uniform dead load q per unit length, times E'/(q L^4):
/// Euler-Bernoulli gives 12/8 (L/H)^3 whatever nu.
double normalised_deflection(double poisson, int nx, int ny) {
  const LameParameters lame = LameParameters::from_young_poisson(1e6, poisson, "test");
  const double E_plane = lame.young() / (1.0 - poisson * poisson);
  const double q = 1e-5 * E_plane * kH;  // small: the linear regime, deflection ~ 0.1 % of L
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  bc.tractions.push_back({"top", {0, -q, 0}, "test"});
  const SolidModel model(testing::box_tri6(nx, ny, kL, kH),
                         Material(MaterialLaw::neo_hookean, lame), 1000.0, bc);
  std::vector<double> d(model.num_dofs(), 0.0);
  solve_static(model, {.steps = 1}, NewtonSettings{}, LinearSolverKind::cholmod, d);
  const std::int32_t tip = model.mesh().points.at("corner_11");
  return -d[2 * tip + 1] * E_plane / (q * std::pow(kL, 4)) / (1.5 * std::pow(kL / kH, 3));
}

TEST(SolidExtremes, NearlyIncompressibleBendingConvergesAndLocksOnlyMildly) {
  // Quadratic triangles do not lock in bending the way linear ones do, but at nu -> 1/2 their
  // discrete divergence constraint still stiffens a coarse mesh (docs/solid.md: locking and
  // options). Normalised tip deflections (1 = Euler-Bernoulli) of a 1 x 0.05 cantilever, measured
  // 2026-12-14: nu = 0.3 on 20 x 2: 0.996; nu = 0.499 on 20 x 2: 0.921, on 40 x 4: 0.971.
  const double compressible = normalised_deflection(0.3, 20, 2);
  const double nearly_incompressible = normalised_deflection(0.499, 20, 2);
  const double refined = normalised_deflection(0.499, 40, 4);
  ::testing::Test::RecordProperty("deflection_nu_0.3", std::to_string(compressible));
  ::testing::Test::RecordProperty("deflection_nu_0.499", std::to_string(nearly_incompressible));
  ::testing::Test::RecordProperty("deflection_nu_0.499_refined", std::to_string(refined));
  // Beam theory plus a shear correction of order (H/L)^2: within 1 % for nu = 0.3.
  EXPECT_NEAR(compressible, 1.0, 0.01);
  // nu = 0.499 converges and is stiffer on the coarse mesh (locking), by per cents, not orders ...
  EXPECT_GT(nearly_incompressible, 0.85);
  EXPECT_LT(nearly_incompressible, compressible - 0.02);
  // ... and refinement removes it: twice finer, less than half the error.
  EXPECT_LT(1.0 - refined, 0.5 * (1.0 - nearly_incompressible));
}

TEST(SolidExtremes, YoungModulusFromOneKilopascalToOneGigapascal) {
  // The same flag under gravity (Turek-Hron CSM: rho = 1000, g = 2) from very soft to very stiff.
  // Tolerances scale with mu L^(dim-1) and L, so the stiff cases converge as easily as the soft
  // ones; at E = 1e3 Pa gravity folds the flag far beyond a bend (linear theory: a deflection of
  // 20 lengths), which must converge or stop with the load factor reached.
  for (const double young : {1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9}) {
    BoundaryConditions bc;
    bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
    bc.body_force = {0.0, -2.0, 0.0};
    const SolidModel model(testing::box_tri6(20, 2, 0.35, 0.02),
                           Material(MaterialLaw::st_venant_kirchhoff,
                                    LameParameters::from_young_poisson(young, 0.4, "test")),
                           1000.0, bc);
    std::vector<double> d(model.num_dofs(), 0.0);
    const std::int32_t tip = model.mesh().points.at("corner_11");
    try {
      const StaticReport r = solve_static(model, {.steps = 10, .max_cuts = 6}, NewtonSettings{},
                                          LinearSolverKind::cholmod, d);
      // Linear theory tip deflection scales as 1/E: check it for the small-deflection cases.
      if (young >= 1e7) {
        const double E_plane = young / (1.0 - 0.16);
        const double q = 1000.0 * 2.0 * 0.02;
        const double linear = q * std::pow(0.35, 4) / (8.0 * E_plane * std::pow(0.02, 3) / 12.0);
        EXPECT_NEAR(-d[2 * tip + 1], linear, 0.02 * linear) << "E = " << young;
      }
      EXPECT_LE(r.newton_iterations, 10 * 10) << "E = " << young;
      RecordProperty("E_" + std::to_string(static_cast<long>(young)), "converged");
    } catch (const fsi::common::Error& e) {
      // Allowed only for the softest flag, and the message must say how far the load got.
      EXPECT_LE(young, 1e4) << e.what();
      EXPECT_NE(std::string(e.what()).find("static solve stopped at load factor"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace fsi::solid
