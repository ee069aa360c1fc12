#pragma once
// The `fluid` program: a standalone CFD run of one scene.
//
//   fluid CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--help]
//
// Reads and checks the whole config, meshes the scene's .geo at mesh.size (or reads a .msh),
// distributes it with METIS, prints the step limits, advances to time.end_time, and writes into
// the run directory: fluid.xdmf/.h5 (velocity, pressure, vorticity on request, every output.every
// steps and the final state), qoi.csv (one row every output.qoi_every steps), summary.yaml (the
// scene's scalars, errors against configured references, wall_time_s, steps, dt, nodes, cells,
// ranks) and config.resolved.yaml. The timer table is printed at the end.
#include <mpi.h>

#include <string>
#include <vector>

#include "fsi/common/cli.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::fluid {

/// @brief The fluid program's description for --help.
extern const char* const kFluidProgramDescription;

/// @brief Run the program for parsed options on `comm`; returns the exit code (0). Every user
/// error (config, mesh, unstable run) throws fsi::common::Error on every rank; main() prints it
/// and exits non-zero. `command_line` is recorded in the run directory's marker.
/// @note Collective over comm.
int run_fluid_program(const common::cli::Options& options, MPI_Comm comm,
                      const std::vector<std::string>& command_line);

}  // namespace fsi::fluid
