// fluid CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--help]
// Standalone CFD run of one scene (fluid_program.hpp), or the fluid side of a coupled run
// (coupled_fluid_driver.hpp) when the config has a `coupling:` block. Errors: program_main.hpp.
#include <mpi.h>

#include "fsi/coupler/program_main.hpp"
#include "fsi/fluid/coupled_fluid_driver.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/fluid_program.hpp"

int main(int argc, char** argv) {
  return fsi::coupler::program_main(argc, argv,
                                    {.name = "fluid",
                                     .description = fsi::fluid::kFluidProgramDescription,
                                     .schema = fsi::fluid::coupled_fluid_config_schema(),
                                     .run_coupled = fsi::fluid::run_coupled_fluid,
                                     .run_alone = [](const fsi::common::cli::Options& cli,
                                                     const std::vector<std::string>& command_line) {
                                       return fsi::fluid::run_fluid_program(cli, MPI_COMM_WORLD,
                                                                            command_line);
                                     }});
}
