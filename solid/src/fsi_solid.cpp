#include "fsi/solid/fsi_solid.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"

namespace fsi::solid {

FsiSolid::FsiSolid(const SolidModel& model) : model_(model) {
  const std::size_t n = model.num_dofs();
  d_.assign(n, 0.0);
  positions_.assign(n, 0.0);
  forces_.assign(n, 0.0);
  reactions_.assign(n, 0.0);
  f_int_.assign(n, 0.0);
  f_ext_.assign(n, 0.0);
  model_.apply_prescribed(1.0, d_);
  evaluate();
}

void FsiSolid::set_displacement(std::span<const double> d) {
  FSI_CHECK(d.size() == d_.size(), "FSI solid: " << d.size() << " displacement values for "
                                                 << d_.size() << " unknowns (" << model_.num_nodes()
                                                 << " nodes x " << model_.dim() << ")");
  previous_ = d_;
  std::copy(d.begin(), d.end(), d_.begin());
  model_.apply_prescribed(1.0, d_);
  try {
    evaluate();
  } catch (...) {
    d_.swap(previous_);
    evaluate();
    throw;
  }
}

void FsiSolid::restore(std::span<const double> d, double time, long steps) {
  set_displacement(d);
  time_ = time;
  steps_ = steps;
}

void FsiSolid::advance(std::span<const double> velocity, double dt) {
  FSI_CHECK(velocity.size() == d_.size(), "FSI solid: " << velocity.size()
                                                        << " velocity values for " << d_.size()
                                                        << " unknowns (" << model_.num_nodes()
                                                        << " nodes x " << model_.dim() << ")");
  FSI_CHECK(std::isfinite(dt) && dt > 0.0, "FSI solid: dt must be > 0 (got " << dt << ")");
  const auto& prescribed = model_.prescribed();
  for (std::size_t k = 0; k < velocity.size(); ++k) {
    FSI_CHECK(std::isfinite(velocity[k]), "FSI solid: velocity of node "
                                              << k / model_.dim() << " component "
                                              << k % model_.dim() << " is " << velocity[k]
                                              << " at step " << steps_ + 1);
  }
  previous_ = d_;
  for (std::size_t k = 0; k < d_.size(); ++k) {
    if (!prescribed[k]) {
      d_[k] += dt * velocity[k];  // Algorithm 1, line 11
    }
  }
  try {
    evaluate();
  } catch (...) {
    d_.swap(previous_);  // keep the last good state
    evaluate();
    throw;
  }
  time_ += dt;
  ++steps_;
}

void FsiSolid::evaluate() {
  // Algorithm 1, line 12: f = f_ext - f_int in the deformed state.
  model_.internal_force(d_, f_int_);
  model_.external_force(d_, 1.0, f_ext_);
  const auto& prescribed = model_.prescribed();
  const auto& X = model_.mesh().x;
  for (std::size_t k = 0; k < d_.size(); ++k) {
    const double f = f_ext_[k] - f_int_[k];
    forces_[k] = prescribed[k] ? 0.0 : f;
    reactions_[k] = prescribed[k] ? f : 0.0;
    positions_[k] = X[k] + d_[k];
  }
  energy_ = model_.strain_energy(d_);
}

}  // namespace fsi::solid
