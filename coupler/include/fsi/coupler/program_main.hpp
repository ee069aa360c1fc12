#pragma once
// The main() of both programs (fluid, solid): MPI start and end, --help and
// --print-config-reference, the choice between the coupled driver (a config with a `coupling:`
// block, coupling_config.hpp) and the standalone run, and the one place that catches errors:
//
//   RunStopped            a clean stop by SIGINT/SIGTERM, checkpoint written: exit 128 + signal
//   ErrorBeforeCoupling   the partner waits in a collective and cannot hear of it: leave without
//                         MPI_Finalize (error_before_coupling.hpp)
//   PartnerGone           the partner's processes vanished: leave without MPI_Finalize
//                         (partner_gone.hpp)
//   common::Error         a user error, raised on every rank alike: the program's first rank
//                         reports it, exit 1 (before a driver runs, in a world shared with the
//                         partner, it leaves as ErrorBeforeCoupling does)
//   std::exception        an internal error: reported by the rank that saw it, MPI_Abort(2)
//
// In this module rather than in common because the error path names the coupler's errors.
#include <functional>
#include <string>
#include <vector>

#include "fsi/common/cli.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::coupler {

/// @brief A driver of a program: returns the exit code; user errors throw common::Error.
using ProgramDriver =
    std::function<int(const common::cli::Options& cli, const std::vector<std::string>& argv)>;

/// @brief What main() needs to know about a program.
struct Program {
  std::string name;               ///< "fluid" or "solid": log and error prefix, config root block
  std::string description;        ///< the --help paragraph
  common::config::Schema schema;  ///< --print-config-reference (docs/config.md)
  ProgramDriver run_coupled;      ///< the config has a `coupling:` block
  ProgramDriver run_alone;        ///< it has none
};

/// @brief The whole main(): call as `return coupler::program_main(argc, argv, program);`.
/// @note Collective over MPI_COMM_WORLD (MPI_Init, MPI_Finalize).
int program_main(int argc, char** argv, const Program& program);

}  // namespace fsi::coupler
