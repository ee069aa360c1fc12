// The main() of both programs and its error path (program_main.hpp).
#include "fsi/coupler/program_main.hpp"

#include <mpi.h>

#include <iostream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/program_exit.hpp"
#include "fsi/common/program_rank.hpp"
#include "fsi/common/run_stopped.hpp"
#include "fsi/common/stderr_line.hpp"
#include "fsi/coupler/coupling_config.hpp"
#include "fsi/coupler/error_before_coupling.hpp"
#include "fsi/coupler/partner_gone.hpp"

namespace fsi::coupler {
namespace {

/// --help, --print-config-reference, or the run the config asks for. `driver_started` is set once
/// the command line and the config's kind are known.
int dispatch(int argc, char** argv, const Program& program, int rank, bool& driver_started) {
  const auto options = common::cli::parse(argc, argv);
  if (options.help) {
    if (rank == 0)
      std::cout << common::cli::help_text(program.name, program.description);
    return 0;
  }
  if (options.print_config_reference) {
    if (rank == 0)
      std::cout << common::config::reference_markdown({program.schema});
    return 0;
  }
  common::log::configure(program.name, MPI_COMM_WORLD, options.log_level);
  common::log::set_all_ranks(options.log_all_ranks);
  const std::vector<std::string> command_line(argv, argv + argc);
  const bool coupled = config_is_coupled(options.config_file, program.name);
  driver_started = true;
  return coupled ? program.run_coupled(options, command_line)
                 : program.run_alone(options, command_line);
}

}  // namespace

int program_main(int argc, char** argv, const Program& program) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char* const name = program.name.c_str();
  int code = 0;
  bool driver_started = false;  // errors before it (command line, config kind) are ours alone
  try {
    code = dispatch(argc, argv, program, rank, driver_started);
  } catch (const common::RunStopped& e) {
    // A clean stop by SIGINT/SIGTERM, checkpoint written: the shell's 128 + signal.
    if (common::first_rank_of_program())
      common::write_stderr_line(name, e.what());
    code = e.exit_code();
  } catch (const ErrorBeforeCoupling& e) {
    // The partner waits for this program in a collective call and cannot hear of the error: leave
    // without MPI_Finalize, so that mpirun ends it too (error_before_coupling.hpp).
    common::exit_without_finalize(name, e.what(), common::first_rank_of_program(),
                                  common::ErrorScope::maybe_local);
  } catch (const PartnerGone& e) {
    // The partner's processes have vanished: report and leave without MPI_Finalize, which would
    // wait for them until mpirun ends the job (partner_gone.hpp). Outputs are closed already.
    common::exit_without_finalize(name, e.what(), common::first_rank_of_program(),
                                  common::ErrorScope::collective);
  } catch (const common::OutputFailed& e) {
    // A write of the output failed (disk full, a file size limit, a removed directory). Leave
    // without MPI_Finalize: HDF5 closes its open files from MPI_Finalize, and one whose write
    // failed can crash there (seen: a segmentation fault in H5F__close_cb on every rank), and a
    // file of rank 0 alone (qoi.csv) fails there alone while the other ranks wait in the next
    // collective. mpirun then ends the job, the partner program with it, with this status.
    // Everything written before (each completed output step, each committed checkpoint) is on
    // disk: those were flushed or renamed into place when they completed.
    common::exit_without_finalize(
        name, e.what(), common::first_rank_of_program(),
        e.on_every_rank() ? common::ErrorScope::collective : common::ErrorScope::maybe_local);
  } catch (const common::Error& e) {
    // Before a driver runs (the command line, a config that does not parse) the partner of an
    // MPMD job waits for this program while connecting: leave as error_before_coupling.hpp says.
    if (!driver_started && common::world_holds_other_programs())
      common::exit_without_finalize(name, e.what(), common::first_rank_of_program(),
                                    common::ErrorScope::maybe_local);
    // User errors are raised on every rank alike (collective checks; the solid is replicated).
    // In a coupled run a program's first rank need not be world rank 0 (program_rank.hpp).
    if (common::first_rank_of_program())
      common::write_stderr_line(name, std::string("error: ") + e.what());
    code = 1;
  } catch (const std::exception& e) {
    common::write_stderr_line(name,
                              "internal error on rank " + std::to_string(rank) + ": " + e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);  // other ranks may be waiting in a collective
  }
  MPI_Finalize();
  return code;
}

}  // namespace fsi::coupler
