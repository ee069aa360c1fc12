// The solid side of Oks et al. 2022, Algorithm 1, step by step (see coupled_solid_loop.hpp).
#include "coupled_solid_loop.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/solid/solid_checkpoint.hpp"

namespace fsi::solid {
namespace {

std::vector<std::string> series_columns(const std::vector<PointProbe>& probes, int dim) {
  std::vector<std::string> columns{"time"};
  const char* axes[] = {"_x", "_y", "_z"};
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const std::string name = p == 0 ? std::string("tip") : probes[p].name;
    for (int k = 0; k < dim; ++k) columns.push_back(name + axes[k]);
  }
  const char* force_axes[] = {"flag_drag", "flag_lift", "flag_force_z"};
  for (int k = 0; k < dim; ++k) columns.emplace_back(force_axes[k]);
  columns.emplace_back("elastic_energy");
  // Volume conservation of the immersed solid (SolidModel::volume_statistics): it moves with the
  // incompressible fluid, so any drift from 1 is the coupling's error, not the material's.
  for (const char* name : {"volume_ratio", "j_min", "j_max"}) columns.emplace_back(name);
  return columns;
}

}  // namespace

CoupledSolidLoop::CoupledSolidLoop(MPI_Comm comm, const SolidModel& model,
                                   coupler::SolidCoupling& coupling,
                                   const std::vector<PointSettings>& points,
                                   const CoupledSolidRunSettings& run,
                                   const common::RunDirectory& dir, common::Timers& timers,
                                   common::RunGuard& guard, CouplingPoints* coupling_points,
                                   const CoupledSolidRestart* restart)
    : comm_(comm),
      root_(common::comm_rank(comm) == 0),
      model_(model),
      coupling_(coupling),
      run_(run),
      timers_(timers),
      guard_(guard),
      points_(coupling_points),
      flag_force_(static_cast<std::size_t>(model.dim()), 0.0),
      // Plain progress lines, never a live bar: the two programs share one terminal, and mpirun
      // gives each a pty, so a bar from each would overwrite the other's.
      progress_(comm, {.label = "solid",
                       .t_start = restart ? run.dt * static_cast<double>(restart->step) : 0.0,
                       .t_end = run.dt * run.steps,
                       .step_start = restart ? restart->step : 0,
                       .live = false}),
      watchdog_("solid", &common::pending_stop_signal) {
  for (const PointSettings& p : points) {
    probes_.push_back(locate_point(model.mesh(), p.name, p.x, p.where));
  }
  if (restart)
    step_ = restart->step;
  if (!root_)
    return;
  FSI_ASSERT(points_ != nullptr, "the solid's rank 0 needs its coupling points");
  solid_.emplace(model);
  if (run.extra_inertia) {
    extra_.emplace(model.lumped_mass(), model.prescribed(), model.density(), run.fluid_density);
  }
  const std::size_t n = static_cast<std::size_t>(model.num_dofs());
  sent_.assign(n, 0.0);
  velocity_.assign(n, 0.0);
  const std::size_t point_values = static_cast<std::size_t>(points_->num_points()) * model.dim();
  point_positions_.assign(point_values, 0.0);
  point_forces_.assign(point_values, 0.0);
  incoming_.assign(point_values, 0.0);
  previous_velocity_.assign(n, 0.0);
  von_mises_.assign(static_cast<std::size_t>(model.num_nodes()), 0.0);
  jacobian_.assign(static_cast<std::size_t>(model.num_nodes()), 0.0);
  fields_ = std::make_unique<common::XdmfWriter>(MPI_COMM_SELF, dir.path(), "solid", model.mesh());
  series_ = std::make_unique<common::QoiWriter>(MPI_COMM_SELF, dir.path() / "solid-qoi.csv",
                                                series_columns(probes_, model.dim()));
  if (restart) {
    // The state after step n as it was (d^n, u~^n, g^n); the flag force of that row is not
    // stored, so the series continues with step n + 1 (the earlier run holds rows up to n).
    solid_->restore(restart->displacement, time(), static_cast<long>(step_));
    velocity_ = restart->velocity;
    previous_velocity_ = restart->velocity;
    if (extra_)
      extra_->restore(restart->velocity, restart->extra_force);
  }
  if (solid_)  // the volume record starts from the state the run starts in (restart or rest)
    volume_record_ = model_.volume_statistics(solid_->displacement());
  write_fields();
  if (!restart)
    record();
}

CoupledSolidLoop::~CoupledSolidLoop() = default;

