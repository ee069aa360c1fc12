// The whole 3D force path of the immersed coupling, from a tet10 solid to a tet4 fluid: the
// solid's nodal forces f_A (internal and body forces of a deformed state), mapped to its coupling
// points (the nodes, or the quadrature points of its cells: solid/coupling_points.hpp), sent and
// spread to the fluid's nodes (Oks et al. 2022, eq. 52). Spreading is a partition of unity at each
// point and the quadrature map keeps sum_q F_q = sum_A f_A, so the fluid receives the solid's
// total force to round-off: checked here on 1 and 2 fluid ranks (the second cuts the solid).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "../solid/box_mesh.hpp"
#include "coupling_harness.hpp"
#include "fsi/solid/coupling_points.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::coupler::test {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double kBodyForce[3] = {1.5, -2.0, 0.75};  // m/s^2

struct SolidForces {
  std::vector<double> point_x;      // coupling point positions (3 each)
  std::vector<double> point_force;  // forces at the points (3 each)
  double nodal_total[3] = {0, 0, 0};
  double body_total[3] = {0, 0, 0};  // total mass times the body force
  double magnitude = 0;              // sum_A |f_A|_1: the size of the sums
};

// A tet10 box of the solid inside the fluid's unit cube, curved cells, in a deformed state d (a
// stretch, a shear and a smooth bend), its forces f = f_ext(d) - f_int(d): their sum is the body
// force on the total mass, as the internal forces cancel.
SolidForces solid_forces(solid::CouplingPointKind kind) {
  common::Mesh mesh = solid::testing::box_tet10(3, 2, 2, 0.5, 0.4, 0.3);
  solid::testing::perturb_interior(mesh, 0.1);
  for (std::size_t i = 0; i < mesh.x.size(); ++i) mesh.x[i] += 0.23 + 0.04 * (i % 3);
  solid::BoundaryConditions bc;
  for (int k = 0; k < 3; ++k) bc.body_force[k] = kBodyForce[k];
  const solid::Material material(solid::MaterialLaw::st_venant_kirchhoff,
                                 solid::LameParameters::from_young_poisson(1.4e6, 0.4, "test"));
  const solid::SolidModel model(mesh, material, 1000.0, bc, /*allow_floating=*/true);
  std::vector<double> d(model.num_dofs()), x(model.num_dofs());
  for (std::int32_t a = 0; a < model.num_nodes(); ++a) {
    const double* X = mesh.node(a);
    d[3 * a] = 0.05 * X[0] + 0.02 * X[1];
    d[3 * a + 1] = -0.03 * X[1] + 0.01 * std::sin(6 * X[0]);
    d[3 * a + 2] = 0.02 * std::cos(5 * X[1]) * X[2];
    for (int k = 0; k < 3; ++k) x[3 * a + k] = X[k] + d[3 * a + k];
  }
  std::vector<double> f_int(model.num_dofs()), f(model.num_dofs());
  model.internal_force(d, f_int);
  model.external_force(d, 1.0, f);
  SolidForces s;
  for (std::int32_t i = 0; i < model.num_dofs(); ++i) {
    f[i] -= f_int[i];
    s.nodal_total[i % 3] += f[i];
    s.magnitude += std::abs(f[i]);
  }
  for (int k = 0; k < 3; ++k) s.body_total[k] = model.total_mass() * kBodyForce[k];
  solid::CouplingPoints points(model, kind, 4);
  s.point_x.resize(static_cast<std::size_t>(points.num_points()) * 3);
  s.point_force.resize(s.point_x.size());
  points.positions(x, s.point_x);
  points.point_forces(f, s.point_force);
  return s;
}

void report(const char* quantity, const char* kind, double value) {
  if (world().rank == 0) {
    std::printf("[ measured ] %s (%s coupling, fluid %d, solid %d ranks): %.3g\n", quantity, kind,
                world().num_fluid, world().num_solid, value);
  }
}

void expect_total_force_reaches_the_fluid(solid::CouplingPointKind kind) {
  const char* name = solid::coupling_point_kind_name(kind);
  const SolidForces s = solid_forces(kind);  // on every rank: the harness sends it from the solid's
  RunOptions o;
  o.dim = 3;
  o.cells = 6;  // fluid cells of 1/6 m: the solid (0.5 x 0.4 x 0.3 m) spans 3 x 3 x 2 of them
  o.steps = 1;
  o.force = [&s](std::int64_t id, const double*, double* f) {
    for (int k = 0; k < 3; ++k) f[k] = s.point_force[3 * id + k];
  };
  const RunResult r = run_coupling(transport_settings(TransportKind::split), o, s.point_x);
  double point_total[3] = {0, 0, 0}, fluid_total[3] = {0, 0, 0};
  for (std::size_t i = 0; i < s.point_force.size(); ++i) point_total[i % 3] += s.point_force[i];
  for (std::size_t i = 0; i < r.fluid_force[0].size(); ++i)
    fluid_total[i % 3] += r.fluid_force[0][i];
  double worst_body = 0, worst_points = 0, worst_fluid = 0;
  for (int k = 0; k < 3; ++k) {
    worst_body = std::max(worst_body, std::abs(s.nodal_total[k] - s.body_total[k]));
    worst_points = std::max(worst_points, std::abs(point_total[k] - s.nodal_total[k]));
    worst_fluid = std::max(worst_fluid, std::abs(fluid_total[k] - s.nodal_total[k]));
  }
  const double unit = eps * s.magnitude;
  // Measured (2026-12-19, 1 and 2 fluid ranks): 0.18 (solid total against m b), 0 (nodes) and
  // 0.17 (quadrature points) for the points' total, 0.18-0.25 for the fluid's total, all in units
  // of eps sum |f|. Each bound is the 16 eps sum |f| of coupling_split_test.cpp: every sum here
  // re-adds the same terms (f_int cancelling node by node; each F_q split into 4 barycentric
  // parts that sum to F_q up to an ulp; the mass solve G = M^-1 f and its scaled interpolation,
  // whose total is sum_B M_AB G_B = f_A to the solve's rounding) in another order. A point's force
  // lost or counted twice is a whole |F_q|, of the order of sum |f| over the number of points
  // (175 nodes, 1008 quadrature points), far above it.
  EXPECT_LT(worst_body, 16 * unit) << name;
  EXPECT_LT(worst_points, 16 * unit) << name;
  EXPECT_LT(worst_fluid, 16 * unit) << name;
  report("solid total vs m b, / (eps sum |f|)", name, worst_body / unit);
  report("point total vs nodal total, / (eps sum |f|)", name, worst_points / unit);
  report("fluid total vs solid total, / (eps sum |f|)", name, worst_fluid / unit);
}

TEST(Spreading3D, NodalCouplingDeliversTheSolidsTotalForce) {
  expect_total_force_reaches_the_fluid(solid::CouplingPointKind::nodes);
}

TEST(Spreading3D, QuadratureCouplingDeliversTheSolidsTotalForce) {
  expect_total_force_reaches_the_fluid(solid::CouplingPointKind::quadrature);
}

}  // namespace
}  // namespace fsi::coupler::test
