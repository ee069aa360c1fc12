#pragma once
// Newton-Raphson with the consistent tangent for the solid's nonlinear systems (Oks et al. 2022,
// §2.2.3: "solved ... using the iterative Newton-Raphson algorithm").
//
// Convergence needs BOTH
//   |r|_2   <= max(residual_tolerance * |r_0|_2, absolute_residual_tolerance * force_scale)   and
//   |du|_inf <= increment_tolerance * length_scale,
// where r_0 is the residual of the initial guess and force_scale, length_scale come from the model.
// Divergence: a non-finite residual, |r| > divergence_factor * |r_0|, an inverted element, or no
// convergence within max_iterations. Every iteration is logged (debug level, or info with
// `verbose`) with |r|, |r|/|r_0|, |du| and the observed order log(e_k/e_k-1)/log(e_k-1/e_k-2),
// which tends to 2 when the tangent is consistent.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/timer.hpp"
#include "fsi/solid/linear_solver.hpp"

namespace fsi::solid {

/// @brief Newton settings (YAML block `newton`).
struct NewtonSettings {
  int max_iterations = 20;
  double residual_tolerance = 1e-9;            ///< relative to the first residual
  double absolute_residual_tolerance = 1e-13;  ///< relative to the model's force scale
  double increment_tolerance = 1e-8;           ///< relative to the model's length scale
  double divergence_factor = 1e8;              ///< |r| / |r_0| above this is divergence
  bool verbose = false;                        ///< log each iteration at info level
};

/// @brief Outcome of one Newton solve.
struct NewtonReport {
  bool converged = false;
  int iterations = 0;                   ///< linear solves done
  std::vector<double> residual_norms;   ///< |r|_2 at each iterate, starting with r_0
  std::vector<double> increment_norms;  ///< |du|_inf of each increment
  std::string failure;                  ///< why it failed (empty when converged)
};

/// @brief The system to solve: fills r(u) and, when K is not null, K = dr/du.
/// May throw InvertedElementError, which the solver reports as a failure.
using ResidualFunction =
    std::function<void(std::span<const double> u, std::span<double> r, SparseMatrix* K)>;

/// @brief Solve r(u) = 0 from the initial guess in u (overwritten with the last iterate).
/// `label` prefixes the log lines ("step 12"). Does not throw on non-convergence: check the report.
/// With `timers`, the residual/tangent evaluations and the factor+solve are timed as the phases
/// "assemble" and "linear solve" (nested in whatever phase is running).
NewtonReport newton_solve(const ResidualFunction& residual, std::span<double> u,
                          const NewtonSettings& settings, double force_scale, double length_scale,
                          LinearSolver& solver, SparseMatrix& K, const std::string& label,
                          fsi::common::Timers* timers = nullptr);

}  // namespace fsi::solid
