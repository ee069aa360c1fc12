#include "fsi/solid/static_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"

namespace fsi::solid {

StaticReport solve_static(const SolidModel& model, const LoadSteppingSettings& stepping,
                          const NewtonSettings& newton, LinearSolverKind solver_kind,
                          std::span<double> d, const LoadStepCallback& on_step,
                          fsi::common::Timers* timers) {
  FSI_CHECK(stepping.steps >= 1, "load_stepping.steps must be >= 1 (got " << stepping.steps << ")");
  FSI_CHECK(stepping.max_cuts >= 0,
            "load_stepping.max_cuts must be >= 0 (got " << stepping.max_cuts << ")");
  FSI_CHECK(
      d.size() == static_cast<std::size_t>(model.num_dofs()),
      "static solve: " << d.size() << " displacements for " << model.num_dofs() << " unknowns");
  const LinearSolverKind kind =
      model.symmetric_tangent() || solver_kind != LinearSolverKind::cholmod
          ? solver_kind
          : LinearSolverKind::umfpack;
  LinearSolver solver(kind);
  SparseMatrix K = model.make_matrix();
  StaticReport report;

  // The increment is nominal / 2^level: a failed step raises the level (up to max_cuts), two easy
  // steps in a row lower it again.
  const double nominal = 1.0 / stepping.steps;
  int level = 0;
  int easy_steps = 0;
  double factor = 0.0;
  std::vector<double> trial(d.begin(), d.end());
  while (factor < 1.0 - 1e-12) {
    const double increment = std::ldexp(nominal, -level);
    const double target = std::min(1.0, factor + increment);
    std::copy(d.begin(), d.end(), trial.begin());
    model.apply_prescribed(target, trial);
    const ResidualFunction residual = [&](std::span<const double> u, std::span<double> r,
                                          SparseMatrix* Kp) { model.residual(u, target, r, Kp); };
    std::ostringstream label;
    label << "load " << target;
    const NewtonReport step = newton_solve(residual, trial, newton, model.force_scale(),
                                           model.length_scale(), solver, K, label.str(), timers);
    report.newton_iterations += step.iterations;
    if (!step.converged) {
      FSI_CHECK(level < stepping.max_cuts, "static solve stopped at load factor "
                                               << factor << ": the step to " << target
                                               << " failed after " << level
                                               << " halvings: " << step.failure);
      ++level;
      ++report.cuts;
      easy_steps = 0;
      fsi::common::log::info("load step to ", target, " failed (", step.failure,
                             "); halving the increment to ", std::ldexp(nominal, -level));
      continue;
    }
    std::copy(trial.begin(), trial.end(), d.begin());
    factor = target;
    ++report.load_steps;
    fsi::common::log::info("load factor ", factor, ": converged in ", step.iterations,
                           " Newton iterations, |r| = ", step.residual_norms.back());
    if (on_step) {
      on_step(report.load_steps, factor, d, step);
    }
    if (level > 0 && step.iterations <= newton.max_iterations / 2 && ++easy_steps >= 2) {
      --level;
      easy_steps = 0;
    }
  }
  return report;
}

}  // namespace fsi::solid
