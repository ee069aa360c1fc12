// The solid program of a coupled run, from the command line to the end (see
// coupled_solid_driver.hpp): read the configs, connect, agree on dt, hand-shake, loop, summarise.
#include "fsi/solid/coupled_solid_driver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "coupled_solid_loop.hpp"
#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/coupler/coupled_run.hpp"
#include "fsi/coupler/coupling_config.hpp"
#include "fsi/coupler/error_before_coupling.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/partner_notice.hpp"
#include "fsi/solid/coupled_critical_step.hpp"
#include "fsi/solid/coupled_solid_settings.hpp"
#include "fsi/solid/coupled_time_step.hpp"
#include "fsi/solid/coupling_points.hpp"
#include "fsi/solid/solid_config.hpp"

namespace fsi::solid {
namespace {

using Configs = coupler::CoupledConfigs<SolidConfig, CoupledSolidSettings>;

Configs read_configs(const common::cli::Options& cli) {
  Configs c =
      coupler::read_coupled_configs(cli, "solid", read_solid_config, read_coupled_solid_settings);
  FSI_CHECK(c.own.time.end_time > 0.0, cli.config_file.string()
                                           << ": time.end_time must be > 0 in a coupled scene (got "
                                           << c.own.time.end_time
                                           << "): the solid program decides when the run ends");
  return c;
}

common::Mesh load_solid_mesh(const SolidConfig& config, const common::RunDirectory& run,
                             MPI_Comm comm) {
  return common::load_mesh(
      common::config_mesh_spec(config.mesh.file, config.mesh.size, config.mesh.parameters,
                               /*order=*/2, run.path()),
      comm);
}

std::int64_t number_of_steps(const SolidTimeSettings& time, double dt) {
  // end_time / dt rounded up, but a quotient within round-off of an integer is that integer.
  const double q = time.end_time / dt;
  auto steps = static_cast<std::int64_t>(std::ceil(q - 1e-9 * std::max(1.0, q)));
  if (time.max_steps > 0)
    steps = std::min(steps, time.max_steps);
  return steps;
}

void write_solid_summary(MPI_Comm comm, const common::RunDirectory& run, const SolidModel& model,
                         const CriticalStep& critical, const CoupledSolidLoop& loop,
                         const common::Timers& timers, double relaxation,
                         std::int64_t coupling_points) {
  double step = 0.0, coupling = 0.0, points = 0.0, output = 0.0;
  for (const auto& row : timers.rows(comm)) {
    if (row.path == "solid step")
      step = row.total_s;
    if (row.path == "coupling points out" || row.path == "coupling points in")
      points += row.total_s;
    if (row.path == "coupling send" || row.path == "coupling receive")
      coupling += row.total_s;
    if (row.path == "output")
      output = row.total_s;
  }
  common::SummaryWriter s;
  s.set("solid_steps", loop.steps());
  s.set("solid_step_s", step);
  s.set("solid_coupling_s", coupling);       // the exchange: sending, and waiting for the fluid
  s.set("solid_coupling_points_s", points);  // mapping to and from the coupling points
  s.set("solid_output_s", output);
  s.set("solid_wall_time_s", common::global_max(comm, timers.wall_s()));
  s.set("solid_critical_step", critical.dt);
  s.set("solid_wave_speed", critical.wave_speed);
  s.set("solid_min_size", critical.min_size);
  s.set("solid_density", model.density());
  s.set("extra_inertia_relaxation", relaxation);
  // How well the immersed solid kept its volume (it moves with an incompressible fluid: J = 1).
  s.set("solid_volume_ratio", loop.volume_record().volume_ratio);
  s.set("solid_j_min", loop.volume_record().j_min);
  s.set("solid_j_max", loop.volume_record().j_max);
  s.set("solid_nodes", static_cast<std::int64_t>(model.num_nodes()));
  s.set("solid_coupling_points", coupling_points);
  s.set("solid_cells", static_cast<std::int64_t>(model.num_cells()));
  s.set("solid_ranks", common::comm_size(comm));
  s.write(comm, run.path() / "solid-summary.yaml");
}

/// Everything after the connection. `stage.partner_listens` is set once the fluid can hear of an
/// error (error_before_coupling.hpp).
int run_connected(coupler::Participant& me, const Configs& c, const common::cli::Options& cli,
                  const std::vector<std::string>& command_line, coupler::CouplingStage& stage) {
  const MPI_Comm comm = me.comm();
  common::Timers timers;
  const auto run =
      coupler::open_coupled_run(comm, "solid", cli, command_line, c.doc.resolved_yaml());
  if (common::comm_size(comm) > 1) {
    common::log::warning("the coupled solid runs on its rank 0; the other ",
                         common::comm_size(comm) - 1, " solid rank(s) only take part in checks");
  }

  const common::Mesh mesh = load_solid_mesh(c.own, run, comm);
  const SolidModel model(mesh, Material(c.own.law, c.own.lame), c.own.density, c.own.conditions,
                         /*allow_floating=*/true);
  const double rho_eff = std::min(c.own.density, c.coupled.fluid_density);
  const CriticalStep critical = critical_step(model, rho_eff);
  std::ostringstream reason;
  reason << "critical step h_min / c = " << critical.min_size << " m / " << critical.wave_speed
         << " m/s at cell " << critical.cell << " (shear wave speed at rho = " << rho_eff
         << " kg/m^3)";
  common::log::info("solid: ", model.num_nodes(), " nodes, ", model.num_cells(), " ",
                    common::cell_type_name(mesh.cell_type), " cells, rho_s = ", model.density(),
                    " kg/m^3, rho_f = ", c.coupled.fluid_density, " kg/m^3; ", reason.str());

  // The coupler's "nodes" are the solid's coupling points (coupling_points.hpp): its nodes, or
  // the quadrature points of its cells; the fluid does not know which. Built on every rank, so
  // that a bad quadrature_degree stops them all before the first collective call.
  CouplingPoints points(model, c.coupled.points, c.coupled.quadrature_degree);
  if (points.kind() == CouplingPointKind::quadrature) {
    common::log::info("coupling at ", points.num_points(), " quadrature points (",
                      points.points_per_cell(), " per cell, degree ", c.coupled.quadrature_degree,
                      "): velocity L2-projected onto the nodes, forces spread by the transpose");
  }

  TimeStepProposal proposal{critical.dt, c.coupled.safety, c.own.time.dt, reason.str()};
  // Coupled at quadrature points, the solid's pushes act on the fluid's nodal masses: the step is
  // also bound by the fluid's cells (time_step_agreement.hpp).
  if (points.kind() == CouplingPointKind::quadrature)
    proposal.cell_bound_wave_speed = critical.wave_speed;
  // The agreement's errors are the same on both sides; after it, the fluid hears of ours.
  stage.partner_listens = true;
  const AgreedTimeStep agreed =
      agree_time_step(proposal, c.coupled.transport.kind, c.coupled.check_time_step);
  common::log::info("time step: ", agreed.explanation);

  // Checkpoints and stops (agreed with the fluid each step), and the state a restart resumes.
  const std::string config_hash = common::config_fingerprint(c.doc.resolved_yaml());
  common::RunGuard guard(comm, c.own.checkpoint, run.path(),
                         {.program = "solid", .config_hash = config_hash});
  std::optional<CoupledSolidRestart> restart;
  if (cli.restart_dir)
    restart = read_coupled_solid_restart(comm, *cli.restart_dir, config_hash, model);

  std::vector<std::int64_t> ids;
  if (common::comm_rank(comm) == 0) {
    ids.resize(static_cast<std::size_t>(points.num_points()));
    std::iota(ids.begin(), ids.end(), std::int64_t{0});
  }
  coupler::SolidCouplingSettings cs;
  // What both programs must agree on, compared in the handshake. Both must resume from the same
  // step: a mismatch fails the handshake on both sides, naming both steps.
  cs.shared = coupler::shared_settings({.dt = agreed.dt,
                                        .end_time = c.own.time.end_time,
                                        .fluid_density = c.coupled.fluid_density,
                                        .transport = c.coupled.transport.kind,
                                        .restart_step = restart ? restart->step : 0});
  coupler::SolidCoupling coupling(me, model.dim(), ids, cs);

  CoupledSolidRunSettings rs;
  rs.dt = agreed.dt;
  rs.steps = number_of_steps(c.own.time, agreed.dt);
  rs.max_speed =
      c.coupled.max_speed > 0.0 ? c.coupled.max_speed : std::numeric_limits<double>::infinity();
  rs.fluid_density = c.coupled.fluid_density;
  rs.extra_inertia = c.coupled.extra_inertia;
  rs.output_every = c.own.output.every;
  rs.qoi_every = c.own.output.qoi_every;
  const double relaxation = std::min(1.0, c.coupled.fluid_density / c.own.density);
  if (c.own.density != c.coupled.fluid_density) {
    common::log::info("extra inertia (rho_s - rho_f) = ", c.own.density - c.coupled.fluid_density,
                      " kg/m^3 on the solid side ",
                      rs.extra_inertia ? "(relaxation " + std::to_string(relaxation) + ")"
                                       : std::string("switched OFF (coupling.extra_inertia)"));
  }
  common::log::info("coupled with ", coupling.num_fluid_ranks(), " fluid rank(s): ", rs.steps,
                    " steps of ", rs.dt, " s to t = ", rs.steps * rs.dt, " s");

  FSI_CHECK(!restart || restart->step < rs.steps, "--restart: the checkpoint is at step "
                                                      << restart->step << ", the end of this run ("
                                                      << rs.steps
                                                      << " steps): raise time.end_time to run on");
  CoupledSolidLoop loop(comm, model, coupling, c.own.points, rs, run, timers, guard, &points,
                        restart ? &*restart : nullptr);
  loop.run();
  write_solid_summary(comm, run, model, critical, loop, timers, relaxation, points.num_points());
  {
    common::ScopedTimer t(timers, "coupling finalize");
    coupling.finalize(loop.last_control());  // the fluid writes the final checkpoint on request
  }
  if (loop.last_control().checkpoint)
    loop.write_checkpoint();
  common::log::info("timings:\n", timers.table(comm));
  return 0;
}

}  // namespace

int run_coupled_solid(const common::cli::Options& cli,
                      const std::vector<std::string>& command_line) {
  return coupler::run_participant(
      coupler::Side::solid, [&] { return read_configs(cli); },
      [&](coupler::Participant& me, const Configs& configs, coupler::CouplingStage& stage) {
        return run_connected(me, configs, cli, command_line, stage);
      });
}

}  // namespace fsi::solid