void CoupledSolidLoop::run() {
  while (step_ < run_.steps) {
    step();
    // Every qoi_every steps, and the last step: the series reaches the end of the run (the fluid
    // joins its own rows up to the solid's last time).
    if (run_.qoi_every > 0 && (step_ % run_.qoi_every == 0 || step_ == run_.steps))
      record();
    if (run_.output_every > 0 && step_ % run_.output_every == 0)
      write_fields();
    progress_.update(step_, time());
    watchdog_.step_done();
    decide();
  }
  const bool written = run_.output_every > 0 && step_ % run_.output_every == 0;
  if (step_ > 0 && !written)
    write_fields();
  close_outputs();
  progress_.finish(step_, time());
}

void CoupledSolidLoop::close_outputs() {
  if (root_) {
    fields_->close();
    series_.reset();  // closes solid-qoi.csv before the fluid, released by finalize, reads it
  }
}

// Both programs checkpoint and stop after the same step: this solid's decision ORed with the
// fluid's (sent with this step's velocities). The fluid learns the result from the next STEP and
// writes its checkpoint before it answers; this one is written once the answer is in (step()),
// or after the BYE exchange of a stop or of the end.
void CoupledSolidLoop::decide() {
  const common::RunGuard::Decision mine = guard_.after_step(step_);
  agreed_ = coupler::StepControl{mine.checkpoint, mine.stop.signal} | coupling_.partner_control();
  if (agreed_.stop_signal == 0)
    return;
  close_outputs();
  {
    common::ScopedTimer t(timers_, "coupling finalize");
    coupling_.finalize(agreed_);
  }
  // The fluid has answered the stop (finalize exchanged BYE): the checkpoint may take as long as
  // it needs (stop_watchdog.hpp).
  watchdog_.disarm();
  if (agreed_.checkpoint)
    write_checkpoint();
  guard_.stop(common::StopRequest{agreed_.stop_signal}, step_, time());  // throws RunStopped
}

void CoupledSolidLoop::write_checkpoint() {
  common::ScopedTimer t(timers_, "checkpoint");
  const std::int64_t nodes = model_.num_nodes();
  const int dim = model_.dim();
  common::CheckpointWriter w = guard_.begin_checkpoint(step_, time());
  // Rank 0 holds the solid and writes; the other ranks only take part in the collective writes.
  std::vector<double> no_extra;
  if (root_ && !extra_)
    no_extra.assign(velocity_.size(), 0.0);
  const std::span<const double> none;
  write_nodal(w, comm_, "displacement", root_ ? solid_->displacement() : none, nodes, dim);
  write_nodal(w, comm_, "velocity", velocity_, nodes, dim);
  write_nodal(w, comm_, "extra_inertia_force",
              root_ && extra_ ? extra_->force() : std::span<const double>(no_extra), nodes, dim);
  guard_.commit_checkpoint(w);
}

void CoupledSolidLoop::step() {
  if (root_) {
    // Algorithm 1, line 13 of the previous step: x^n and f^n = f_el(d^n) + g^n, mapped to the
    // coupling points (the nodes themselves, or the cells' quadrature points: the transpose of
    // the L2 projection there, coupling_points.hpp). Solid work, timed apart from the exchange.
    common::ScopedTimer t(timers_, "coupling points out");
    const auto f = solid_->forces();
    for (std::size_t i = 0; i < sent_.size(); ++i) {
      sent_[i] = f[i] + (extra_ ? extra_->force()[i] : 0.0);
    }
    points_->positions(solid_->positions(), point_positions_);
    points_->point_forces(sent_, point_forces_);
  }
  {
    common::ScopedTimer t(timers_, "coupling send");
    if (root_)
      coupling_.send(point_positions_, point_forces_, agreed_);
    else
      coupling_.send({}, {}, agreed_);
  }
  {
    // Algorithm 1, line 10: u~^{n+1} = J u^{n+1} at the coupling points.
    common::ScopedTimer t(timers_, "coupling receive");
    coupling_.receive_velocities(incoming_);
  }
  // The fluid has written its checkpoint of step n before these velocities: now this one, of
  // the state still at step n (u~^n in velocity_).
  if (agreed_.checkpoint)
    write_checkpoint();
  if (root_) {
    common::ScopedTimer t(timers_, "coupling points in");
    points_->nodal_velocity(incoming_, velocity_);  // the nodes' u~^{n+1}
  }
  check_velocity();
  advance();
  ++step_;
}

