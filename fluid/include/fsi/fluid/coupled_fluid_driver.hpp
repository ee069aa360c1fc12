#pragma once
// The fluid program of a coupled run: Oks et al. 2022, Algorithm 1 on the fluid side.
//
//   per step n:  receive x^n, f^n from the solid          (FluidCoupling::receive, line 13 of n-1)
//                f_f = S f_s, spread to the fluid nodes    (eqs. 51-52)
//                advance Navier-Stokes with f_f -> u^{n+1} (line 9; FluidSolver::step)
//                send u~ = J u^{n+1} at the solid nodes    (line 10; eqs. 49-50)
//   until the solid, which owns the end time, finalizes.
//
// The hook: fluid/app/main.cpp calls run_coupled_fluid() when the config has a `coupling:` block
// (coupler::config_is_coupled, coupling_config.hpp). The launcher is build/bin/fsirun.
//
// Output (in the run directory shared with the solid program):
//   fluid.xdmf/.h5      velocity, pressure every output.every steps;
//   fluid-qoi.csv       time, body_drag, body_lift (the rigid part's reaction), kinetic energy;
//   qoi.csv             at the end: time, tip displacements, total drag and lift on the body
//                       (rigid part + flag, coupled_body_force.hpp), joined with the solid's
//                       solid-qoi.csv (the solid writes it completely before it finalizes);
//   summary.yaml        tip_x_mean ... lift_amplitude (postprocess/run_statistics.hpp),
//   wall_time_s,
//                       steps, dt, nodes, ranks, timings, and <key>_error against the reference.
#include <string>
#include <vector>

#include "fsi/common/cli.hpp"

namespace fsi::fluid {

/// @brief Run the fluid side of a coupled scene, from the parsed command line to the summary.
///
/// Call after MPI_Init, with every rank of the fluid program (and, for the mpmd and split
/// transports, while the solid's ranks call run_coupled_solid). Returns the exit code (0).
/// Throws fsi::common::Error for user errors and instabilities; before throwing it tells the solid
/// (Participant::abort_partner), so that both programs stop with the same diagnosis.
/// @note Collective over MPI_COMM_WORLD.
int run_coupled_fluid(const common::cli::Options& cli,
                      const std::vector<std::string>& command_line);

}  // namespace fsi::fluid
