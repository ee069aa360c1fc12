// The explicit fractional-step Navier–Stokes solver (Oks et al. 2022, §2.1.3, eqs. 17–24).
#include "fsi/fluid/fluid_solver.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {
namespace {

// Times a phase when the caller gave timers; a no-op otherwise.
class Phase {
 public:
  Phase(common::Timers* timers, const char* name) : timers_(timers) {
    if (timers_)
      timers_->start(name);
  }
  ~Phase() {
    if (timers_)
      timers_->stop();
  }
  Phase(const Phase&) = delete;
  Phase& operator=(const Phase&) = delete;

 private:
  common::Timers* timers_;
};

}  // namespace

FluidSolver::FluidSolver(const common::DistributedMesh& mesh, const FluidConfig& config,
                         common::Timers* timers)
    : mesh_(mesh), config_(config), timers_(timers) {
  Phase setup(timers_, "setup");
  const int d = mesh.local.dim;
  const auto n = static_cast<std::size_t>(mesh.num_local_nodes());
  halo_ = std::make_unique<common::HaloExchange>(mesh.halo);
  ops_ = std::make_unique<P1Operators>(mesh.local, mesh.num_owned_cells);
  bcs_ = std::make_unique<BoundaryState>(mesh, config_.boundary_conditions, *halo_);

  mass_.assign(n, 0.0);
  ops_->add_lumped_mass(mass_);
  halo_->reverse_sum(mass_, 1);
  halo_->forward(mass_, 1);
  inverse_mass_.resize(n);
  for (std::size_t a = 0; a < n; ++a) inverse_mass_[a] = 1.0 / mass_[a];

  {
    Phase p(timers_, "pressure set-up");
    pressure_ =
        std::make_unique<PressureSystem>(mesh, *ops_, *bcs_, mass_, *halo_, config_.pressure);
  }
  const double nu_rate =
      config_.viscous_form == ViscousForm::symmetric
          ? 2.0 * config_.fluid.kinematic_viscosity  // grad-div doubles the bound
          : config_.fluid.kinematic_viscosity;
  limit_ =
      std::make_unique<TimeStepLimit>(mesh, *ops_, mass_, nu_rate, config_.time.tableau, *halo_);

  const int s = config_.time.tableau.stages;
  stage_rhs_.assign(static_cast<std::size_t>(s), std::vector<double>(n * d, 0.0));
  for (auto* v : {&u_, &u_old_, &u_stage_, &u_star_, &b_bar_, &grad_phi_}) v->assign(n * d, 0.0);
  phi_.assign(n, 0.0);
  phi_dirichlet_.assign(n, 0.0);
  rhs_p_.assign(n, 0.0);

  std::vector<double> u0(n * d, 0.0);
  if (!config_.initial_velocity.empty()) {
    FSI_CHECK(config_.initial_velocity.size() == static_cast<std::size_t>(d),
              config_.source << ": initial_velocity has " << config_.initial_velocity.size()
                             << " components, expected " << d << " (the mesh dimension)");
    for (std::size_t a = 0; a < n; ++a) {
      for (int k = 0; k < d; ++k) u0[d * a + k] = config_.initial_velocity[k];
    }
  }
  set_velocity(u0);
  bcs_->apply_pressure(0.0, config_.fluid.density, phi_);
}

FluidSolver::~FluidSolver() = default;

void FluidSolver::set_velocity(std::span<const double> u) {
  FSI_ASSERT(u.size() == u_.size(),
             "set_velocity: size " << u.size() << ", expected " << u_.size());
  std::copy(u.begin(), u.end(), u_.begin());
  apply_boundary_velocity(time_, u_);
  halo_->forward(u_, dim());
}

void FluidSolver::restore(std::span<const double> u, std::span<const double> phi, double time,
                          std::int64_t steps, double last_dt) {
  FSI_CHECK(u.size() == u_.size() && phi.size() == phi_.size(),
            "restore: " << u.size() << " velocity and " << phi.size() << " pressure values, this "
                        << "mesh needs " << u_.size() << " and " << phi_.size());
  std::copy(u.begin(), u.end(), u_.begin());
  std::copy(phi.begin(), phi.end(), phi_.begin());
  time_ = time;
  steps_ = steps;
  last_dt_ = last_dt;
}