void CoupledSolidLoop::check_velocity() {
  bool ok = true;
  std::ostringstream why;
  if (root_) {
    const int dim = model_.dim();
    for (std::size_t i = 0; ok && i < velocity_.size(); i += static_cast<std::size_t>(dim)) {
      double speed2 = 0.0;
      for (int k = 0; k < dim; ++k) speed2 += velocity_[i + k] * velocity_[i + k];
      if (!std::isfinite(speed2) || speed2 > run_.max_speed * run_.max_speed) {
        const std::size_t node = i / dim;
        const auto x = solid_->positions().subspan(i, dim);
        why << "step " << step_ + 1 << " (t = " << time() + run_.dt << " s): solid node " << node
            << " at (" << x[0] << ", " << x[1]
            << (dim == 3 ? ", " + std::to_string(x[2]) : std::string()) << ") moves at "
            << std::sqrt(speed2) << " m/s (bound: coupling.max_speed = " << run_.max_speed << ")"
            << ": the explicit coupling is unstable at dt = " << run_.dt
            << " s (lower time.dt or coupling.safety); the last good state is in solid.xdmf";
        ok = false;
      }
    }
  }
  common::collective_check(comm_, ok, why.str());
}

void CoupledSolidLoop::advance() {
  common::ScopedTimer t(timers_, "solid step");
  bool ok = true;
  std::string why;
  if (root_) {
    try {
      // Algorithm 1, lines 11-12: d^{n+1} = d^n + dt u~^{n+1}, then f_el(d^{n+1}).
      solid_->advance(velocity_, run_.dt);
      if (extra_)
        extra_->update(velocity_, run_.dt);  // g^{n+1} from a^{n+1}
      flag_force(sent_);
      previous_velocity_ = velocity_;
    } catch (const InvertedElementError& e) {
      ok = false;
      std::ostringstream os;
      os << "step " << step_ + 1 << " (t = " << time() + run_.dt << " s): " << e.what()
         << ". Either the solid really deforms this much (refine its mesh), or the explicit "
            "coupling is unstable at dt = "
         << run_.dt << " s (lower time.dt or coupling.safety); the last good state (step " << step_
         << ", t = " << time() << " s) is in solid.xdmf";
      why = os.str();
      // FsiSolid::advance has put back d^n; keep it for the user unless it is written already.
      const bool written = step_ == 0 || (run_.output_every > 0 && step_ % run_.output_every == 0);
      if (!written)
        write_fields();  // root only, like this branch
    }
  }
  common::collective_check(comm_, ok, why);
}

void CoupledSolidLoop::flag_force(std::span<const double> sent) {
  // The flag's part of the body force (postprocess/coupled_series.hpp): -sum f_s + (rho_f/rho_s)
  // sum m a, with a = (u~^{n+1} - u~^n) / dt on the free unknowns.
  const int dim = model_.dim();
  const auto& mass = model_.lumped_mass();
  const auto& held = model_.prescribed();
  const double inertia = run_.fluid_density / model_.density();
  std::fill(flag_force_.begin(), flag_force_.end(), 0.0);
  for (std::size_t i = 0; i < sent.size(); ++i) {
    const double a = held[i] ? 0.0 : (velocity_[i] - previous_velocity_[i]) / run_.dt;
    flag_force_[i % dim] += -sent[i] + inertia * mass[i] * a;
  }
}

void CoupledSolidLoop::record() {
  if (!root_)
    return;
  common::ScopedTimer t(timers_, "output");
  const int dim = model_.dim();
  std::vector<double> row{time()};
  std::vector<double> value(static_cast<std::size_t>(dim));
  for (const PointProbe& p : probes_) {
    p.evaluate(solid_->displacement(), dim, value);
    row.insert(row.end(), value.begin(), value.end());
  }
  row.insert(row.end(), flag_force_.begin(), flag_force_.end());
  row.push_back(solid_->elastic_energy());
  const VolumeStatistics volume = model_.volume_statistics(solid_->displacement());
  row.insert(row.end(), {volume.volume_ratio, volume.j_min, volume.j_max});
  volume_record_.volume_ratio = volume.volume_ratio;
  volume_record_.j_min = std::min(volume_record_.j_min, volume.j_min);
  volume_record_.j_max = std::max(volume_record_.j_max, volume.j_max);
  series_->write_row(row);
}

void CoupledSolidLoop::write_fields() {
  if (!root_)
    return;
  common::ScopedTimer t(timers_, "output");
  model_.nodal_stress_fields(solid_->displacement(), von_mises_, jacobian_);
  fields_->begin_step(time());
  fields_->write_node_field("displacement", solid_->displacement(), model_.dim());
  fields_->write_node_field("velocity", previous_velocity_, model_.dim());
  fields_->write_node_field("von_mises", von_mises_, 1);
  fields_->write_node_field("J", jacobian_, 1);
  fields_->end_step();
}

}  // namespace fsi::solid
