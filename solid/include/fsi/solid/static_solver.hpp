#pragma once
// Static equilibrium f_int(d) = lambda f_ext(d) by load stepping: the load factor lambda goes from
// 0 to 1 in `steps` equal increments, each solved by Newton from the previous converged state. A
// load step whose Newton fails (diverged, too many iterations, an inverted element in an iterate)
// is retried with half the increment, up to `max_cuts` times in a row; the increment grows back
// after two easy steps. When the cuts are exhausted the solve stops with fsi::common::Error,
// keeping the last converged state.
#include <functional>
#include <span>

#include "fsi/solid/linear_solver.hpp"
#include "fsi/solid/newton.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {

/// @brief Load stepping settings (YAML block `load_stepping`).
struct LoadSteppingSettings {
  int steps = 1;     ///< equal load increments to reach lambda = 1
  int max_cuts = 6;  ///< most halvings of the nominal increment
};

/// @brief Called after each converged load step with the load factor and that step's report.
using LoadStepCallback = std::function<void(int step, double load_factor, std::span<const double> d,
                                            const NewtonReport& report)>;

/// @brief Summary of a static solve.
struct StaticReport {
  int load_steps = 0;         ///< converged load steps (including cut ones)
  int newton_iterations = 0;  ///< total linear solves
  int cuts = 0;               ///< load-step halvings
};

/// @brief Solve for static equilibrium at full load; d holds the start (usually 0) and the result.
/// Throws fsi::common::Error (after logging why) when a step cannot be completed; d then holds the
/// last converged state.
StaticReport solve_static(const SolidModel& model, const LoadSteppingSettings& stepping,
                          const NewtonSettings& newton, LinearSolverKind solver,
                          std::span<double> d, const LoadStepCallback& on_step = {},
                          fsi::common::Timers* timers = nullptr);

}  // namespace fsi::solid
