// The fluid side of Oks et al. 2022, Algorithm 1, step by step (see coupled_fluid_loop.hpp).
#include "coupled_fluid_loop.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/fluid/fluid_checkpoint.hpp"
#include "fsi/postprocess/coupled_series.hpp"

namespace fsi::fluid {
namespace {

/// Drag along e_x, lift along e_y, as Turek & Hron define them.
std::vector<ForceSettings> body_force_settings(const CoupledFluidSettings& s, int dim) {
  ForceSettings f;
  f.name = "body";
  f.boundaries = s.body_boundaries;
  f.drag_direction.assign(static_cast<std::size_t>(dim), 0.0);
  f.lift_direction.assign(static_cast<std::size_t>(dim), 0.0);
  f.drag_direction[0] = 1.0;
  f.lift_direction[1] = 1.0;
  return {f};
}

/// The speed above which the flow counts as diverged: the fluid's own stability.max_speed, or 100
/// times the largest boundary speed (the fluid's default; at least 1 m/s for a flow at rest).
double speed_bound(const FluidSolver& solver) {
  const double configured = solver.config().stability.max_speed;
  if (configured > 0.0)
    return configured;
  return 100.0 * std::max(solver.boundary_state().max_boundary_speed(), 0.01);
}

}  // namespace

CoupledFluidLoop::CoupledFluidLoop(FluidSolver& solver, coupler::FluidCoupling& coupling,
                                   const CoupledFluidSettings& settings, double dt, double end_time,
                                   const common::RunDirectory& run, common::Timers& timers,
                                   common::RunGuard& guard, std::vector<double> force,
                                   bool restarted)
    : solver_(solver),
      coupling_(coupling),
      settings_(settings),
      dt_(dt),
      timers_(timers),
      guard_(guard),
      force_(force.empty() ? std::vector<double>(static_cast<std::size_t>(solver.dim()) *
                                                     solver.mesh().num_local_nodes(),
                                                 0.0)
                           : std::move(force)),
      max_speed_(speed_bound(solver)),
      fields_(solver.mesh(), run.path(), "fluid"),
      series_(solver.mesh().comm, run.path() / postprocess::kFluidSeriesFile,
              {"time", "body_drag", "body_lift", "kinetic_energy"}),
      // Plain progress lines, never a live bar: the two programs share one terminal, and mpirun
      // gives each a pty, so a bar from each would overwrite the other's.
      progress_(solver.mesh().comm,
                // (a restart at the end: the solid refuses it after the handshake)
                {.label = "fluid",
                 .t_start = solver.time(),
                 .t_end = std::max(end_time, solver.time() + dt),
                 .step_start = solver.steps(),
                 .live = false}),
      watchdog_("fluid", &common::pending_stop_signal) {
  if (!settings.body_boundaries.empty()) {
    const auto forces = body_force_settings(settings, solver.dim());
    body_.emplace(solver.mesh(), solver.boundary_state(), forces, solver.config().fluid.density);
    solver_.request_reaction(body_->mask());
  }
  write_fields();
  // A restarted run's body reaction of its first row is not stored: the series continues after
  // the restart step (the earlier run holds the rows up to it).
  if (!restarted)
    record();
}

void CoupledFluidLoop::run() {
  while (true) {
    bool more = false;
    {
      common::ScopedTimer t(timers_, "coupling receive");
      more = coupling_.receive();
    }
    const coupler::StepControl agreed = coupling_.partner_control();
    // The solid has answered a stop: it is alive, and the checkpoint that follows may take as
    // long as it needs (stop_watchdog.hpp).
    if (agreed.stop_signal != 0)
      watchdog_.disarm();
    follow(agreed);
    if (!more) {
      // The solid has finalized: the run is over, or both were stopped after the last step.
      if (agreed.stop_signal != 0)
        stop(agreed);
      break;
    }
    step();
    const std::int64_t n = solver_.steps();
    const auto& out = solver_.config().output;
    if (out.qoi_every > 0 && n % out.qoi_every == 0)
      record();
    if (out.every > 0 && n % out.every == 0)
      write_fields();
    progress_.update(n, solver_.time());
    watchdog_.step_done();
  }
  {
    common::ScopedTimer t(timers_, "coupling finalize");
    coupling_.finalize();
  }
  const auto& out = solver_.config().output;
  const bool written = out.every > 0 && solver_.steps() % out.every == 0;
  if (solver_.steps() > 0 && !written)
    write_fields();
  progress_.finish(solver_.steps(), solver_.time());
}

void CoupledFluidLoop::step() {
  {
    // f_f = S f_s (eqs. 51-52): the solid's forces at x^n on the fluid nodes, halo-summed.
    common::ScopedTimer t(timers_, "coupling spread");
    coupling_.spread(force_);
  }
  solver_.set_body_force(force_);
  {
    // Algorithm 1, line 9: (u^{n+1}, p^{n+1}) with the spread force.
    common::ScopedTimer t(timers_, "fluid step");
    solver_.step(dt_);
  }
  check_flow();
  if (settings_.stability_check_every > 0 &&
      solver_.steps() % settings_.stability_check_every == 0) {
    check_convective_limit();
  }
  // This program's checkpoint/stop decision goes to the solid with the velocities; the agreed
  // one (the solid's OR this) comes back with the next STEP or BYE and is followed then, so that
  // both programs write and stop after the same step.
  const common::RunGuard::Decision mine = guard_.after_step(solver_.steps());
  {
    // Algorithm 1, line 10: u~ = J u^{n+1} at the solid nodes (J evaluated at x^n), to the solid.
    common::ScopedTimer t(timers_, "coupling send");
    coupling_.send_velocities(solver_.velocity(),
                              coupler::StepControl{mine.checkpoint, mine.stop.signal});
  }
}

void CoupledFluidLoop::follow(const coupler::StepControl& agreed) {
  if (!agreed.checkpoint)
    return;
  // The state after the step the control is for: nothing has stepped since (receive() only
  // located the solid's new positions).
  common::ScopedTimer t(timers_, "checkpoint");
  common::CheckpointWriter w = guard_.begin_checkpoint(solver_.steps(), solver_.time());
  write_fluid_state(w, solver_, force_);
  guard_.commit_checkpoint(w);
}

void CoupledFluidLoop::stop(const coupler::StepControl& agreed) {
  {
    common::ScopedTimer t(timers_, "coupling finalize");
    coupling_.finalize();
  }
  fields_.close();
  progress_.finish(solver_.steps(), solver_.time());
  guard_.stop(common::StopRequest{agreed.stop_signal}, solver_.steps(), solver_.time());
}

void CoupledFluidLoop::check_flow() {
  const auto& mesh = solver_.mesh();
  const double u_max =
      common::global_max_abs(mesh.comm, solver_.velocity(), mesh.num_owned_nodes, solver_.dim());
  FSI_CHECK(std::isfinite(u_max) && u_max <= max_speed_,
            "the coupled run diverged at step "
                << solver_.steps() << " (t = " << solver_.time()
                << " s): the largest fluid speed is " << u_max << " m/s, above the bound "
                << max_speed_
                << " m/s (fluid.yaml stability.max_speed). The explicit coupling "
                   "is unstable at dt = "
                << dt_
                << " s: lower time.dt (or coupling.safety in solid.yaml) and rerun; the last "
                   "good fields are in fluid.xdmf");
}

void CoupledFluidLoop::check_convective_limit() {
  const StepLimit limit = solver_.stable_step();
  if (limit.combined >= dt_)
    return;
  std::ostringstream where;
  for (std::size_t k = 0; k < limit.worst_position.size(); ++k) {
    where << (k ? ", " : "(") << limit.worst_position[k];
  }
  where << ")";
  FSI_FAIL("step " << solver_.steps() << " (t = " << solver_.time()
                   << " s): the flow now needs a step below " << limit.combined
                   << " s (convective limit " << limit.convective << " s, viscous " << limit.viscous
                   << " s, set at node " << limit.worst_node << " " << where.str()
                   << ") but the coupled run uses dt = " << dt_
                   << " s: the flow is faster than coupling.flow_speed assumed at start; raise "
                      "coupling.flow_speed in fluid.yaml (or lower time.dt) and rerun");
}

void CoupledFluidLoop::record() {
  common::ScopedTimer t(timers_, "output");
  double drag = 0.0, lift = 0.0;
  if (body_ && solver_.steps() > 0) {
    const auto forces = body_->compute(solver_.reaction());
    drag = forces.front().drag;
    lift = forces.front().lift;
  }
  const double energy = solver_.kinetic_energy() * solver_.config().fluid.density;
  series_.write_row({solver_.time(), drag, lift, energy});
}

void CoupledFluidLoop::write_fields() {
  common::ScopedTimer t(timers_, "output");
  fields_.begin_step(solver_.time());
  fields_.write_node_field("velocity", solver_.velocity(), solver_.dim());
  const auto p = solver_.pressure();
  fields_.write_node_field("pressure", p, 1);
  fields_.end_step();
}

}  // namespace fsi::fluid