void FluidSolver::set_body_force(std::span<const double> nodal_force) {
  if (nodal_force.empty()) {
    body_force_.clear();
    return;
  }
  FSI_ASSERT(nodal_force.size() == u_.size(), "set_body_force: size " << nodal_force.size());
  body_force_.assign(nodal_force.begin(), nodal_force.end());
}

void FluidSolver::set_body_acceleration(BodyAcceleration acceleration) {
  body_acceleration_ = std::move(acceleration);
}

void FluidSolver::request_reaction(const std::vector<char>& mask) {
  reaction_mask_ = mask;
  reaction_.assign(u_.size(), 0.0);
}

void FluidSolver::apply_boundary_velocity(double t, std::span<double> u) {
  bcs_->apply_velocity(t, u);  // eq. 3
  bcs_->apply_slip(u);
}

void FluidSolver::scale_by_inverse_mass(std::span<double> v) const {
  const int d = dim();
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    for (int k = 0; k < d; ++k) v[d * a + k] *= inverse_mass_[a];
  }
}

// B = -K(u) u + r_m (eq. 17): convection and viscosity (eqs. 12–14), outlet tractions, body forces.
void FluidSolver::assemble_rhs(double t, std::span<const double> u, std::span<double> b) {
  const int d = dim();
  {
    Phase p(timers_, "momentum assembly");
    std::fill(b.begin(), b.end(), 0.0);
    ops_->add_momentum_rhs(u, config_.fluid.kinematic_viscosity, config_.viscous_form, b,
                           config_.convection);
    bcs_->add_outlet_traction(t, config_.fluid.density, b);
  }
  {
    Phase p(timers_, "halo exchange");
    halo_->reverse_sum(b, d);
  }
  if (!body_force_.empty()) {
    const double inv_rho = 1.0 / config_.fluid.density;  // nodal forces in N -> kinematic
    for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
      for (int k = 0; k < d; ++k) b[d * a + k] += inv_rho * body_force_[d * a + k];
    }
  }
  if (body_acceleration_) {
    double g[3];
    for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
      body_acceleration_(t, mesh_.local.node(a), g);
      for (int k = 0; k < d; ++k) b[d * a + k] += mass_[a] * g[k];
    }
  }
}

// Eqs. 19–20 (and 22–23 with c = 1): L Phi = (D u* - r_c) / (c dt), u = u* - c dt M^{-1} G Phi,
// with L = -K_p (eq. 24). u_star holds owned values on entry; it receives the Dirichlet data of t.
void FluidSolver::project(double t, double c_dt, std::span<double> u_star,
                          std::span<double> u_out) {
  const int d = dim();
  apply_boundary_velocity(t, u_star);
  {
    Phase p(timers_, "halo exchange");
    halo_->forward(u_star, d);
  }
  {
    Phase p(timers_, "projection assembly");
    std::fill(rhs_p_.begin(), rhs_p_.end(), 0.0);
    ops_->add_divergence(u_star, rhs_p_);
    const double scale = -1.0 / c_dt;  // K_p Phi = -(D u*) / (c dt)
    for (double& r : rhs_p_) r *= scale;
    bcs_->apply_pressure(t, config_.fluid.density, phi_dirichlet_);
  }
  {
    Phase p(timers_, "pressure solve");
    pressure_->solve(rhs_p_, phi_dirichlet_, phi_);
  }
  {
    Phase p(timers_, "projection assembly");
    std::fill(grad_phi_.begin(), grad_phi_.end(), 0.0);
    ops_->add_gradient(phi_, grad_phi_);
  }
  {
    Phase p(timers_, "halo exchange");
    halo_->reverse_sum(grad_phi_, d);
  }
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    const double w = c_dt * inverse_mass_[a];
    for (int k = 0; k < d; ++k) u_out[d * a + k] = u_star[d * a + k] - w * grad_phi_[d * a + k];
  }
  apply_boundary_velocity(t, u_out);
  {
    Phase p(timers_, "halo exchange");
    halo_->forward(u_out, d);
  }
}

