#include "fsi/solid/newmark.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"

namespace fsi::solid {

void check_newmark_settings(const NewmarkSettings& s, const std::string& where) {
  FSI_CHECK(std::isfinite(s.beta) && s.beta > 0.0 && s.beta <= 0.5,
            where << ": newmark.beta must satisfy 0 < beta <= 0.5 (got " << s.beta
                  << "); beta = 0 is the explicit central-difference scheme, not supported here");
  FSI_CHECK(std::isfinite(s.gamma) && s.gamma >= 0.5 && s.gamma <= 1.0,
            where << ": newmark.gamma must satisfy 0.5 <= gamma <= 1 (got " << s.gamma
                  << "); gamma < 0.5 amplifies the solution");
  if (s.beta < 0.5 * s.gamma) {
    fsi::common::log::warning(where, ": newmark beta = ", s.beta, " < gamma / 2 = ", 0.5 * s.gamma,
                              ": the scheme is only conditionally stable");
  }
}

NewmarkIntegrator::NewmarkIntegrator(const SolidModel& model, NewmarkSettings newmark,
                                     NewtonSettings newton, LinearSolverKind solver)
    : model_(model),
      newmark_(newmark),
      newton_(newton),
      solver_(model.symmetric_tangent()             ? solver
              : solver == LinearSolverKind::cholmod ? LinearSolverKind::umfpack
                                                    : solver),
      K_(model.make_matrix()) {
  const std::size_t n = model.num_dofs();
  d_.assign(n, 0.0);
  v_.assign(n, 0.0);
  a_.assign(n, 0.0);
  d_next_.assign(n, 0.0);
  rhs_.assign(n, 0.0);
  work_.assign(n, 0.0);
}

void NewmarkIntegrator::initialize(std::span<const double> d0, std::span<const double> v0,
                                   double t0) {
  const std::size_t n = d_.size();
  FSI_CHECK(d0.size() == n && v0.size() == n, "Newmark initial state has "
                                                  << d0.size() << " displacements and " << v0.size()
                                                  << " velocities; expected " << n << " each");
  std::copy(d0.begin(), d0.end(), d_.begin());
  std::copy(v0.begin(), v0.end(), v_.begin());
  model_.apply_prescribed(1.0, d_);
  const auto& prescribed = model_.prescribed();
  for (std::size_t k = 0; k < n; ++k) {
    if (prescribed[k]) {
      v_[k] = 0.0;  // held unknowns do not move
    }
  }
  time_ = t0;
  steps_ = 0;
  // M a_0 = f_ext(d_0) - f_int(d_0) on the free unknowns (eq. 41 at t_0).
  model_.residual(d_, 1.0, rhs_, nullptr);
  std::transform(rhs_.begin(), rhs_.end(), rhs_.begin(), [](double x) { return -x; });
  SparseMatrix M = model_.make_matrix();
  model_.add_scaled_mass(1.0, M);
  for (std::size_t k = 0; k < n; ++k) {
    if (prescribed[k]) {
      // identity row/column: a = 0 there (rhs_ is zero on prescribed unknowns)
      for (SparseMatrix::InnerIterator it(M, static_cast<Eigen::Index>(k)); it; ++it) {
        if (it.row() == it.col()) {
          it.valueRef() = 1.0;
        }
      }
    }
  }
  LinearSolver mass_solver(LinearSolverKind::cholmod);
  mass_solver.factor(M);
  mass_solver.solve(rhs_, a_);
}

void NewmarkIntegrator::restore(std::span<const double> d, std::span<const double> v,
                                std::span<const double> a, double time, long steps) {
  const std::size_t n = d_.size();
  FSI_CHECK(d.size() == n && v.size() == n && a.size() == n,
            "Newmark restart state has " << d.size() << " displacements, " << v.size()
                                         << " velocities and " << a.size()
                                         << " accelerations; expected " << n << " each");
  std::copy(d.begin(), d.end(), d_.begin());
  std::copy(v.begin(), v.end(), v_.begin());
  std::copy(a.begin(), a.end(), a_.begin());
  time_ = time;
  steps_ = steps;
}

const NewtonReport& NewmarkIntegrator::step(double dt) {
  FSI_CHECK(std::isfinite(dt) && dt > 0.0, "Newmark step: dt must be > 0 (got " << dt << ")");
  const double beta = newmark_.beta;
  const double gamma = newmark_.gamma;
  const double c_mass = 1.0 / (beta * dt * dt);
  const std::size_t n = d_.size();
  const auto& prescribed = model_.prescribed();

  // Predictor: constant velocity, d_n + dt v_n; prescribed unknowns stay at their values. Not the
  // constant-acceleration d_n + dt v_n + dt^2/2 a_n: the undamped trapezoidal rule leaves the
  // accelerations of the unresolved stiff modes (omega dt >> 1) oscillating with amplitude ~
  // omega^2 |d|, and extrapolating them threw Newton off until an iterate inverted an element
  // (tests/solid/test_dynamics.cpp, the 1000-step energy test).
  for (std::size_t k = 0; k < n; ++k) {
    d_next_[k] = prescribed[k] ? d_[k] : d_[k] + dt * v_[k];
  }
  // a_n+1(d) from eq. 42 solved for a_n+1.
  auto acceleration = [&](std::span<const double> d, std::size_t k) {
    return c_mass * (d[k] - d_[k] - dt * v_[k]) - (0.5 / beta - 1.0) * a_[k];
  };
  // Residual of eq. 41: M a_n+1(d) + f_int(d) - f_ext(d); tangent K_T + M / (beta dt^2).
  const ResidualFunction residual = [&](std::span<const double> d, std::span<double> r,
                                        SparseMatrix* K) {
    model_.residual(d, 1.0, r, K);
    for (std::size_t k = 0; k < n; ++k) {
      work_[k] = prescribed[k] ? 0.0 : acceleration(d, k);
    }
    model_.mass_times(work_, rhs_);
    for (std::size_t k = 0; k < n; ++k) {
      if (!prescribed[k]) {
        r[k] += rhs_[k];
      }
    }
    if (K != nullptr) {
      model_.add_scaled_mass(c_mass, *K);
    }
  };
  std::ostringstream label;
  label << "step " << steps_ + 1;
  report_ = newton_solve(residual, d_next_, newton_, model_.force_scale(), model_.length_scale(),
                         solver_, K_, label.str(), timers_);
  FSI_CHECK(report_.converged, "Newmark step " << steps_ + 1 << " (t = " << time_ << " s to "
                                               << time_ + dt << " s) failed: " << report_.failure);
  for (std::size_t k = 0; k < n; ++k) {
    if (prescribed[k]) {
      continue;
    }
    const double a_next = acceleration(d_next_, k);
    v_[k] += dt * ((1.0 - gamma) * a_[k] + gamma * a_next);  // eq. 43
    a_[k] = a_next;
  }
  std::swap(d_, d_next_);
  time_ += dt;
  ++steps_;
  return report_;
}

double NewmarkIntegrator::kinetic_energy() const {
  std::vector<double> Mv(v_.size());
  model_.mass_times(v_, Mv);
  return 0.5 * std::inner_product(v_.begin(), v_.end(), Mv.begin(), 0.0);
}

double NewmarkIntegrator::strain_energy() const {
  return model_.strain_energy(d_);
}

double NewmarkIntegrator::total_energy() const {
  return kinetic_energy() + strain_energy() - model_.dead_load_work(d_);
}

}  // namespace fsi::solid
