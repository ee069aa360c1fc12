// The fluid program of a coupled run, from the command line to the summary (see
// coupled_fluid_driver.hpp): read the configs, connect, agree on dt, hand-shake, loop, summarise.
#include "fsi/fluid/coupled_fluid_driver.hpp"

#include <optional>
#include <sstream>

#include "coupled_fluid_loop.hpp"
#include "fsi/common/config_document.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mesh.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/coupler/coupled_run.hpp"
#include "fsi/coupler/coupling_config.hpp"
#include "fsi/coupler/error_before_coupling.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/partner_notice.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/coupled_time_step.hpp"
#include "fsi/fluid/fluid_checkpoint.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/postprocess/coupled_summary.hpp"

namespace fsi::fluid {
namespace {

using Configs = coupler::CoupledConfigs<FluidConfig, CoupledFluidSettings>;

Configs read_configs(const common::cli::Options& cli) {
  return coupler::read_coupled_configs(cli, "fluid", read_fluid_config,
                                       read_coupled_fluid_settings);
}

common::Mesh load_fluid_mesh(const FluidConfig& config, const common::RunDirectory& run,
                             MPI_Comm comm) {
  return common::load_mesh(
      common::config_mesh_spec(config.mesh.file, config.mesh.size, config.mesh.parameters,
                               /*order=*/1, run.path()),
      comm);
}

/// The fluid's proposal: the tableau's stable step for the expected flow speed (time_step_limit).
TimeStepProposal propose_time_step(const FluidSolver& solver, const FluidConfig& config,
                                   const CoupledFluidSettings& coupled) {
  const double speed = coupled.flow_speed > 0.0
                           ? coupled.flow_speed
                           : 2.0 * solver.boundary_state().max_boundary_speed();
  const StepLimit limit = solver.stable_step_for_speed(speed);
  std::ostringstream reason;
  // The combined limit is the proposal. The two pure limits alone can mislead: for forward Euler
  // and Heun, whose stability regions touch the imaginary axis only at 0, the pure convective
  // limit is tiny while the viscous part of the same nodes keeps the combined one finite.
  reason << config.time.tableau.name << " at flow speed " << speed << " m/s: combined "
         << limit.combined << " s (pure convective " << limit.convective << " s, pure viscous "
         << limit.viscous << " s)";
  TimeStepProposal proposal{limit.combined, config.time.safety, config.time.dt, reason.str()};
  // The length the fluid-cell limit of a solid coupled at quadrature points needs (the coupler
  // combines it with that solid's wave speed; time_step_agreement.hpp). This rank's cells: the
  // agreement's MIN reduction takes the smallest over the ranks.
  proposal.fluid_cell_size = common::smallest_altitude(solver.mesh().local);
  return proposal;
}

std::string joined(const std::vector<std::string>& words) {
  std::ostringstream os;
  for (const auto& w : words) os << (&w == &words.front() ? "" : " ") << w;
  return os.str();
}

/// Seconds per phase for summary.yaml: the coupler's own split, the fluid step and its pressure
/// solves (the solver's phases whose name says "pressure").
std::vector<std::pair<std::string, double>> summary_timings(const common::Timers& timers,
                                                            const coupler::FluidCoupling& coupling,
                                                            MPI_Comm comm) {
  std::vector<std::pair<std::string, double>> out;
  double fluid_step = 0.0, pressure = 0.0, output = 0.0, receive_wait = 0.0;
  for (const auto& row : timers.rows(comm)) {
    if (row.path == "fluid step")
      fluid_step = row.total_s;
    if (row.path.find("pressure") != std::string::npos && row.depth == 1)
      pressure += row.total_s;
    if (row.path == "output")
      output = row.total_s;
    if (row.path == "coupling receive")
      receive_wait = row.total_s;
  }
  const auto& c = coupling.timings();
  double phases[] = {c.locate, c.spread, c.interpolate, c.send, c.receive};
  common::global_max_in_place(comm, phases);
  out.emplace_back("fluid_step_s", fluid_step);
  out.emplace_back("pressure_solve_s", pressure);
  out.emplace_back("coupling_locate_s", phases[0]);
  out.emplace_back("coupling_spread_s", phases[1]);
  out.emplace_back("coupling_interpolate_s", phases[2]);
  out.emplace_back("coupling_send_s", phases[3]);
  out.emplace_back("coupling_receive_s", phases[4]);
  out.emplace_back("coupling_s", phases[0] + phases[1] + phases[2] + phases[3]);
  out.emplace_back("waiting_for_solid_s", receive_wait - phases[0]);
  out.emplace_back("output_s", output);
  return out;
}

/// Everything after the connection. Errors are told to the solid by the caller once
/// `stage.partner_listens` is set, at the time-step agreement; before, the caller leaves without
/// MPI_Finalize instead (error_before_coupling.hpp).
int run_connected(coupler::Participant& me, Configs& configs, const common::cli::Options& cli,
                  const std::vector<std::string>& command_line, coupler::CouplingStage& stage) {
  const MPI_Comm comm = me.comm();
  common::Timers timers;
  const auto run =
      coupler::open_coupled_run(comm, "fluid", cli, command_line, configs.doc.resolved_yaml());
  common::log::info("coupled run of ", cli.config_file.string(), " with the solid (",
                    me.partner_size(), " rank(s), transport ",
                    coupler::transport_kind_name(configs.coupled.transport.kind), "), output ",
                    run.path().string());

  const common::Mesh global = load_fluid_mesh(configs.own, run, comm);
  // Every rank holds the whole mesh here, so every rank throws the same error (collective).
  common::check_cell_orientation(global);
  const common::DistributedMesh mesh = common::distribute(global, comm);
  common::log::info("fluid mesh: ", mesh.num_global_nodes, " nodes, ", mesh.num_global_cells,
                    " cells on ", common::comm_size(comm), " rank(s)");
  FluidSolver solver(mesh, configs.own, &timers);
  // The state a restart resumes: before the handshake, which compares the restart steps of both
  // programs.
  const std::string config_hash = common::config_fingerprint(configs.doc.resolved_yaml());
  std::vector<double> force;
  if (cli.restart_dir) {
    force.assign(static_cast<std::size_t>(solver.dim()) * mesh.num_local_nodes(), 0.0);
    restore_fluid_state(*cli.restart_dir, config_hash, solver, force, "solid");
    solver.set_body_force(force);
  }

  const TimeStepProposal proposal = propose_time_step(solver, configs.own, configs.coupled);
  // The agreement's errors are the same on both sides; after it, the solid hears of ours.
  stage.partner_listens = true;
  const AgreedTimeStep agreed =
      agree_time_step(proposal, configs.coupled.transport.kind, configs.coupled.check_time_step);
  common::log::info("time step: ", agreed.explanation, "; fluid: ", proposal.stable_reason);
  // Checkpoints and stops (agreed with the solid each step). Its SIGTERM handler is installed
  // only now: before the agreement, mpirun's SIGTERM after a solid error must end this program,
  // not wait as a stop request inside the agreement's collective (error_before_coupling.hpp).
  common::RunGuard guard(comm, configs.own.checkpoint, run.path(),
                         {.program = "fluid", .config_hash = config_hash});

  coupler::FluidCouplingSettings cs;
  // What both programs must agree on, compared in the handshake; the solid's restart step must be
  // this one.
  cs.shared = coupler::shared_settings({.dt = agreed.dt,
                                        .end_time = configs.own.time.end_time,
                                        .fluid_density = configs.own.fluid.density,
                                        .transport = configs.coupled.transport.kind,
                                        .restart_step = solver.steps()});
  cs.location = configs.coupled.location;
  coupler::FluidCoupling coupling(me, mesh, cs);
  common::log::info("coupled with ", coupling.num_solid_nodes(),
                    " solid nodes; the solid decides the number of steps (to t = ",
                    configs.own.time.end_time, " s)");

  const bool restarted = cli.restart_dir.has_value();
  CoupledFluidLoop loop(solver, coupling, configs.coupled, agreed.dt, configs.own.time.end_time,
                        run, timers, guard, std::move(force), restarted);
  loop.run();
  common::log::info("timings:\n", timers.table(comm));

  postprocess::CoupledRunFacts facts;
  facts.run_dir = run.path();
  facts.scene = cli.config_file.parent_path().filename().string();
  facts.command_line = joined(command_line);
  facts.dt = agreed.dt;
  facts.dt_explanation = agreed.explanation;
  facts.steps = solver.steps();
  facts.time = solver.time();
  facts.wall_time_s = common::global_max(comm, timers.wall_s());
  facts.nodes = mesh.num_global_nodes;
  facts.cells = mesh.num_global_cells;
  facts.ranks = common::comm_size(comm);
  facts.timings = summary_timings(timers, coupling, comm);
  facts.settings = &configs.coupled.statistics;
  postprocess::write_coupled_summary(comm, facts);
  return 0;
}

}  // namespace

int run_coupled_fluid(const common::cli::Options& cli,
                      const std::vector<std::string>& command_line) {
  return coupler::run_participant(
      coupler::Side::fluid, [&] { return read_configs(cli); },
      [&](coupler::Participant& me, Configs& configs, coupler::CouplingStage& stage) {
        return run_connected(me, configs, cli, command_line, stage);
      });
}

}  // namespace fsi::fluid
