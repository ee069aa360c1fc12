// The start of a coupled program's run (coupled_run.hpp).
#include "fsi/coupler/coupled_run.hpp"

#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::coupler {

common::RunDirectory open_coupled_run(MPI_Comm comm, const std::string& program,
                                      const common::cli::Options& cli,
                                      const std::vector<std::string>& command_line,
                                      const std::string& resolved_yaml) {
  common::log::configure(program, comm, cli.log_level);
  common::log::set_all_ranks(cli.log_all_ranks);
  const auto dir = cli.output_dir.value_or(common::default_output_directory(cli.config_file));
  auto run = common::RunDirectory::create(comm, dir,
                                          {.program = program,
                                           .force = cli.force,
                                           .config_file = cli.config_file,
                                           .command_line = command_line});
  if (common::comm_rank(comm) == 0)
    run.write_file(program + ".config.resolved.yaml", resolved_yaml);
  return run;
}

}  // namespace fsi::coupler
