// solid CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--help]
// The hyperelastic solid program (solid_run.hpp), or the solid side of a coupled run
// (coupled_solid_driver.hpp) when the config has a `coupling:` block. Errors: program_main.hpp.
#include <mpi.h>

#include "fsi/coupler/program_main.hpp"
#include "fsi/solid/coupled_solid_driver.hpp"
#include "fsi/solid/solid_run.hpp"

namespace {

constexpr const char* kDescription =
    "Total-Lagrangian hyperelastic solid (St Venant-Kirchhoff or Neo-Hookean) on quadratic "
    "triangles (plane strain) or tetrahedra (Oks et al. 2022, sec. 2.2): static equilibrium by "
    "load "
    "stepping, or implicit Newmark dynamics, both with Newton-Raphson on the consistent tangent. "
    "Writes solid.xdmf (displacement, velocity, von Mises stress, J), qoi.csv and summary.yaml "
    "into the output directory (default out/<scene>). Runs on any number of MPI ranks (the "
    "solid is replicated; rank 0 writes).";

}  // namespace

int main(int argc, char** argv) {
  return fsi::coupler::program_main(argc, argv,
                                    {.name = "solid",
                                     .description = kDescription,
                                     .schema = fsi::solid::solid_config_schema(),
                                     .run_coupled = fsi::solid::run_coupled_solid,
                                     .run_alone = [](const fsi::common::cli::Options& cli,
                                                     const std::vector<std::string>& command_line) {
                                       return fsi::solid::run_solid(cli, command_line,
                                                                    MPI_COMM_WORLD);
                                     }});
}
