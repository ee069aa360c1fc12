#pragma once
// The solid program of a coupled run: Oks et al. 2022, Algorithm 1 on the solid side, in FSI mode
// (fsi_solid).
//
//   per step n:  send x^n and f^n = f_el(d^n) + g^n          (SolidCoupling::send; line 13)
//                receive u~^{n+1} at the solid nodes          (line 10)
//                d^{n+1} = d^n + dt u~^{n+1}, held nodes fixed (line 11; FsiSolid::advance)
//                f_el = f_ext - f_int(d^{n+1}), deformed state (line 12)
//                g^{n+1}: the relaxed extra inertia (rho_s - rho_f) (coupled_extra_inertia.hpp)
//   for ceil(end_time / dt) steps; the solid owns the end time and finalizes the coupling.
//
// Stops with a diagnosis, telling the fluid, on: an inverted element (naming it; the state before
// the step is kept), a non-finite velocity, a node faster than coupling.max_speed.
//
// The hook: solid/app/main.cpp calls run_coupled_solid() when the config has a `coupling:` block
// (coupler::config_is_coupled, coupling_config.hpp).
//
// Output (in the run directory shared with the fluid program):
//   solid.xdmf/.h5   displacement, velocity, von Mises stress, J every output.every steps;
//   solid-qoi.csv    time, <point>_x/_y displacements, flag_drag, flag_lift (the flag's
//                    hydrodynamic force: (rho_f/rho_s) sum m a - sum f_sent, see
//                    coupled_fluid_driver.hpp), elastic energy, volume_ratio |Omega|/|Omega_0|,
//                    j_min, j_max (det F at the quadrature points: how well the immersed solid
//                    keeps its volume); written and closed before the coupling is finalized, so
//                    the fluid can join it.
#include <string>
#include <vector>

#include "fsi/common/cli.hpp"

namespace fsi::solid {

/// @brief Run the solid side of a coupled scene, from the parsed command line to the end.
///
/// Call after MPI_Init, with every rank of the solid program. Returns the exit code (0).
/// Throws fsi::common::Error for user errors and instabilities, after telling the fluid.
/// @note Collective over MPI_COMM_WORLD.
int run_coupled_solid(const common::cli::Options& cli,
                      const std::vector<std::string>& command_line);

}  // namespace fsi::solid
