// Taylor–Green vortex helpers (see taylor_green.hpp).
#include "taylor_green.hpp"

#include <cmath>
#include <numbers>

#include "fsi/common/reductions.hpp"

namespace fsi::fluid::testing {

void taylor_green_velocity(double nu, double t, const double* x, double* u) {
  const double pi = std::numbers::pi, decay = std::exp(-2 * pi * pi * nu * t);
  u[0] = std::sin(pi * x[0]) * std::cos(pi * x[1]) * decay;
  u[1] = -std::cos(pi * x[0]) * std::sin(pi * x[1]) * decay;
}

FluidConfig taylor_green_config(double nu, const std::string& scheme) {
  FluidConfig c;
  c.source = "taylor_green";
  c.fluid.density = 1.0;
  c.fluid.kinematic_viscosity = nu;
  for (const char* tag : {"left", "right", "bottom", "top"}) {
    BoundaryConditionSpec bc;
    bc.tag = tag;
    bc.type = BoundaryType::velocity;
    bc.where = std::string("taylor_green.") + tag;
    bc.function = [nu](double t, const double* x, double* u) {
      taylor_green_velocity(nu, t, x, u);
    };
    c.boundary_conditions.push_back(bc);
  }
  c.time.tableau = named_tableau(scheme);
  c.time.end_time = 1.0;
  c.pressure.type = PressureSolverType::direct;
  return c;
}

void taylor_green_start(FluidSolver& solver, double nu) {
  const int d = solver.dim();
  std::vector<double> u(static_cast<std::size_t>(solver.mesh().num_local_nodes() * d));
  for (std::int32_t a = 0; a < solver.mesh().num_local_nodes(); ++a) {
    taylor_green_velocity(nu, solver.time(), solver.mesh().local.node(a), u.data() + d * a);
  }
  solver.set_velocity(u);
}

double taylor_green_relative_error(const FluidSolver& solver, double nu) {
  const int d = solver.dim();
  const auto u = solver.velocity();
  const auto m = solver.lumped_mass();
  double sums[2] = {0, 0};
  for (std::int32_t a = 0; a < solver.num_owned_nodes(); ++a) {
    double exact[3] = {0, 0, 0};
    taylor_green_velocity(nu, solver.time(), solver.mesh().local.node(a), exact);
    for (int k = 0; k < d; ++k) {
      sums[0] += m[a] * std::pow(u[d * a + k] - exact[k], 2);
      sums[1] += m[a] * exact[k] * exact[k];
    }
  }
  common::global_sum_in_place(solver.mesh().comm, sums);
  return std::sqrt(sums[0] / sums[1]);
}

}  // namespace fsi::fluid::testing
