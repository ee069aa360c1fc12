// Observed order of convergence in space of the 3D fluid (P1 on tetrahedra): the Ethier–Steinman
// flow (Ethier & Steinman 1994), an exact unsteady solution of the 3D Navier–Stokes equations
// without forcing,
//   u = -a [e^{a x} sin(a y + d z) + e^{a z} cos(a x + d y)] e^{-nu d^2 t}   (v, w: cyclic in
//   x -> y -> z), a Beltrami flow (vorticity parallel to u, so the convection is a gradient that
//   the pressure balances), with the exact velocity as time-dependent Dirichlet data on the whole
// boundary of the unit cube, cut into 6 n^3 Kuhn tetrahedra. The discrete velocity after a fixed
// time is compared with the exact one; P1 velocity: L2 error O(h^2), as on triangles
// (test_convergence.cpp, the Taylor–Green vortex).
#include <gtest/gtest.h>
#include <mpi.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid_test_meshes.hpp"
#include "fsi/common/basis.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/quadrature.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {
namespace {

// The parameters of Ethier & Steinman 1994 (a = pi/4, d = pi/2); nu gives a decay of 1 % over the
// run, so the flow is neither steady nor gone.
constexpr double kA = std::numbers::pi / 4, kD = std::numbers::pi / 2;

void ethier_steinman_velocity(double nu, double t, const double* x, double* u) {
  const double decay = -kA * std::exp(-nu * kD * kD * t);
  for (int k = 0; k < 3; ++k) {
    const double xk = x[k], xl = x[(k + 1) % 3], xm = x[(k + 2) % 3];
    u[k] = decay * (std::exp(kA * xk) * std::sin(kA * xl + kD * xm) +
                    std::exp(kA * xm) * std::cos(kA * xk + kD * xl));
  }
}

FluidConfig ethier_steinman_config(double nu) {
  FluidConfig c;
  c.source = "ethier_steinman";
  c.fluid.density = 1.0;
  c.fluid.kinematic_viscosity = nu;
  for (const char* tag : {"left", "right", "bottom", "top", "front", "back"}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = BoundaryType::velocity;
    bc.where = std::string("ethier_steinman.") + tag;
    bc.function = [nu](double t, const double* x, double* u) {
      ethier_steinman_velocity(nu, t, x, u);
    };
    c.boundary_conditions.push_back(bc);
  }
  c.time.tableau = named_tableau("ssp_rk3");
  c.time.end_time = 1.0;
  c.pressure.type = PressureSolverType::direct;
  return c;
}

/// The two relative errors of a run: in L2 (the P1 field against u, integrated cell by cell) and
/// at the nodes (weighted by the lumped mass, the measure of test_convergence.cpp).
struct Errors {
  double l2 = 0;
  double nodal = 0;
};

/// ||u_h - u|| / ||u|| over the cells, by the degree-5 rule (the integrand is smooth, not
/// polynomial: the rule's error is O(h^6) of it). Serial: every cell is owned.
double relative_l2_error(const FluidSolver& solver, double nu) {
  using P1 = common::P1Tetrahedron;
  const common::Mesh& m = solver.mesh().local;
  const auto u = solver.velocity();
  const auto& rule = common::simplex_quadrature(3, 5);
  double error2 = 0, exact2 = 0;
  for (std::int32_t c = 0; c < m.num_cells(); ++c) {
    const auto X = common::gather_cell_coordinates<P1>(m.x.data(), m.cell(c));
    Eigen::Matrix<double, 3, P1::num_nodes> U;
    for (int a = 0; a < P1::num_nodes; ++a) {
      for (int k = 0; k < 3; ++k) U(k, a) = u[3 * m.cell(c)[a] + k];
    }
    for (int q = 0; q < rule.num_points(); ++q) {
      const P1::Point xi = Eigen::Map<const P1::Point>(rule.point(q));
      const double w = rule.weights[q] * common::IsoparametricMap<P1>::evaluate(X, xi).det_jacobian;
      const P1::Point x = common::IsoparametricMap<P1>::map(X, xi);
      Eigen::Vector3d exact;
      ethier_steinman_velocity(nu, solver.time(), x.data(), exact.data());
      error2 += w * (U * P1::values(xi) - exact).squaredNorm();
      exact2 += w * exact.squaredNorm();
    }
  }
  return std::sqrt(error2 / exact2);
}

/// sqrt(sum_a M_a |u_a - u(x_a, t)|^2) / sqrt(sum_a M_a |u(x_a, t)|^2) over the owned nodes.
double relative_nodal_error(const FluidSolver& solver, double nu) {
  const auto u = solver.velocity();
  const auto m = solver.lumped_mass();
  double sums[2] = {0, 0};
  for (std::int32_t a = 0; a < solver.num_owned_nodes(); ++a) {
    double exact[3];
    ethier_steinman_velocity(nu, solver.time(), solver.mesh().local.node(a), exact);
    for (int k = 0; k < 3; ++k) {
      sums[0] += m[a] * std::pow(u[3 * a + k] - exact[k], 2);
      sums[1] += m[a] * exact[k] * exact[k];
    }
  }
  common::global_sum_in_place(solver.mesh().comm, sums);
  return std::sqrt(sums[0] / sums[1]);
}

Errors ethier_steinman_errors(int n, double nu, double t_end, long steps) {
  const common::DistributedMesh mesh =
      common::distribute(testing::box_mesh(n, n, n), MPI_COMM_SELF);
  FluidSolver solver(mesh, ethier_steinman_config(nu));
  std::vector<double> u(static_cast<std::size_t>(3 * mesh.num_local_nodes()));
  for (std::int32_t a = 0; a < mesh.num_local_nodes(); ++a) {
    ethier_steinman_velocity(nu, 0.0, mesh.local.node(a), u.data() + 3 * a);
  }
  solver.set_velocity(u);
  const double dt = t_end / static_cast<double>(steps);
  for (long s = 0; s < steps; ++s) solver.step(dt);
  return {relative_l2_error(solver, nu), relative_nodal_error(solver, nu)};
}

TEST(Convergence3D, VelocityIsSecondOrderInSpaceOnTetrahedra) {
  const double nu = 0.05, t_end = 0.3;
  const int levels[] = {4, 8, 16};
  std::vector<Errors> errors;
  for (int n : levels) {
    // dt ~ h^2 (0.35 h^2: a convective Courant number |u| dt / h <= 0.3 at h = 1/4, |u| <= 3.4),
    // so that the first-order splitting error in time (test_convergence.cpp) falls as h^2 too.
    const double h = 1.0 / n;
    const long steps = std::lround(std::ceil(t_end / (0.35 * h * h)));
    errors.push_back(ethier_steinman_errors(n, nu, t_end, steps));
    std::printf("Ethier-Steinman h = 1/%d (%ld steps): velocity L2 error %.4e, nodal %.4e\n", n,
                steps, errors.back().l2, errors.back().nodal);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1].l2 / errors[k].l2);
    const double nodal_order = std::log2(errors[k - 1].nodal / errors[k].nodal);
    std::printf("Ethier-Steinman h = 1/%d -> 1/%d: observed order %.3f (L2), %.3f (nodes)\n",
                levels[k - 1], levels[k], order, nodal_order);
    // L2: order 2, the P1 space's interpolation error, plus the nodal error of the discrete
    // solution, which falls faster (below) so that the observed order approaches 2 from above:
    // measured 2.28 (1/4 -> 1/8) and 2.21 (1/8 -> 1/16), 2026-12-19. 1.8 is the bound asked of
    // P1 velocity; 2.5 holds it to second order (a higher order would mean the measure misses
    // the P1 space's own error).
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.5);
    // At the nodes the discrete solution converges faster (measured 2.83 and 2.96: the nodal
    // values of P1 on the uniform Kuhn mesh superconverge); asserted only to be at least second
    // order.
    EXPECT_GT(nodal_order, 1.8);
  }
}

}  // namespace
}  // namespace fsi::fluid
