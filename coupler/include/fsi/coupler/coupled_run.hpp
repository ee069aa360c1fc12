#pragma once
// The steps a coupled program takes before its own work, the same for the fluid and the solid:
//
//   int run_coupled_X(const cli::Options& cli, const std::vector<std::string>& command_line) {
//     return coupler::run_participant(coupler::Side::X, [&] { return read_configs(cli); },
//                                     [&](Participant& me, auto& configs, CouplingStage& stage) {
//       const auto run = coupler::open_coupled_run(me.comm(), "X", cli, command_line,
//                                                  configs.doc.resolved_yaml());
//       ...
//     });
//   }
//
// read_coupled_configs() reads a program's config and its `coupling:` block on one document;
// run_participant() connects to the partner and routes the errors (error_before_coupling.hpp,
// partner_notice.hpp); open_coupled_run() starts the log and the run directory.
#include <mpi.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fsi/common/cli.hpp"
#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/coupler/error_before_coupling.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/partner_notice.hpp"

namespace fsi::coupler {

/// @brief A coupled program's config: the document (for the resolved config), the program's own
/// settings and those of its `coupling:` block.
template <class Own, class Coupled>
struct CoupledConfigs {
  common::config::Document doc;
  Own own;
  Coupled coupled;
};

/// @brief Read cli.config_file (and the --set overrides) under the root block `program`:
/// read_own(root, file), then read_coupled(root) (a std::optional: empty when the config has no
/// `coupling:` block, an error naming the file), then unknown keys anywhere are refused.
template <class ReadOwn, class ReadCoupled>
auto read_coupled_configs(const common::cli::Options& cli, const std::string& program,
                          ReadOwn&& read_own, ReadCoupled&& read_coupled) {
  auto doc = common::config::Document::from_file(cli.config_file, cli.overrides);
  common::config::Block root = doc.root(program);
  auto own = read_own(root, cli.config_file);
  auto coupled = read_coupled(root);
  root.finish();
  FSI_CHECK(coupled.has_value(), cli.config_file.string()
                                     << ": no top-level 'coupling' block, so this is not a "
                                        "coupled scene (run the "
                                     << program << " alone instead)");
  return CoupledConfigs<decltype(own), typename decltype(coupled)::value_type>{
      std::move(doc), std::move(own), std::move(*coupled)};
}

/// @brief Read the configs (read_configs(), whose `coupled.transport` says how to reach the
/// partner), connect as `side`, and run run_connected(participant, configs, stage). Errors before
/// `stage.partner_listens` is set leave as error_before_coupling.hpp says; later ones are told to
/// the partner by every rank.
template <class ReadConfigs, class RunConnected>
int run_participant(Side side, ReadConfigs&& read_configs, RunConnected&& run_connected) {
  return run_coupled_program([&](CouplingStage& stage) {
    auto configs = read_configs();
    stage.transport = configs.coupled.transport.kind;
    Participant me(MPI_COMM_WORLD, side, configs.coupled.transport);
    return tell_partner_on_error(me, Teller::every_rank,
                                 [&] { return run_connected(me, configs, stage); });
  });
}

/// @brief Start the log of `program` on comm (the command line's level, --log-all-ranks) and
/// create its run directory (--output, or the scene's default), with <program>.config.resolved.yaml
/// written by rank 0. @note Collective over comm.
common::RunDirectory open_coupled_run(MPI_Comm comm, const std::string& program,
                                      const common::cli::Options& cli,
                                      const std::vector<std::string>& command_line,
                                      const std::string& resolved_yaml);

}  // namespace fsi::coupler
