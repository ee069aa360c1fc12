#pragma once
// The Taylor–Green vortex on [0,1]^2, an exact solution of the Navier–Stokes equations without
// forcing:  u = ( sin(pi x) cos(pi y), -cos(pi x) sin(pi y) ) e^{-2 pi^2 nu t},
//           p/rho = 1/4 (cos(2 pi x) + cos(2 pi y)) e^{-4 pi^2 nu t}.
// The tests impose u on the whole boundary as time-dependent Dirichlet data (no outlet: the
// pressure is pinned) and compare the discrete velocity with it.
#include <string>

#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid::testing {

void taylor_green_velocity(double nu, double t, const double* x, double* u);

/// FluidConfig of the vortex on the unit square mesh (tags left, right, bottom, top) with the
/// exact velocity as Dirichlet data on all sides, the initial state set by taylor_green_start.
FluidConfig taylor_green_config(double nu, const std::string& scheme);

/// Set the solver's velocity to the exact one at t = 0.
void taylor_green_start(FluidSolver& solver, double nu);

/// sqrt(sum_a M_a |u_a - u(x_a, t)|^2) / sqrt(sum_a M_a |u(x_a, t)|^2) over owned nodes (all
/// ranks).
double taylor_green_relative_error(const FluidSolver& solver, double nu);

}  // namespace fsi::fluid::testing
