#pragma once
// Implicit Newmark time integration of M d'' + f_int(d) = f_ext(d) (Oks et al. 2022, eqs. 41-43):
//   d_n+1 = d_n + dt v_n + dt^2 [(1/2 - beta) a_n + beta a_n+1]            (eq. 42)
//   v_n+1 = v_n + dt [(1 - gamma) a_n + gamma a_n+1]                        (eq. 43)
//   M a_n+1 + f_int(d_n+1) = f_ext(d_n+1)                                   (eq. 41)
// solved for d_n+1 by Newton with the effective tangent K_T + M / (beta dt^2), from the predictor
// d_n + dt v_n (newmark.cpp says why not the constant-acceleration one). With the default
// beta = 1/4, gamma = 1/2 (trapezoidal rule) the scheme is second order, unconditionally stable and
// without numerical damping; gamma > 1/2 damps high frequencies (then beta >= (gamma + 1/2)^2 / 4).
#include <span>
#include <vector>

#include "fsi/solid/linear_solver.hpp"
#include "fsi/solid/newton.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {

/// @brief Newmark parameters (YAML block `newmark`).
struct NewmarkSettings {
  double beta = 0.25;
  double gamma = 0.5;
};

/// @brief Check 0 < beta <= 1/2 and 1/2 <= gamma <= 1 (implicit, not anti-damped); throws
/// fsi::common::Error naming `where`. Warns when beta < gamma/2 (only conditionally stable).
void check_newmark_settings(const NewmarkSettings& settings, const std::string& where);

/// @brief State and stepping of the implicit Newmark scheme.
class NewmarkIntegrator {
 public:
  NewmarkIntegrator(const SolidModel& model, NewmarkSettings newmark, NewtonSettings newton,
                    LinearSolverKind solver);

  /// @brief Start from displacement d0 and velocity v0 (prescribed unknowns are set from the
  /// conditions) at time t0; the initial acceleration solves M a_0 = f_ext(d0) - f_int(d0).
  void initialize(std::span<const double> d0, std::span<const double> v0, double t0 = 0.0);

  /// @brief Resume from a checkpoint: d_n, v_n, a_n as stored, at time t_n after `steps` steps.
  /// Nothing is recomputed (unlike initialize(), which solves for a_0), so the next step repeats
  /// the uninterrupted run's bit for bit. Throws fsi::common::Error when a size differs.
  void restore(std::span<const double> d, std::span<const double> v, std::span<const double> a,
               double time, long steps);

  /// @brief Advance by dt. On failure (Newton diverged, element inverted) the state is left at t_n
  /// and fsi::common::Error is thrown with the reason, the time and the step.
  const NewtonReport& step(double dt);

  /// Time the Newton phases (newton.hpp) into `timers` from now on (nullptr: stop).
  void set_timers(fsi::common::Timers* timers) { timers_ = timers; }

  double time() const { return time_; }
  long steps() const { return steps_; }
  std::span<const double> displacement() const { return d_; }
  std::span<const double> velocity() const { return v_; }
  std::span<const double> acceleration() const { return a_; }

  /// 1/2 v^T M v (J).
  double kinetic_energy() const;
  /// int psi dV (J).
  double strain_energy() const;
  /// Kinetic + strain energy - work potential of the dead loads: conserved by the undamped
  /// trapezoidal rule up to the Newton tolerance and O(dt^2) for nonlinear materials.
  double total_energy() const;

 private:
  const SolidModel& model_;
  NewmarkSettings newmark_;
  NewtonSettings newton_;
  LinearSolver solver_;
  SparseMatrix K_;
  std::vector<double> d_, v_, a_;
  std::vector<double> d_next_, rhs_, work_;
  NewtonReport report_;
  double time_ = 0.0;
  long steps_ = 0;
  fsi::common::Timers* timers_ = nullptr;
};

}  // namespace fsi::solid