void FluidSolver::step(double dt) {
  FSI_CHECK(std::isfinite(dt) && dt > 0, "time step dt must be finite and > 0 (got " << dt << ")");
  const ButcherTableau& rk = config_.time.tableau;
  const int d = dim();
  const std::size_t owned = static_cast<std::size_t>(mesh_.num_owned_nodes) * d;
  const double t = time_;
  std::copy(u_.begin(), u_.end(), u_old_.begin());

  for (int i = 0; i < rk.stages; ++i) {
    const double t_i = t + rk.c[i] * dt;
    std::span<const double> u_i = u_;
    if (i > 0) {
      // Eq. 18: u^{i,*} = u^n + dt M^{-1} sum_{j<i} a_ij B^j.
      work_.assign(owned, 0.0);
      for (int j = 0; j < i; ++j) {
        const double a = rk.a_ij(i, j);
        if (a == 0.0)
          continue;
        for (std::size_t q = 0; q < owned; ++q) work_[q] += a * stage_rhs_[j][q];
      }
      scale_by_inverse_mass(work_);
      for (std::size_t q = 0; q < owned; ++q) u_star_[q] = u_old_[q] + dt * work_[q];
      project(t_i, rk.c[i] * dt, u_star_, u_stage_);  // eqs. 19–20
      u_i = u_stage_;
    }
    assemble_rhs(t_i, u_i, stage_rhs_[i]);  // B^i (eq. 17)
  }

  // Eq. 21: u^{n+1,*} = u^n + dt M^{-1} sum_i b_i B^i; then eqs. 22–23 project it.
  std::fill(b_bar_.begin(), b_bar_.end(), 0.0);
  for (int i = 0; i < rk.stages; ++i) {
    for (std::size_t q = 0; q < owned; ++q) b_bar_[q] += rk.b[i] * stage_rhs_[i][q];
  }
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    for (int k = 0; k < d; ++k) {
      u_star_[d * a + k] = u_old_[d * a + k] + dt * inverse_mass_[a] * b_bar_[d * a + k];
    }
  }
  project(t + dt, dt, u_star_, u_);

  time_ = t + dt;
  last_dt_ = dt;
  ++steps_;
  if (!reaction_mask_.empty())
    compute_reaction(dt);
}

// R_a = B-bar_a - (G Phi^{n+1})_a - M_a (u^{n+1}_a - u^n_a) / dt at the requested owned nodes.
void FluidSolver::compute_reaction(double dt) {
  const int d = dim();
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    if (!reaction_mask_[a])
      continue;
    for (int k = 0; k < d; ++k) {
      const std::size_t q = static_cast<std::size_t>(d * a + k);
      reaction_[q] = b_bar_[q] - grad_phi_[q] - mass_[a] * (u_[q] - u_old_[q]) / dt;
    }
  }
}

StepLimit FluidSolver::stable_step() const {
  return limit_->estimate(u_);
}

StepLimit FluidSolver::stable_step_for_speed(double speed) const {
  return limit_->estimate_uniform(speed);
}

std::vector<double> FluidSolver::pressure() const {
  std::vector<double> p(phi_.begin(), phi_.end());
  for (double& v : p) v *= config_.fluid.density;
  return p;
}

std::vector<double> FluidSolver::vorticity() const {
  const int nc = dim() == 2 ? 1 : 3;
  std::vector<double> w(static_cast<std::size_t>(mesh_.num_local_nodes() * nc), 0.0);
  ops_->add_vorticity(u_, w);
  halo_->reverse_sum(w, nc);
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    for (int k = 0; k < nc; ++k) w[nc * a + k] *= inverse_mass_[a];
  }
  halo_->forward(w, nc);
  return w;
}

double FluidSolver::kinetic_energy() const {
  const int d = dim();
  double e = 0;
  for (std::int32_t a = 0; a < mesh_.num_owned_nodes; ++a) {
    double u2 = 0;
    for (int k = 0; k < d; ++k) u2 += u_[d * a + k] * u_[d * a + k];
    e += 0.5 * mass_[a] * u2;
  }
  return common::global_sum(mesh_.comm, e);
}

}  // namespace fsi::fluid
