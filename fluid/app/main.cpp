// fluid CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--help]
// Standalone CFD run of one scene (fluid_program.hpp). The only place that catches user errors.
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
#include "fsi/fluid/coupled_fluid_driver.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/fluid_program.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = 0;
  bool driver_started = false;  // errors before it (command line, config kind) are ours alone
  try {
    const auto options = fsi::common::cli::parse(argc, argv);
    if (options.help) {
      if (rank == 0)
        std::cout << fsi::common::cli::help_text("fluid", fsi::fluid::kFluidProgramDescription);
    } else if (options.print_config_reference) {
      if (rank == 0)
        std::cout << fsi::common::config::reference_markdown(
            {fsi::fluid::coupled_fluid_config_schema()});
    } else {
      fsi::common::log::configure("fluid", MPI_COMM_WORLD, options.log_level);
      fsi::common::log::set_all_ranks(options.log_all_ranks);
      const bool coupled = fsi::coupler::config_is_coupled(options.config_file, "fluid");
      driver_started = true;
      if (coupled) {
        // A `coupling:` block: run with the solid program (coupled_fluid_driver.hpp, fsirun).
        code = fsi::fluid::run_coupled_fluid(options, std::vector<std::string>(argv, argv + argc));
      } else {
        code = fsi::fluid::run_fluid_program(options, MPI_COMM_WORLD,
                                             std::vector<std::string>(argv, argv + argc));
      }
    }
  } catch (const fsi::common::RunStopped& e) {
    // A clean stop by SIGINT/SIGTERM, checkpoint written: the shell's 128 + signal.
    if (fsi::common::first_rank_of_program())
      fsi::common::write_stderr_line("fluid", e.what());
    code = e.exit_code();
  } catch (const fsi::coupler::ErrorBeforeCoupling& e) {
    // The partner waits for this program in a collective call and cannot hear of the error: leave
    // without MPI_Finalize, so that mpirun ends it too (error_before_coupling.hpp).
    fsi::common::exit_without_finalize("fluid", e.what(), fsi::common::first_rank_of_program(),
                                       fsi::common::ErrorScope::maybe_local);
  } catch (const fsi::coupler::PartnerGone& e) {
    // The partner's processes have vanished: report and leave without MPI_Finalize, which would
    // wait for them until mpirun ends the job (partner_gone.hpp). Outputs are closed already.
    fsi::common::exit_without_finalize("fluid", e.what(), fsi::common::first_rank_of_program(),
                                       fsi::common::ErrorScope::collective);
  } catch (const fsi::common::Error& e) {
    // Before a driver runs (the command line, a config that does not parse) the partner of an
    // MPMD job waits for this program while connecting: leave as error_before_coupling.hpp says.
    if (!driver_started && fsi::common::world_holds_other_programs())
      fsi::common::exit_without_finalize("fluid", e.what(), fsi::common::first_rank_of_program(),
                                         fsi::common::ErrorScope::maybe_local);
    // User errors are raised on every rank alike (collective checks): rank 0 reports.
    if (fsi::common::first_rank_of_program())
      fsi::common::write_stderr_line("fluid", std::string("error: ") + e.what());
    code = 1;
  } catch (const std::exception& e) {
    fsi::common::write_stderr_line(
        "fluid", "internal error on rank " + std::to_string(rank) + ": " + e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);  // other ranks may be waiting in a collective
  }
  MPI_Finalize();
  return code;
}
