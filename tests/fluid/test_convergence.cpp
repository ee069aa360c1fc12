// Observed orders of convergence.
//  * Space: the Taylor–Green vortex with dt ~ h^2 (time error negligible): velocity L2 error
//  O(h^2).
//  * Time, the Runge–Kutta stage loop (eqs. 18, 21 with time-dependent Dirichlet data at the stage
//    times): Stokes flow driven by an oscillating wall, on a mesh where the flow stays exactly
//    divergence-free, so that the projection is inactive (Phi = 0): the tableau's order.
//  * Time, the full scheme: with L in place of D M^{-1} G (eq. 24) the full-pressure projection of
//    eqs. 19–23 carries a splitting error of first order in dt (docs/fluid.md): asserted as such,
//    and shown to shrink under mesh refinement.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "fluid_test_meshes.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "taylor_green.hpp"

namespace fsi::fluid {
namespace {

struct Solution {
  double error_vs_exact = 0;     // Taylor–Green only
  std::vector<double> velocity;  // local = global node order (serial)
  std::vector<double> phi;
};

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0, n = 0;
  for (std::size_t q = 0; q < a.size(); ++q) {
    e += (a[q] - b[q]) * (a[q] - b[q]);
    n += b[q] * b[q];
  }
  return std::sqrt(e / n);
}

Solution taylor_green(int n, const std::string& scheme, double nu, double dt, double t_end) {
  const common::DistributedMesh mesh =
      common::distribute(testing::rectangle_mesh(n, n), MPI_COMM_SELF);
  FluidSolver solver(mesh, testing::taylor_green_config(nu, scheme));
  testing::taylor_green_start(solver, nu);
  const long steps = std::lround(t_end / dt);
  for (long s = 0; s < steps; ++s) solver.step(dt);
  return {testing::taylor_green_relative_error(solver, nu),
          {solver.velocity().begin(), solver.velocity().end()},
          {solver.kinematic_pressure().begin(), solver.kinematic_pressure().end()}};
}

// Channel [0,1]^2: bottom wall oscillates, u = (sin(4 pi t), 0); top wall fixed; left and right
// traction-free. On a mesh with one diagonal direction, u = (f(y, t), 0) stays exactly
// divergence-free cell by cell, so every projection sees D u* = 0 and Phi = 0.
Solution stokes_oscillating_wall(const std::string& scheme, double dt, double t_end) {
  const common::DistributedMesh mesh =
      common::distribute(testing::rectangle_mesh(8, 8, 1.0, 1.0, false), MPI_COMM_SELF);
  FluidConfig c;
  c.source = "stokes_oscillating_wall";
  c.fluid.kinematic_viscosity = 0.2;
  c.convection = ConvectionForm::none;
  BoundaryConditionSpec bottom;
  bottom.tag = "bottom";
  bottom.type = BoundaryType::velocity;
  bottom.direction = std::vector<double>{1.0, 0.0};
  bottom.amplitude = TimeFunction::fourier(0.5, 0.0, {}, {1.0}, "test");
  c.boundary_conditions = {bottom};
  for (auto [tag, type] :
       {std::pair{"top", BoundaryType::no_slip}, std::pair{"left", BoundaryType::traction_free},
        std::pair{"right", BoundaryType::traction_free}}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = type;
    c.boundary_conditions.push_back(bc);
  }
  c.time.tableau = named_tableau(scheme);
  FluidSolver solver(mesh, c);
  const long steps = std::lround(t_end / dt);
  for (long s = 0; s < steps; ++s) solver.step(dt);
  return {0.0,
          {solver.velocity().begin(), solver.velocity().end()},
          {solver.kinematic_pressure().begin(), solver.kinematic_pressure().end()}};
}

TEST(Convergence, VelocityIsSecondOrderInSpace) {
  const double nu = 0.05, t_end = 0.2;
  std::vector<double> errors;
  for (int n : {8, 16, 32}) {
    const double h = 1.0 / n;
    // dt ~ h^2 keeps the (first-order) time error a fixed small fraction of the O(h^2) error.
    errors.push_back(taylor_green(n, "ssp_rk3", nu, 0.1 * h * h / nu, t_end).error_vs_exact);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("Taylor-Green h = 1/%d: velocity L2 error %.4e, observed order %.3f\n", 8 << k,
                errors[k], order);
    // P1: order 2; 1.8 leaves room for the pre-asymptotic 8 -> 16 step (measured 2.7, 2.2).
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 3.0);
  }
}

TEST(Convergence, StageLoopHasTheOrderOfTheTableau) {
  const double t_end = 0.25, dt0 = 0.0125;
  for (const auto& scheme : tableau_names()) {
    const int p = named_tableau(scheme).order;
    const Solution reference = stokes_oscillating_wall(scheme, dt0 / 64, t_end);
    double max_phi = 0;
    for (double v : reference.phi) max_phi = std::max(max_phi, std::abs(v));
    // Zero up to the rounding of the gradient sums (D u* ~ 1e-16); a live projection of this flow
    // would give Phi ~ 1e-2.
    EXPECT_LT(max_phi, 1e-12) << "the projection must be inactive for this test to mean anything";
    std::vector<double> errors;
    for (double dt : {dt0, dt0 / 2, dt0 / 4}) {
      errors.push_back(relative_difference(stokes_oscillating_wall(scheme, dt, t_end).velocity,
                                           reference.velocity));
    }
    for (std::size_t k = 1; k < errors.size(); ++k) {
      const double order = std::log2(errors[k - 1] / errors[k]);
      std::printf("%-13s dt = %.3e: error %.4e, observed order %.3f (tableau order %d)\n",
                  scheme.c_str(), dt0 / (1 << k), errors[k], order, p);
      // Asymptotic range: within 0.25 of p (the reference's own error is (1/64)^p smaller).
      EXPECT_NEAR(order, p, 0.25) << scheme;
    }
  }
}

TEST(Convergence, FullPressureProjectionIsFirstOrderInTimeAndShrinksWithH) {
  const double nu = 0.05, t_end = 0.2;
  std::vector<double> at_fixed_dt;
  for (int n : {16, 32}) {
    const Solution reference = taylor_green(n, "ssp_rk3", nu, t_end / 2560, t_end);
    std::vector<double> errors;
    for (double dt : {t_end / 40, t_end / 80, t_end / 160}) {
      errors.push_back(relative_difference(taylor_green(n, "ssp_rk3", nu, dt, t_end).velocity,
                                           reference.velocity));
    }
    at_fixed_dt.push_back(errors[0]);
    const double order = std::log2(errors[1] / errors[2]);
    std::printf("Taylor-Green h = 1/%d: splitting error %.4e at dt = %.3e, observed order %.3f\n",
                n, errors[2], t_end / 160, order);
    // First order (measured 0.66 at h = 1/16, 1.03 at h = 1/32: the coarse mesh is pre-asymptotic).
    EXPECT_GT(order, n == 32 ? 0.9 : 0.5);
    EXPECT_LT(order, 1.5);
  }
  EXPECT_LT(at_fixed_dt[1], 0.6 * at_fixed_dt[0]);  // the splitting error falls with h
}

}  // namespace
}  // namespace fsi::fluid
