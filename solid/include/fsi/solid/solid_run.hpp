#pragma once
// The standalone solid program (`solid CONFIG.yaml`): read and check the config, mesh the geometry
// with quadratic cells, solve (static load stepping, or Newmark dynamics from rest), and write
// the run directory:
//   solid.xdmf / solid.h5   displacement, velocity (dynamic), von Mises stress (eq. 56), J
//   qoi.csv                 time (or load factor), each point's displacement, energies, Newton
//                           iterations per step
//   summary.yaml            status, the points' results (static: <p>_displacement_x, ...;
//                           dynamic: <p>_x_mean, _amplitude, _frequency, ...), references and
//                           errors, wall_time_s, steps, dt, nodes, elements, Newton statistics
//   config.resolved.yaml    the config with every default
// A failing step (Newton diverged, an element inverted) stops the run: the outputs keep every
// completed step, summary.yaml says status: "failed" with the reason, and the Error propagates to
// main(), which exits non-zero.
//
// Parallel: every rank of `comm` holds the whole solid and performs the same (deterministic)
// computation — the solid is ~1/200 of the fluid, so it is replicated rather than partitioned;
// rank 0 writes. The ranks' final states are compared bit for bit at the end.
#include <mpi.h>

#include <string>
#include <vector>

#include "fsi/common/cli.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::solid {

/// @brief The solid.yaml schema, for --print-config-reference and docs/config.md.
fsi::common::config::Schema solid_config_schema();

/// @brief Run the standalone solid program. Returns 0; throws fsi::common::Error on user errors
/// and failed steps (after writing what was completed).
/// @note Collective over comm.
int run_solid(const fsi::common::cli::Options& cli, const std::vector<std::string>& command_line,
              MPI_Comm comm);

}  // namespace fsi::solid
