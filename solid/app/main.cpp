// solid CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--help]
// The hyperelastic solid program (solid_run.hpp). The only place that catches user errors.
#include <mpi.h>

#include <iostream>
#include <string>
#include <vector>

#include "fsi/common/cli.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/program_exit.hpp"
#include "fsi/common/program_rank.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/common/stderr_line.hpp"
#include "fsi/coupler/coupling_config.hpp"
#include "fsi/coupler/error_before_coupling.hpp"
#include "fsi/coupler/partner_gone.hpp"
#include "fsi/solid/coupled_solid_driver.hpp"
#include "fsi/solid/solid_run.hpp"

namespace {

constexpr const char* kDescription =
    "Total-Lagrangian hyperelastic solid (St Venant-Kirchhoff or Neo-Hookean) on quadratic "
    "triangles (plane strain) or tetrahedra (seed section 2.2): static equilibrium by load "
    "stepping, or implicit Newmark dynamics, both with Newton-Raphson on the consistent tangent. "
    "Writes solid.xdmf (displacement, velocity, von Mises stress, J), qoi.csv and summary.yaml "
    "into the output directory (default out/<scene>). Runs on any number of MPI ranks (the "
    "solid is replicated; rank 0 writes).";

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = 0;
  bool driver_started = false;  // errors before it (command line, config kind) are ours alone
  try {
    const auto options = fsi::common::cli::parse(argc, argv);
    if (options.help) {
      if (rank == 0) {
        std::cout << fsi::common::cli::help_text("solid", kDescription);
      }
    } else if (options.print_config_reference) {
      if (rank == 0) {
        std::cout << fsi::common::config::reference_markdown({fsi::solid::solid_config_schema()});
      }
    } else {
      fsi::common::log::configure("solid", MPI_COMM_WORLD, options.log_level);
      fsi::common::log::set_all_ranks(options.log_all_ranks);
      const std::vector<std::string> command_line(argv, argv + argc);
      // A `coupling:` block makes the scene coupled: FSI mode with the fluid program
      // (coupled_solid_driver.hpp); otherwise the standalone solid (solid_run.hpp).
      const bool coupled = fsi::coupler::config_is_coupled(options.config_file, "solid");
      driver_started = true;
      code = coupled ? fsi::solid::run_coupled_solid(options, command_line)
                     : fsi::solid::run_solid(options, command_line, MPI_COMM_WORLD);
    }
  } catch (const fsi::common::RunStopped& e) {
    // A clean stop by SIGINT/SIGTERM, checkpoint written: the shell's 128 + signal.
    if (fsi::common::first_rank_of_program())
      fsi::common::write_stderr_line("solid", e.what());
    code = e.exit_code();
  } catch (const fsi::coupler::ErrorBeforeCoupling& e) {
    // The partner waits for this program in a collective call and cannot hear of the error: leave
    // without MPI_Finalize, so that mpirun ends it too (error_before_coupling.hpp).
    fsi::common::exit_without_finalize("solid", e.what(), fsi::common::first_rank_of_program(),
                                       fsi::common::ErrorScope::maybe_local);
  } catch (const fsi::coupler::PartnerGone& e) {
    // The partner's processes have vanished: report and leave without MPI_Finalize, which would
    // wait for them until mpirun ends the job (partner_gone.hpp). Outputs are closed already.
    fsi::common::exit_without_finalize("solid", e.what(), fsi::common::first_rank_of_program(),
                                       fsi::common::ErrorScope::collective);
  } catch (const fsi::common::Error& e) {
    // Before a driver runs (the command line, a config that does not parse) the partner of an
    // MPMD job waits for this program while connecting: leave as error_before_coupling.hpp says.
    if (!driver_started && fsi::common::world_holds_other_programs())
      fsi::common::exit_without_finalize("solid", e.what(), fsi::common::first_rank_of_program(),
                                         fsi::common::ErrorScope::maybe_local);
    // User errors and failed steps are raised on every rank alike (the solid is replicated).
    // In a coupled run the solid's first rank is not world rank 0 (program_rank.hpp).
    if (fsi::common::first_rank_of_program())
      fsi::common::write_stderr_line("solid", std::string("error: ") + e.what());
    code = 1;
  } catch (const std::exception& e) {
    fsi::common::write_stderr_line(
        "solid", "internal error on rank " + std::to_string(rank) + ": " + e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return code;
}
