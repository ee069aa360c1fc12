#include "fsi/solid/newton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {
namespace {

double norm2(std::span<const double> v) {
  return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
}

double norm_inf(std::span<const double> v) {
  double m = 0.0;
  for (const double x : v) {
    m = std::max(m, std::abs(x));
  }
  return m;
}

/// Observed convergence order from the last three residual norms: log(r_k/r_k-1)/log(r_k-1/r_k-2).
double observed_order(const std::vector<double>& r) {
  const std::size_t n = r.size();
  if (n < 3 || r[n - 1] <= 0.0 || r[n - 2] <= 0.0 || r[n - 3] <= 0.0 || r[n - 2] == r[n - 3]) {
    return std::nan("");
  }
  return std::log(r[n - 1] / r[n - 2]) / std::log(r[n - 2] / r[n - 3]);
}

void log_iteration(const std::string& label, bool verbose, int it, double r, double r0, double du,
                   double order) {
  char line[200];
  if (std::isnan(order)) {
    std::snprintf(line, sizeof line, "%s newton %2d  |r| %.3e  |r|/|r0| %.3e  |du| %.3e",
                  label.c_str(), it, r, r0 > 0 ? r / r0 : 0.0, du);
  } else {
    std::snprintf(line, sizeof line,
                  "%s newton %2d  |r| %.3e  |r|/|r0| %.3e  |du| %.3e  order %.2f", label.c_str(),
                  it, r, r0 > 0 ? r / r0 : 0.0, du, order);
  }
  if (verbose) {
    fsi::common::log::info(line);
  } else {
    fsi::common::log::debug(line);
  }
}

}  // namespace

NewtonReport newton_solve(const ResidualFunction& residual, std::span<double> u,
                          const NewtonSettings& settings, double force_scale, double length_scale,
                          LinearSolver& solver, SparseMatrix& K, const std::string& label,
                          fsi::common::Timers* timers) {
  NewtonReport report;
  const std::size_t n = u.size();
  std::vector<double> r(n), du(n);
  const double residual_floor = settings.absolute_residual_tolerance * force_scale;
  const double increment_limit = settings.increment_tolerance * length_scale;

  // Times a phase when timers were given.
  auto timed = [timers](const char* phase, const auto& work) {
    if (timers == nullptr) {
      work();
      return;
    }
    fsi::common::ScopedTimer t(*timers, phase);
    work();
  };
  try {
    timed("assemble", [&] { residual(u, r, &K); });
  } catch (const InvertedElementError& e) {
    report.failure = e.what();
    return report;
  }
  double r_norm = norm2(r);
  const double r0 = r_norm;
  report.residual_norms.push_back(r_norm);
  log_iteration(label, settings.verbose, 0, r_norm, r0, 0.0, std::nan(""));
  if (!std::isfinite(r_norm)) {
    report.failure = "the initial residual is not finite";
    return report;
  }
  if (r_norm <= residual_floor) {  // already in equilibrium (e.g. a zero load)
    report.converged = true;
    return report;
  }
  const double residual_limit = std::max(settings.residual_tolerance * r0, residual_floor);

  for (int it = 1; it <= settings.max_iterations; ++it) {
    std::transform(r.begin(), r.end(), r.begin(), [](double x) { return -x; });
    timed("linear solve", [&] {
      solver.factor(K);
      solver.solve(r, du);
    });
    for (std::size_t k = 0; k < n; ++k) {
      u[k] += du[k];
    }
    report.iterations = it;
    const double du_norm = norm_inf(du);
    report.increment_norms.push_back(du_norm);
    try {
      timed("assemble", [&] { residual(u, r, &K); });
    } catch (const InvertedElementError& e) {
      report.failure = e.what();
      return report;
    }
    r_norm = norm2(r);
    report.residual_norms.push_back(r_norm);
    log_iteration(label, settings.verbose, it, r_norm, r0, du_norm,
                  observed_order(report.residual_norms));
    if (!std::isfinite(r_norm) || !std::isfinite(du_norm)) {
      report.failure = "the residual or the increment is not finite";
      return report;
    }
    if (r_norm > settings.divergence_factor * r0) {
      report.failure = "diverged: |r| / |r0| = " + std::to_string(r_norm / r0);
      return report;
    }
    if (r_norm <= residual_limit && du_norm <= increment_limit) {
      report.converged = true;
      return report;
    }
  }
  report.failure = "no convergence in " + std::to_string(settings.max_iterations) +
                   " iterations (|r| / |r0| = " + std::to_string(r_norm / r0) + ")";
  return report;
}

}  // namespace fsi::solid
