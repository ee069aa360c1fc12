#pragma once
// The explicit fractional-step Navier–Stokes solver of Oks et al. 2022, §2.1: equal-order P1
// velocity and pressure, lumped mass, EMAC convection, an explicit Runge–Kutta tableau with a
// projection at every stage (eqs. 18–23) and the assembled P1 Laplacian in place of D M^{-1} G (eq.
// 24).
//
// The pressure Phi is the full (kinematic) pseudo-pressure of eqs. 19–23, Phi = p/rho + O(dt), not
// an increment: the momentum right-hand side B (eq. 17) carries no pressure term, and each stage
// solves for the whole pressure that makes its velocity divergence-free.
//
// One code path for any number of ranks: operators are applied on the owned cells, summed into the
// owners (reverse halo sum) and copied to the ghosts (forward halo exchange).
//
//   FluidSolver solver(mesh, config);
//   while (solver.time() < t_end) solver.step(dt);
//   solver.velocity();  // dim values per local node, ghosts current
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/common/timer.hpp"
#include "fsi/fluid/boundary_state.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/p1_operators.hpp"
#include "fsi/fluid/pressure_system.hpp"
#include "fsi/fluid/time_step_limit.hpp"

namespace fsi::fluid {

/// @brief A body acceleration g(x, t) (m/s^2) added to the momentum equation at every stage time,
/// integrated with the lumped mass: f_a = M_a g(x_a, t). Writes dim values into g.
using BodyAcceleration = std::function<void(double t, const double* x, double* g)>;

class FluidSolver {
 public:
  /// @brief Set up operators, boundary data, the pressure system (factorisation / AMG set-up) and
  /// the initial state u = initial_velocity with the Dirichlet data of t = 0.
  /// Throws fsi::common::Error on every rank for configuration errors that need the mesh (unknown
  /// tags, non-P1 cells). @note Collective over mesh.comm. `timers` (optional) records the phases.
  FluidSolver(const common::DistributedMesh& mesh, const FluidConfig& config,
              common::Timers* timers = nullptr);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;

  /// @brief Advance from t_n to t_n + dt: s stages of eqs. 18–20, then eqs. 21–23. @note
  /// Collective.
  void step(double dt);

  /// @brief The stable step for the current velocity (before the safety factor). @note Collective.
  StepLimit stable_step() const;
  /// @brief The stable step for a uniform speed (start-up estimate). @note Collective.
  StepLimit stable_step_for_speed(double speed) const;

  /// @brief A constant nodal force vector (N; per unit depth in 2D) added to every stage until
  /// replaced: dim values per local node, read at owned nodes (already summed over ranks, as the
  /// coupler's spread forces S^T f are). Empty span: remove it.
  void set_body_force(std::span<const double> nodal_force);
  /// @brief A body acceleration evaluated at every stage time (analytic forcing; tests).
  void set_body_acceleration(BodyAcceleration acceleration);
  /// @brief Replace the velocity (dim per local node; owned values are used, ghosts refreshed and
  /// Dirichlet data of the current time imposed). For initial conditions and tests.
  void set_velocity(std::span<const double> u);
  /// @brief Resume from a checkpoint: u^n (dim per local node) and Phi^n (one per local node),
  /// owned and ghost values as stored, with the clock of the step that produced them. Nothing is
  /// recomputed (no Dirichlet data imposed, no halo exchange), so the next step repeats the
  /// uninterrupted run's bit for bit. Throws Error when the sizes do not match this mesh.
  void restore(std::span<const double> u, std::span<const double> phi, double time,
               std::int64_t steps, double last_dt);

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double last_dt() const { return last_dt_; }
  int dim() const { return mesh_.local.dim; }
  const common::DistributedMesh& mesh() const { return mesh_; }
  std::int32_t num_owned_nodes() const { return mesh_.num_owned_nodes; }

  /// @brief u^n: dim values per local node (node-major), ghosts current.
  std::span<const double> velocity() const { return u_; }
  /// @brief Velocity of owned node a: dim values (for interpolation by the coupler).
  const double* owned_velocity(std::int32_t a) const { return u_.data() + dim() * a; }
  /// @brief Phi^n, the kinematic pseudo-pressure (p / rho), one value per local node.
  std::span<const double> kinematic_pressure() const { return phi_; }
  /// @brief Pressure in Pa (rho Phi), one value per local node.
  std::vector<double> pressure() const;
  /// @brief Lumped-L2 vorticity: 1 value per local node in 2D, 3 in 3D. @note Collective.
  std::vector<double> vorticity() const;
  /// @brief Lumped mass M_a (complete on all local nodes).
  std::span<const double> lumped_mass() const { return mass_; }
  /// @brief Kinetic energy 1/2 sum_a M_a |u_a|^2 (m^5/s^2 per unit density). @note Collective.
  double kinetic_energy() const;
  /// @brief Nodal reaction of the last step at the requested nodes (see forces.hpp): dim values per
  /// local node, valid at owned nodes where `mask` was set by request_reaction().
  std::span<const double> reaction() const { return reaction_; }
  /// @brief Compute the reaction at these owned nodes after every step (mask: per local node).
  void request_reaction(const std::vector<char>& mask);

  const BoundaryState& boundary_state() const { return *bcs_; }
  const PressureSystem& pressure_system() const { return *pressure_; }
  const FluidConfig& config() const { return config_; }

 private:
  void assemble_rhs(double t, std::span<const double> u, std::span<double> b);  // B of eq. 17
  void project(double t, double c_dt, std::span<double> u_star, std::span<double> u_out);  // 19–20
  void apply_boundary_velocity(double t, std::span<double> u);
  void compute_reaction(double dt);
  void scale_by_inverse_mass(std::span<double> v) const;

  const common::DistributedMesh& mesh_;
  FluidConfig config_;
  common::Timers* timers_ = nullptr;
  std::unique_ptr<common::HaloExchange> halo_;
  std::unique_ptr<P1Operators> ops_;
  std::unique_ptr<BoundaryState> bcs_;
  std::vector<double> mass_, inverse_mass_;
  std::unique_ptr<PressureSystem> pressure_;
  std::unique_ptr<TimeStepLimit> limit_;

  double time_ = 0.0;
  double last_dt_ = 0.0;
  std::int64_t steps_ = 0;

  std::vector<double> u_, u_old_, phi_, phi_dirichlet_;
  std::vector<std::vector<double>> stage_rhs_;  ///< B^j, j = 1..s (owned values complete)
  std::vector<double> u_stage_, u_star_, b_bar_, grad_phi_, rhs_p_, work_;
  std::vector<double> body_force_;
  BodyAcceleration body_acceleration_;
  std::vector<char> reaction_mask_;
  std::vector<double> reaction_;
};

}  // namespace fsi::fluid
